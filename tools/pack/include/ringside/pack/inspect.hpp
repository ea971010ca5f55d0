// Summaries of takes and assets (.bvh, .glb, .gltf) for `ringside inspect`, as text or JSON.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "ringside/core/error.hpp"
#include "ringside/mocap/ingest.hpp"

namespace ringside::pipeline {

struct JointSummary {
  std::string name;
  int parent = -1;
  int depth = 0;
  bool end_site = false;
  std::string channels;        // BVH only: the channel list as written
};

struct AnimationSummary {
  std::string name;
  int tracks = 0;
  int rotation_tracks = 0;
  int translation_tracks = 0;
  std::int64_t keys = 0;       // over all tracks
  int frames = 0;              // keys of the densest track
  double duration = 0;         // seconds
  double root_path_m = 0;      // horizontal (XZ) length of the root's path
  double root_net_m = 0;       // horizontal distance from the first to the last root position
  std::int64_t data_bytes = 0; // key times (each distinct array once) and values
  // Motion quality (docs/clean.md, "Metrics"), glTF inputs: jitter (RMS third derivative of joint
  // positions, m/s^3, at the frame rate) and the foot contacts it carries (a cleaned take's, or a
  // clip's contact events) with their sliding.
  double jitter = 0;
  int contacts = 0;
  double contact_s = 0, sliding_m = 0;
};

// A glTF's skinned mesh (bout assets), when it has one.
struct MeshSummary {
  bool present = false;
  std::string name;
  std::int64_t vertices = 0, triangles = 0;   // the finest level, decoded
  int primitives = 0, levels = 0, skin_joints = 0;
  bool draco = false;
  std::vector<std::string> materials;
};

// One performer of a bout asset (extras.ringside.performers): his skeleton, stance and clips by
// action. A derived clip is one the repertoire made from another (mirrored, yaw-warped, retimed:
// extras.ringside.derived); a retargeted one came from another performer's skeleton
// (extras.ringside.retargeted, set by the retarget stage).
struct PerformerSummary {
  std::string id, stance;
  int joints = 0, end_sites = 0, skin_joints = 0;
  struct Clip {
    std::string name;
    bool derived = false, retargeted = false;
  };
  std::vector<std::pair<std::string, std::vector<Clip>>> actions;  // action -> clips, in first-clip order
  int clip_count() const;
};

struct Summary {
  std::string path;
  std::string format;          // "bvh", "asf/amc", "glb" or "gltf"
  std::int64_t file_bytes = 0;
  std::int64_t json_bytes = 0; // GLB chunks
  std::int64_t bin_bytes = 0;
  std::vector<JointSummary> joints;   // joints and end sites, depth-first
  int joint_count = 0;
  int end_site_count = 0;
  int channel_count = 0;       // BVH, ASF/AMC (values per frame)
  double frame_rate = 0;
  double standing_height_m = 0;
  std::vector<AnimationSummary> animations;
  IngestReport ingest;         // BVH, ASF/AMC: what ingest would choose
  bool from_mocap() const { return format == "bvh" || format == "asf/amc"; }
  nlohmann::json extras;       // glTF root extras
  MeshSummary mesh;
  std::vector<PerformerSummary> performers;  // bout assets
  // A replay that carries extras.ringside.realism: the realism meter over its frames and events
  // (docs/realism.md), as JSON and as the table `ringside sim --realism` prints.
  nlohmann::json realism;
  std::string realism_table;
};

struct InspectOptions {
  IngestOptions bvh;           // how to read a BVH's (or an ASF/AMC pair's) axes and units
  double amc_rate = kDefaultAmcRate;  // Hz, for AMC motion
  bool motion = true;          // measure jitter and foot sliding of every animation
};

Result<Summary> inspect_file(const std::string& path, const InspectOptions& options = {});
// One file as inspect_file, or an ASF skeleton and its AMC motion (either order; format "asf/amc",
// read with options.bvh and options.amc_rate).
Result<Summary> inspect_files(const std::vector<std::string>& paths, const InspectOptions& options = {});
std::string to_text(const Summary& s);
nlohmann::json to_json(const Summary& s);

}  // namespace ringside::pipeline
