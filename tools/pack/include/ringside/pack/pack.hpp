// `ringside pack`: the bout asset. Lints the repertoire, groups its captured clips by their takes'
// performer (the manifest's performer=, else the take's id), and per performer ingests his takes,
// segments and simplifies his clips and builds (or imports and rigs) his skinned mesh; writes one
// glTF binary: each performer's skeleton, skinned mesh with materials and levels of detail and
// clips as named animations, extras.ringside.performers describing them, and the repertoire's data
// in extras keyed by animation name (docs/pack.md). The same inputs give the same bytes.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "ringside/core/error.hpp"
#include "ringside/rig/mesh_gltf.hpp"
#include "ringside/rig/mesh_import.hpp"
#include "ringside/rig/skinned_mesh.hpp"

namespace ringside::pipeline {

struct PackOptions {
  std::string repertoire;          // repertoire XML
  std::string mesh;                // optional: OBJ/PLY/OFF/STL or glTF to rig instead of the generated boxer
  double tolerance_mm = 0.25;      // simplify budget per clip (docs/error_metrics.md)
  bool quantize = true;
  MeshWriteOptions mesh_options;
  BoxerOptions boxer;
  // Called as stages progress: stage name, items done, items in the stage.
  std::function<void(const std::string&, int, int)> progress;
};

struct PackReport {
  std::vector<Diagnostic> warnings;     // lint warnings, segment warnings
  std::vector<std::string> takes;       // take ids ingested
  struct Cleaned {
    std::string take;
    double kept_start = 0, kept_end = 0, cutoff_hz = 0;
    int contacts = 0;
    double jitter_before = 0, jitter_after = 0;
  };
  std::vector<Cleaned> cleaned;         // takes cleaned as the manifest says
  size_t input_bytes = 0;               // take files + repertoire (+ mesh)
  int clips = 0;
  double max_error_mm = 0, max_p99_mm = 0;
  size_t curve_bytes = 0;
  size_t surface_faces = 0;             // generated body before decimation (0 when imported)
  std::vector<size_t> lod_triangles;   // the first performer's mesh
  MeshWriteStats mesh;                  // all meshes
  struct Performer {
    std::string id;
    std::vector<std::string> takes;
    int clips = 0;
    std::vector<size_t> lod_triangles;
    size_t surface_faces = 0;
    std::string stance;                 // captured: "orthodox" or "southpaw"
    int retargeted = 0;                 // of his clips, borrowed from another performer
  };
  std::vector<Performer> performers;    // in the asset's order (the manifest's, by first take)
  // Clips borrowed by retargeting (docs/retarget.md): who plays it, whose capture, and its figures.
  struct Retargeted {
    std::string performer, from, clip, action;
    double max_foot_slide_m = 0, glove_error = 0;
    int knee_flips = 0, elbow_flips = 0, contacts = 0, impacts = 0;
  };
  std::vector<Retargeted> retargeted;
  nlohmann::json timings_ms = nlohmann::json::object();
};

Result<std::vector<std::uint8_t>> pack_bout(const PackOptions& options, PackReport* report = nullptr);

}  // namespace ringside::pipeline
