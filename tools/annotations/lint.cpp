#include "ringside/annotations/lint.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>
#include <unordered_map>

#include "ringside/core/vocabulary.hpp"
#include "ringside/annotations/annotations.hpp"
#include "ringside/annotations/runtime_forms.hpp"
#include "ringside/mocap/bvh.hpp"
#include "ringside/infra/file_io.hpp"
#include "ringside/infra/format.hpp"

namespace ringside::pipeline {

namespace bv = ringside::vocabulary;

int LintResult::errors() const {
  int n = 0;
  for (const auto& f : findings) n += f.where.severity == Severity::Error;
  return n;
}
int LintResult::warnings() const {
  int n = 0;
  for (const auto& f : findings) n += f.where.severity == Severity::Warning;
  return n;
}

std::optional<Diagnostic> load_refusal(const LintResult& result, const std::string& kind, const std::string& what) {
  const auto first_error = [&]() -> std::optional<Diagnostic> {
    for (const auto& f : result.findings)
      if (f.where.severity == Severity::Error) return f.where;
    return std::nullopt;
  };
  // No kind: the document did not parse or its root is unknown, and the finding says where.
  if (result.kind.empty())
    if (auto e = first_error()) return e;
  if (result.kind != kind)
    return Diagnostic{result.path, 0, 0, Severity::Error, "is not " + what + " (root element <" + result.kind + ">)"};
  return first_error();
}

namespace {

struct Linter {
  const XmlDocument& doc;
  const LintOptions& opt;
  LintResult& out;
  std::map<std::string, std::set<std::string>> joints_of_take;  // take id -> joint names (take_joints)

  void add(Diagnostic d, const char* code) { out.findings.push_back({std::move(d), code}); }
  void error(int line, const char* code, std::string msg, const char* attr = nullptr) {
    add(doc.at_line(line, Severity::Error, std::move(msg), attr), code);
  }
  void warning(int line, const char* code, std::string msg, const char* attr = nullptr) {
    add(doc.at_line(line, Severity::Warning, std::move(msg), attr), code);
  }

  // Hashes (once per path) and compares with the manifest.
  void check_take_file(const ManifestTake& t, int line, const char* attr) {
    check_file(t, t.path, t.sha256, line, attr);
    if (!t.skeleton.empty()) check_file(t, t.skeleton, t.skeleton_sha256, line, "skeletonSha256");
  }
  void check_file(const ManifestTake& t, const std::string& path, const std::string& sha256, int line, const char* attr) {
    static std::map<std::string, std::string> cache;  // path -> sha256 (lint is single-threaded)
    auto it = cache.find(path);
    if (it == cache.end()) {
      auto f = MappedFile::open(path);
      it = cache.emplace(path, f ? sha256_hex(f->bytes()) : std::string()).first;
    }
    const std::string from = t.package.empty() ? "committed in the repository" : "Debian package " + t.package;
    if (it->second.empty())
      error(line, "take-missing", "take '" + t.id + "': " + path + " is not installed (" + from + ")", attr);
    else if (it->second != sha256)
      error(line, "take-hash", "take '" + t.id + "': " + path + " has sha256 " + it->second + ", the manifest says " + sha256, attr);
  }

  void manifest() {
    Manifest m = read_manifest(doc);
    std::set<std::string> paths;
    for (const auto& t : m.takes) {
      if (!paths.insert(t.path).second) warning(t.line, "duplicate-path", "take '" + t.id + "' repeats the path " + t.path, "path");
      if (auto why = take_path_problem(t, doc.path()); !why.empty()) {
        error(t.line, "take-path", why, "path");
        continue;  // never hash (or otherwise read) a file outside the allowed folders
      }
      if (opt.check_hashes) check_take_file(t, t.line, "sha256");
      // Cleaning choices that cannot work on this take (docs/clean.md).
      if (t.clean.present && t.clean.filter && t.clean.filter_hz > 0 && t.frame_rate > 0 && t.clean.filter_hz >= 0.45 * t.frame_rate)
        error(t.clean.line, "clean-filter", "take '" + t.id + "': filterHz " + format_number(t.clean.filter_hz, "%g") +
                                                " is not below 0.45 x the take's " + format_number(t.frame_rate, "%g") +
                                                " Hz (the filter would do nothing; omit filterHz to choose it from the noise)",
              "filterHz");
      if (t.clean.present && !t.clean.filter && t.clean.filter_hz > 0)
        warning(t.clean.line, "clean-filter", "take '" + t.id + "': filterHz is set but filter=\"false\"", "filterHz");
      if (t.clean.present && t.clean.lock_feet && !t.clean.contacts)
        error(t.clean.line, "clean-contacts", "take '" + t.id + "': lockFeet needs the foot contacts (contacts=\"true\")", "lockFeet");
    }
  }

