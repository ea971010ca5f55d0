// The annotation files as plain structs: the take manifest, repertoires, boxer profiles, the
// intention tree and the tuning (formats: docs/annotations.md; schemas: annotations/schemas/). Readers assume a
// schema-valid document (run lint first); every element keeps its line for diagnostics.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "ringside/core/error.hpp"
#include "ringside/annotations/xml.hpp"

namespace ringside::pipeline {

// Built-in XSDs (compiled in from annotations/schemas/), by root element name.
std::string_view schema_for(const std::string& root_element);

// The manifest's <clean> choices for a take (docs/clean.md); `present` false: pack does not clean it.
struct CleanSpec {
  bool present = false;
  bool trim = true, continuity = true, filter = true, contacts = true, lock_feet = false;
  double filter_hz = 0;  // 0: chosen from the take's noise
  int line = 0;
};

struct ManifestTake {
  std::string id, path, sha256, package, format;
  // format "asf": `path` is the AMC motion and `skeleton` its ASF skeleton (both resolved like path).
  std::string skeleton, skeleton_sha256;
  std::string performer;  // who performed it (the attribute; absent: the take's id)
  double frame_rate = 0;
  int frames = 0;
  int line = 0;
  CleanSpec clean;
  double duration() const { return frames > 1 ? (frames - 1) / frame_rate : 0.0; }
};

struct Manifest {
  std::string path;
  std::vector<ManifestTake> takes;
  const ManifestTake* find(const std::string& id) const;
};

ManifestTake read_manifest_take(const xmlNode* take);

// Folders a manifest's takes may come from: the manifest's own folder, Debian's assimp test models
// (/usr/share/assimp/models), and those in $RINGSIDE_TAKE_ROOTS (':'-separated).
std::vector<std::string> take_roots(const std::string& manifest_path);
// Why `t`'s path may not be read ("" when it may): it must name a .bvh file (format bvh) or an
// .amc motion with its .asf skeleton (format asf) inside one of the
// take_roots, links resolved. Checked by lint (rule take-path) and by load_manifest, so a manifest
// can never make a command read, hash or echo a file it was not meant to.
std::string take_path_problem(const ManifestTake& t, const std::string& manifest_path);
Manifest read_manifest(const XmlDocument& doc);
// Reads, validates and returns a manifest; the first problem is the error.
Result<Manifest> load_manifest(const std::string& path);

// A time in a repertoire: seconds ("12.5", "12.5s") or frames of the take ("1250f").
struct ClipTime {
  double value = 0;
  bool frames = false;
  double seconds(double frame_rate) const { return frames ? value / frame_rate : value; }
};
std::optional<ClipTime> parse_clip_time(const std::string& text);

struct ClipAttribute {
  std::string name, source;
  double weight = 0;
  int line = 0;
};

struct ClipEvent {
  std::string type, joint, target, name, time_text;
  ClipTime time;
  int line = 0;
};

struct ClipSpec {
  std::string id, action;
  // Punches: "lead" or "rear" (the `hand` attribute); empty when not given. Derived clips inherit it.
  std::string hand;
  bool derived = false;
  // Captured clips.
  std::string take;
  ClipTime start, end;
  // Derived clips.
  std::string from, method;
  std::optional<double> angle, factor;
  std::vector<ClipAttribute> attributes;
  std::vector<ClipEvent> events;
  std::string note;
  int line = 0;
};

struct Repertoire {
  std::string path;
  std::string manifest;  // as written, relative to the repertoire file
  std::vector<ClipSpec> clips;
  int line = 0;
  const ClipSpec* find(const std::string& id) const;
  std::string manifest_path() const;  // resolved against the repertoire's folder
};
Repertoire read_repertoire(const XmlDocument& doc);

struct Profile {
  std::string name, archetype, handedness;
  std::string performer;  // <performer>: the bout asset's performer id ("" = the asset's first)
  double skill = 0, style = 0, strength = 0;
  struct Energy {
    double max = 0, start = 0, move_drain_per_second = 0, punch_drain = 0, rest_recovery_per_second = 0,
           land_boost = 0, tired = 0;
    int line = 0;
  } energy;
  std::map<std::string, std::string> colours;
  struct Adjustment {
    std::string condition;
    double alpha = 1;
    int line = 0;
  };
  std::vector<Adjustment> adjustments;
  struct Learning {
    bool present = false;
    double reward_step = 0.1, punish_step = 0.1, min_alpha = 0.1, max_alpha = 10;
    int line = 0;
  } learning;
  int line = 0;
};
Profile read_profile(const XmlDocument& doc);
// The profile as XML (profile.xsd), e.g. with learned adjustments; read_profile reads it back.
std::string write_profile(const Profile& p);

struct IntentionTree {
  struct Node {
    bool leaf = false;
    std::string name;  // condition (inner node) or intention (leaf)
    int then_child = -1, else_child = -1;
    int line = 0;
  };
  std::vector<Node> nodes;  // nodes[0] is the root
};
IntentionTree read_intention_tree(const XmlDocument& doc);

// A tuning file (tuning.xsd) as its numbers, in document order, each named by its path of element
// names and its attribute ("behaviour.footwork.standOffM", "rules.punches.jab.damage"): the tools
// map the names onto the runtime's structs (simreport::load_tuning), lint checks their relations.
struct TuningValue {
  std::string name, attribute;
  double value = 0;
  int line = 0;
};
struct Tuning {
  std::vector<TuningValue> values;
  const TuningValue* find(const std::string& name) const;
};
Tuning read_tuning(const XmlDocument& doc);

}  // namespace ringside::pipeline
