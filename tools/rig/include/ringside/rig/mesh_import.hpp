// The mesh importer: a polygon file (OBJ/PLY/OFF/STL) or a glTF mesh rigged over a take's
// skeleton, for `ringside pack --mesh` and `ringside inspect`.
#pragma once
#include <string>
#include <vector>
#include "ringside/core/error.hpp"
#include "ringside/mocap/take.hpp"
#include "ringside/rig/skinned_mesh.hpp"

namespace ringside::pipeline {

// Mesh import (mesh_import.cpp): a polygon file rigged with the body's weighting, or a glTF mesh
// (its skin kept when it has one, joints matched to the skeleton by name).
Result<std::vector<SkinnedMesh>> import_mesh(const std::string& path, const Take& take, const BoxerOptions& boxer);

// Reads the mesh of a glTF file (Draco or plain; the first skinned mesh node, else the first mesh
// node) with its skin expressed over `take`'s joints (matched by name; joints the file's skin lacks
// keep the rest inverse bind matrix and get no weight). An unskinned mesh is placed by its node's
// world matrix and has no weights (joint 0, weight 1). `skinned` tells which.
Result<SkinnedMesh> read_gltf_mesh(const std::string& path, const Take& take, bool* skinned = nullptr);

}  // namespace ringside::pipeline