  // The joint names of a take's BVH (read once per take; empty when it cannot be read).
  const std::set<std::string>& take_joints(const ManifestTake& t) {
    auto it = joints_of_take.find(t.id);
    if (it != joints_of_take.end()) return it->second;
    std::set<std::string> names;
    if (auto b = read_bvh(t.path); b.ok())
      for (const auto& j : b->joints) names.insert(j.name);
    return joints_of_take.emplace(t.id, std::move(names)).first->second;
  }

  // The manifest the repertoire refers to; false (with the finding) when it cannot be used.
  bool load_repertoire_manifest(const Repertoire& r, const std::string& mpath, Manifest& manifest) {
    auto loaded = load_manifest(mpath);
    if (loaded) {
      manifest = std::move(loaded).value();
      return true;
    }
    // A problem inside the manifest is reported at its own file and line (what is wrong is
    // there); a manifest that cannot be read at all, at the repertoire's manifest attribute.
    if (loaded.error().where.line > 0)
      add(loaded.error().where, "manifest");
    else
      error(r.line, "manifest", "cannot use the take manifest " + mpath + ": " + loaded.error().format(), "manifest");
    return false;
  }

  // A clip's id, action and attributes against the vocabulary.
  void check_clip_names(const ClipSpec& c, std::map<std::string, int>& ids) {
    if (auto [it, fresh] = ids.emplace(c.id, c.line); !fresh)
      error(c.line, "duplicate-id", "clip id '" + c.id + "' is already used at line " + std::to_string(it->second), "id");
    if (!bv::is_action(c.action))
      error(c.line, "unknown-action", "clip '" + c.id + "': action '" + c.action + "' is not in the vocabulary (docs/annotations.md)", "action");
    std::set<std::string> seen;
    for (const auto& a : c.attributes) {
      if (!bv::is_attribute(a.name))
        error(a.line, "unknown-attribute", "clip '" + c.id + "': attribute '" + a.name + "' is not in the vocabulary", "name");
      if (!seen.insert(a.name).second)
        error(a.line, "duplicate-attribute", "clip '" + c.id + "': attribute '" + a.name + "' is given twice", "name");
      if (!std::isfinite(a.weight))
        error(a.line, "non-finite-weight", "clip '" + c.id + "': the weight of '" + a.name + "' is not finite", "weight");
    }
  }

  // A punch's hand (data, the clip's `hand`): a jab is the lead hand's, a cross the rear's; a punch
  // in a finished repertoire says which hand throws it. (The hand is not measured against the
  // impact joint's side: the stance is not in the manifest.)
  void check_hand(const ClipSpec& c, bool draft) {
    const bool punch = c.action == "jab" || c.action == "cross" || c.action == "hook" || c.action == "uppercut";
    if (!punch) {
      if (!c.hand.empty()) warning(c.line, "hand", "clip '" + c.id + "': hand=\"" + c.hand + "\" on a " + c.action + ", which is not a punch", "hand");
      return;
    }
    if (c.action == "jab" && c.hand == "rear")
      warning(c.line, "hand", "clip '" + c.id + "': a jab is thrown by the lead hand, not the rear (a rear straight is a cross)", "hand");
    else if (c.action == "cross" && c.hand == "lead")
      warning(c.line, "hand", "clip '" + c.id + "': a cross is thrown by the rear hand, not the lead (a lead straight is a jab)", "hand");
    else if (c.hand.empty() && !c.derived && !draft)
      warning(c.line, "hand", "clip '" + c.id + "': a " + c.action + " names its hand (hand=\"lead\" or \"rear\")", "id");
  }

