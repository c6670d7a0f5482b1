// Exact reasoning-node outputs computed from the state: the spatial relation graph (on, under,
// inside, adjacent, clear, with distances) and the object density map. By default these
// replace whatever a model writes for spatial_relation_reasoning_node and
// object_density_analysis_node (the official code let the model imagine them).
// Definitions and thresholds are in docs/agents.md; all distances are metres.
#pragma once

#include <string>
#include <vector>

#include "core/json.h"
#include "sim/scene.h"

namespace ifl::agents {

// Geometry thresholds of the relations (blocks are kBlockSize cubes).
struct RelationOptions {
  double stack_z_tolerance = 0.01;  // |dz - block size| for "on"
  double level_z_tolerance = 0.01;  // |dz| for two objects on the same level
  double adjacent_gap = 0.04;       // max free gap between two footprints for "adjacent"
  double bowl_radius = 0.05;        // xy radius of a bowl's dish for "inside"
  double bowl_max_dz = 0.04;        // an object inside a bowl sits at most this above its pose
  double density_radius = 0.12;     // neighbourhood of the density map
  int density_saturation = 4;       // this many touching neighbours make density 1
};

struct SpatialRelation {
  std::string from;
  std::string to;
  std::string relation;   // "on", "under", "inside", "adjacent"
  double distance = 0.0;  // centre-to-centre, 3-D
  double gap = 0.0;       // adjacent: free space between the footprints (xy); else 0
  bool operator==(const SpatialRelation&) const = default;
};

struct SpatialRelations {
  std::vector<SpatialRelation> relations;  // object order, then relation order
  std::vector<std::string> clear;          // blocks with nothing on them
  // What rests on each object, directly or through a stack (bottom-up), for blocks that
  // have something on top.
  std::vector<std::pair<std::string, std::vector<std::string>>> stacked_above;
};

struct ObjectDensity {
  std::string object;
  double density = 0.0;           // in [0, 1]
  int neighbours = 0;             // objects within density_radius (xy)
  std::string nearest;            // nearest other object (xy)
  double nearest_distance = 0.0;  // xy
};

SpatialRelations ComputeSpatialRelations(const sim::Scene& scene,
                                         const RelationOptions& options = {});
std::vector<ObjectDensity> ComputeObjectDensity(const sim::Scene& scene,
                                                const RelationOptions& options = {});

// The node outputs: {"spatial_relation_graph": [{"from", "to", "relation", "distance"}...],
// "clear": [...]} and {"object_density_map": {"object_0": 0.25, ...}, "nearest": {...}}.
Json ToJson(const SpatialRelations& relations);
Json ToJson(const std::vector<ObjectDensity>& density);
// One line per relation / object, for prompts and traces.
std::string ToText(const SpatialRelations& relations);
std::string ToText(const std::vector<ObjectDensity>& density);

}  // namespace ifl::agents
