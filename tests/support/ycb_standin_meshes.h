// Generated stand-ins for the YCB `google_16k/nontextured.ply` meshes, for tests and benchmarks
// that must run without the dataset (its licence and size keep it out of the repository).
// Each stand-in has the real object's axis-aligned extents (sim/ycb_objects.h), a flat bottom
// where the scan rested, a triangle count like google_16k (≈ 30k triangles), an origin away
// from its centroid (as the scans have), and the real object's concavity: the banana is a
// curved bar, the pear has a waist, the power drill is a T of barrel, handle and battery.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/error.h"
#include "sim/ply_mesh.h"
#include "sim/scene.h"

namespace ifl::ycb_standin {

// The stand-in mesh of a YCB kind, in its raw (scan) frame.
sim::TriangleMesh StandInMesh(sim::ObjectKind kind);

// Writes DIR/<id>_<name>/google_16k/nontextured.ply (binary little endian, x y z nx ny nz,
// list uchar int) for every YCB kind.
Status WriteStandInDataset(const std::filesystem::path& dir);

// Writes one mesh as a binary PLY file in the google_16k layout (to a temporary name, then
// renamed, so concurrent writers of the same content are safe).
Status WritePly(const sim::TriangleMesh& mesh, const std::filesystem::path& file);

// The stand-in dataset for tests: written once per process to a fixed folder under the
// temporary directory, with the convex pieces cached in a shared folder beside it
// (IFL_YCB_PIECE_CACHE is set to it), so test binaries decompose each stand-in once.
const std::string& StandInDatasetDir();

// The folders the mesh tests run on: the stand-ins, and the real dataset where IFL_YCB_DIR
// names one.
std::vector<std::string> MeshDatasetsForTests();

}  // namespace ifl::ycb_standin
