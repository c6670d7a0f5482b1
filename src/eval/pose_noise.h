// Perceptual noise for the robustness experiment (paper §4.3, Table 3): a copy of a scene
// whose object positions carry zero-mean Gaussian noise. The noisy copy is what agents and
// programs are shown; the twin keeps simulating the true scene.
#pragma once

#include "core/rng.h"
#include "sim/scene.h"

namespace ifl::eval {

struct PoseNoiseOptions {
  double sigma = 0.0;      // metres, per coordinate (the paper uses 0.005, 0.01, 0.02)
  bool perturb_z = false;  // objects rest on the table: by default only x and y move
  double yaw_sigma = 0.0;  // radians about world z; 0 keeps orientations exact
};

// The noisy copy: every object's position gets N(0, sigma²) per perturbed coordinate, drawn
// from `rng` in object order (x, y, then z, then yaw). Fixtures (static scenery that is not
// part of the belief) are untouched. sigma = 0 returns an identical scene and draws nothing.
sim::Scene AddPoseNoise(const sim::Scene& truth, const PoseNoiseOptions& options, Rng& rng);

}  // namespace ifl::eval