  // A captured clip's span and events against its take.
  void check_captured_clip(const ClipSpec& c, const ManifestTake& take) {
    const double rate = take.frame_rate, duration = take.duration();
    const double start = c.start.seconds(rate), end = c.end.seconds(rate);
    if (!(start < end))
      error(c.line, "empty-clip", "clip '" + c.id + "': start " + fmt(start) + " s is not before end " + fmt(end) + " s", "start");
    if (end > duration + 0.5 / rate)
      error(c.line, "clip-outside-take", "clip '" + c.id + "': end " + fmt(end) + " s is past the end of take '" + take.id +
                                              "' (" + fmt(duration) + " s)", "end");
    for (const auto& e : c.events) {
      const double t = e.time.seconds(rate);
      if (t < start - 1e-9 || t > end + 1e-9)
        error(e.line, "event-outside-clip", "clip '" + c.id + "': " + e.type + " event at " + fmt(t) + " s lies outside the clip (" +
                                                fmt(start) + "-" + fmt(end) + " s)", "time");
      if ((e.type == "impact" || e.type == "contact" || e.type == "lift") && e.joint.empty())
        error(e.line, "event-joint", "clip '" + c.id + "': a " + e.type + " event names its joint", "type");
      if (e.type == "impact" && e.target.empty())
        error(e.line, "event-target", "clip '" + c.id + "': an impact event names its target (head or body)", "type");
      if (!e.joint.empty()) {
        const auto& names = take_joints(take);
        if (!names.empty() && !names.count(e.joint))
          error(e.line, "unknown-joint", "clip '" + c.id + "': joint '" + e.joint + "' is not in take '" + take.id + "'", "joint");
      }
    }
  }

  // Derived clips: their source exists, no cycles, and their parameters. Linear in the clips (a
  // repertoire may hold 20,000 elements): ids are looked up in a map, and each clip's chain of
  // sources is followed once, not once per clip on it.
  void check_derived_clips(const Repertoire& r) {
    const size_t n = r.clips.size();
    std::unordered_map<std::string, size_t> first_with_id;  // as Repertoire::find: the first clip of an id
    for (size_t k = 0; k < n; ++k) first_with_id.emplace(r.clips[k].id, k);
    const auto source = [&](size_t k) -> size_t {
      if (!r.clips[k].derived) return n;
      auto it = first_with_id.find(r.clips[k].from);
      return it == first_with_id.end() ? n : it->second;
    };
    // Each derived clip has one source: chains end in a captured clip, a missing source, or a loop.
    enum : char { kUnseen, kOnWalk, kDone };
    std::vector<char> state(n, kUnseen);
    std::vector<size_t> loop_length(n, 0);  // > 0: the clip lies on a loop of that many clips
    std::vector<size_t> walk;
    for (size_t k = 0; k < n; ++k) {
      walk.clear();
      size_t j = k;
      for (; j < n && r.clips[j].derived && state[j] == kUnseen; j = source(j)) {
        state[j] = kOnWalk;
        walk.push_back(j);
      }
      if (j < n && state[j] == kOnWalk) {
        const auto from = std::find(walk.begin(), walk.end(), j);
        for (auto w = from; w != walk.end(); ++w) loop_length[*w] = static_cast<size_t>(walk.end() - from);
      }
      for (size_t w : walk) state[w] = kDone;
    }
    for (size_t k = 0; k < n; ++k) {
      const ClipSpec& c = r.clips[k];
      if (!c.derived) continue;
      if (!first_with_id.count(c.from)) {
        error(c.line, "unknown-source", "derived clip '" + c.id + "': no clip '" + c.from + "' to derive it from", "from");
        continue;
      }
      if (loop_length[k] > 0) {
        // The loop from this clip round to itself; a long one is shortened (each clip on it is reported).
        std::string chain = c.id;
        size_t j = source(k);
        for (size_t steps = 0; steps < loop_length[k] && steps < 16; ++steps, j = source(j)) chain += " -> " + r.clips[j].id;
        if (loop_length[k] > 16) chain += " -> ... (a loop of " + std::to_string(loop_length[k]) + " clips)";
        error(c.line, "derivation-cycle", "derived clip '" + c.id + "' derives from itself (" + chain + ")", "from");
      }
      if (c.method == "yawWarp" && !(c.angle && std::isfinite(*c.angle)))
        error(c.line, "derivation-parameter", "derived clip '" + c.id + "': yawWarp needs a finite angle (degrees)", "method");
      if (c.method == "retime" && !(c.factor && std::isfinite(*c.factor) && *c.factor > 0))
        error(c.line, "derivation-parameter", "derived clip '" + c.id + "': retime needs a positive factor", "method");
      if (!c.events.empty())
        warning(c.events.front().line, "derived-events", "derived clip '" + c.id + "': events are derived from the source clip; these are ignored");
    }
  }

  // Every action the runtime needs is performed by some clip (an error, or a warning in a draft).
  void check_coverage(const Repertoire& r) {
    std::set<std::string> performed;
    for (const auto& c : r.clips) performed.insert(c.action);
    const bool draft = xml_attr(doc.root(), "draft") == "true" || xml_attr(doc.root(), "draft") == "1";
    for (const auto& a : bv::kActions) {
      if (performed.count(std::string(a.name))) continue;
      const std::string who = std::string(a.needed_by) + (a.needed_by == "bout" ? " simulation" : " routine");
      if (a.required)
        add(doc.at_line(r.line, draft ? Severity::Warning : Severity::Error,
                        "no clip performs '" + std::string(a.name) + "', which the " + who + " needs"),
            "missing-action");
      else
        add(doc.at_line(r.line, Severity::Warning,
                        "no clip performs '" + std::string(a.name) + "': the " + who + " will play '" +
                            std::string(a.fallback) + "' instead"),
            "optional-action");
    }
  }

  void repertoire() {
    Repertoire r = read_repertoire(doc);
    Manifest manifest;
    const std::string mpath = r.manifest_path();
    const bool loaded = load_repertoire_manifest(r, mpath, manifest);
    std::map<std::string, int> ids;
    std::set<std::string> hashed;
    const bool draft = xml_attr(doc.root(), "draft") == "true" || xml_attr(doc.root(), "draft") == "1";
    for (const auto& c : r.clips) {
      check_clip_names(c, ids);
      check_hand(c, draft);
      if (c.derived) continue;
      const ManifestTake* take = manifest.find(c.take);
      if (!take) {
        if (loaded) error(c.line, "unknown-take", "clip '" + c.id + "': take '" + c.take + "' is not in " + mpath, "take");
        continue;
      }
      if (opt.check_hashes && hashed.insert(take->id).second) check_take_file(*take, c.line, "take");
      check_captured_clip(c, *take);
    }
    check_derived_clips(r);
    if (opt.check_coverage) check_coverage(r);
  }

  static std::string fmt(double v) { return format_number(v, "%.3f"); }
};

}  // namespace

Result<LintResult> lint_file(const std::string& path, const LintOptions& options, RuntimeForms* forms) {
  auto text = read_file(path);
  if (!text) return text.error();
  LintResult res;
  res.path = path;
  auto doc = XmlDocument::parse(std::move(text).value(), path);
  for (const auto& d : doc.parse_findings()) res.findings.push_back({d, "xml"});
  if (!doc.root()) return res;
  res.kind = xml_name(doc.root());
  std::string_view xsd = schema_for(res.kind);
  if (xsd.empty()) {
    res.findings.push_back({doc.at(doc.root(), Severity::Error,
                                   "unknown annotation file: root element <" + res.kind +
                                       "> (expected takes, repertoire, profile, intentionTree or tuning)"),
                            "unknown-kind"});
    res.kind.clear();
    return res;
  }
  std::vector<Diagnostic> schema_findings;
  static const std::map<std::string, const char*> names = {
      {"takes", "takes.xsd"}, {"repertoire", "repertoire.xsd"}, {"profile", "profile.xsd"}, {"intentionTree", "intention_tree.xsd"}, {"tuning", "tuning.xsd"}};
  doc.validate(xsd, names.at(res.kind), schema_findings);
  for (auto& d : schema_findings) res.findings.push_back({std::move(d), "schema"});
  if (!schema_findings.empty()) return res;  // semantic checks assume a valid document
  Linter l{doc, options, res, {}};
  if (res.kind == "takes") l.manifest();
  else if (res.kind == "repertoire") l.repertoire();
  else if (res.kind == "profile") {
    auto p = build_profile(doc, res.findings);
    if (forms && !res.errors()) forms->profile = std::move(p);
  } else if (res.kind == "tuning") {
    auto t = build_tuning(doc, res.findings);
    if (forms && !res.errors()) forms->tuning = std::move(t);
  } else {
    auto t = build_intention_tree(doc, res.findings);
    if (forms && !res.errors()) forms->tree = std::move(t);
  }
  return res;
}

nlohmann::json to_json(const std::vector<LintResult>& results) {
  nlohmann::json files = nlohmann::json::array();
  int errors = 0, warnings = 0;
  for (const auto& r : results) {
    nlohmann::json f = nlohmann::json::array();
    for (const auto& x : r.findings)
      f.push_back({{"line", x.where.line},
                   {"column", x.where.column},
                   {"severity", x.where.severity == Severity::Error ? "error" : x.where.severity == Severity::Warning ? "warning" : "note"},
                   {"code", x.code},
                   {"message", x.where.message},
                   {"text", x.where.format()}});
    errors += r.errors();
    warnings += r.warnings();
    files.push_back({{"path", r.path}, {"kind", r.kind}, {"errors", r.errors()}, {"warnings", r.warnings()}, {"findings", f}});
  }
  return {{"files", files}, {"errors", errors}, {"warnings", warnings}};
}

}  // namespace ringside::pipeline
