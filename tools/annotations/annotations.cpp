#include "ringside/annotations/annotations.hpp"

#include <charconv>
#include <cmath>
#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include <libxml/tree.h>

#include "ringside/infra/file_io.hpp"

namespace ringside::pipeline {

namespace schemas {
// Generated from annotations/schemas/*.xsd (tools/CMakeLists.txt).
extern const char* const takes;
extern const char* const repertoire;
extern const char* const profile;
extern const char* const intention_tree;
extern const char* const tuning;
}  // namespace schemas

std::string_view schema_for(const std::string& root) {
  if (root == "takes") return schemas::takes;
  if (root == "repertoire") return schemas::repertoire;
  if (root == "profile") return schemas::profile;
  if (root == "intentionTree") return schemas::intention_tree;
  if (root == "tuning") return schemas::tuning;
  return {};
}

namespace {

double to_double(const std::string& s, double fallback = 0) {
  double v = fallback;
  const char* b = s.data();
  const char* e = b + s.size();
  while (b < e && (*b == ' ' || *b == '+')) ++b;
  auto [p, ec] = std::from_chars(b, e, v);
  if (ec != std::errc()) {
    // xs:double also admits INF, -INF and NaN: keep them, so that lint can say they are not finite.
    if (s == "INF") return HUGE_VAL;
    if (s == "-INF") return -HUGE_VAL;
    if (s == "NaN") return std::nan("");
    return fallback;
  }
  return v;
}

}  // namespace

const ManifestTake* Manifest::find(const std::string& id) const {
  for (const auto& t : takes)
    if (t.id == id) return &t;
  return nullptr;
}

ManifestTake read_manifest_take(const xmlNode* n) {
  ManifestTake t;
  t.id = xml_attr(n, "id");
  t.path = xml_attr(n, "path");
  t.sha256 = xml_attr(n, "sha256");
  t.package = xml_attr(n, "package");
  t.format = xml_attr(n, "format");
  t.skeleton = xml_attr(n, "skeleton");
  t.skeleton_sha256 = xml_attr(n, "skeletonSha256");
  t.performer = xml_has(n, "performer") ? xml_attr(n, "performer") : t.id;
  t.line = xml_line(n);
  for (auto* fr : xml_children(n, "frameRate")) {
    t.frame_rate = to_double(xml_attr(fr, "hz"));
    const double frames = to_double(xml_attr(fr, "frames"));  // the XSD bounds it below, not above
    t.frames = frames >= 0 && frames <= 2e9 ? static_cast<int>(frames) : 0;
  }
  for (auto* c : xml_children(n, "clean")) {
    const auto flag = [&](const char* name, bool fallback) {
      const std::string v = xml_attr(c, name);
      return v.empty() ? fallback : (v == "true" || v == "1");
    };
    t.clean.present = true;
    t.clean.trim = flag("trim", true);
    t.clean.continuity = flag("continuity", true);
    t.clean.filter = flag("filter", true);
    t.clean.contacts = flag("contacts", true);
    t.clean.lock_feet = flag("lockFeet", false);
    const std::string hz = xml_attr(c, "filterHz");
    t.clean.filter_hz = hz.empty() ? 0 : to_double(hz);
    t.clean.line = xml_line(c);
  }
  return t;
}

Manifest read_manifest(const XmlDocument& doc) {
  Manifest m;
  m.path = doc.path();
  for (auto* t : xml_children(doc.root(), "take")) {
    m.takes.push_back(read_manifest_take(t));
    // A relative path is relative to the manifest's folder (project-made takes live beside it).
    for (auto* path : {&m.takes.back().path, &m.takes.back().skeleton})
      if (!path->empty() && std::filesystem::path(*path).is_relative())
        *path = (std::filesystem::path(doc.path()).parent_path() / *path).lexically_normal().string();
  }
  return m;
}

std::vector<std::string> take_roots(const std::string& manifest_path) {
  std::vector<std::string> roots{std::filesystem::path(manifest_path).parent_path().lexically_normal().string(),
                                 "/usr/share/assimp/models"};
  if (roots[0].empty()) roots[0] = ".";
  if (const char* extra = std::getenv("RINGSIDE_TAKE_ROOTS"))
    for (std::string_view rest(extra); !rest.empty();) {
      const size_t colon = std::min(rest.find(':'), rest.size());
      if (colon > 0) roots.emplace_back(rest.substr(0, colon));
      rest.remove_prefix(std::min(colon + 1, rest.size()));
    }
  return roots;
}

namespace {
std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (auto& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

std::string outside_roots_problem(const ManifestTake& t, const std::string& path, const std::string& manifest_path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path real = fs::weakly_canonical(path, ec);
  if (ec) return "take '" + t.id + "': cannot resolve " + path;
  std::string tried;
  for (const auto& root : take_roots(manifest_path)) {
    const fs::path r = fs::weakly_canonical(root, ec);
    if (ec) continue;
    const auto rel = real.lexically_relative(r);
    if (!rel.empty() && *rel.begin() != ".." && rel.is_relative()) return {};
    tried += (tried.empty() ? "" : ", ") + r.string();
  }
  return "take '" + t.id + "': " + path + " is outside the folders takes may come from (" + tried +
         "; add one to RINGSIDE_TAKE_ROOTS, separated by ':')";
}
}  // namespace

std::string take_path_problem(const ManifestTake& t, const std::string& manifest_path) {
  if (t.format == "asf") {
    if (lower_extension(t.path) != ".amc") return "take '" + t.id + "': " + t.path + " is not an AMC motion (an asf take's path must end in .amc)";
    if (t.skeleton.empty()) return "take '" + t.id + "': an asf take names its ASF skeleton (attribute skeleton)";
    if (lower_extension(t.skeleton) != ".asf") return "take '" + t.id + "': " + t.skeleton + " is not an ASF skeleton (skeleton must end in .asf)";
    if (auto why = outside_roots_problem(t, t.skeleton, manifest_path); !why.empty()) return why;
  } else if (lower_extension(t.path) != ".bvh") {
    return "take '" + t.id + "': " + t.path + " is not a BVH file (a take's path must end in .bvh)";
  }
  return outside_roots_problem(t, t.path, manifest_path);
}

Result<Manifest> load_manifest(const std::string& path) {
  auto text = read_file(path);
  if (!text) return text.error();
  auto doc = XmlDocument::parse(std::move(text).value(), path);
  std::vector<Diagnostic> findings = doc.parse_findings();
  if (doc.root() && xml_name(doc.root()) != "takes")
    findings.push_back(doc.at(doc.root(), Severity::Error, "not a take manifest (root element <" + xml_name(doc.root()) + ">)"));
  if (findings.empty()) doc.validate(schema_for("takes"), "takes.xsd", findings);
  if (!findings.empty()) return Error{ErrorKind::BadInput, findings.front()};
  Manifest m = read_manifest(doc);
  for (const auto& t : m.takes)
    if (auto why = take_path_problem(t, path); !why.empty()) {
      Diagnostic d = doc.at_line(t.line, Severity::Error, why, "path");
      return Error{ErrorKind::BadInput, d};
    }
  return m;
}

std::optional<ClipTime> parse_clip_time(const std::string& text) {
  if (text.empty()) return std::nullopt;
  ClipTime t;
  std::string body = text;
  if (body.back() == 'f') { t.frames = true; body.pop_back(); }
  else if (body.back() == 's') body.pop_back();
  const char* b = body.data();
  const char* e = b + body.size();
  auto [p, ec] = std::from_chars(b, e, t.value);
  if (ec != std::errc() || p != e || !std::isfinite(t.value) || t.value < 0) return std::nullopt;
  return t;
}

const ClipSpec* Repertoire::find(const std::string& id) const {
  for (const auto& c : clips)
    if (c.id == id) return &c;
  return nullptr;
}

std::string Repertoire::manifest_path() const {
  std::filesystem::path p(manifest);
  if (p.is_absolute()) return p.string();
  return (std::filesystem::path(path).parent_path() / p).lexically_normal().string();
}

Repertoire read_repertoire(const XmlDocument& doc) {
  Repertoire r;
  r.path = doc.path();
  const xmlNode* root = doc.root();
  r.line = xml_line(root);
  r.manifest = xml_attr(root, "manifest", "../assets_raw/takes.xml");
  for (xmlNode* c = root ? root->children : nullptr; c; c = c->next) {
    const std::string kind = xml_name(c);
    if (kind != "clip" && kind != "derivedClip") continue;
    ClipSpec s;
    s.id = xml_attr(c, "id");
    s.action = xml_attr(c, "action");
    s.line = xml_line(c);
    s.derived = kind == "derivedClip";
    if (s.derived) {
      s.from = xml_attr(c, "from");
      s.method = xml_attr(c, "method");
      if (xml_has(c, "angle")) s.angle = to_double(xml_attr(c, "angle"));
      if (xml_has(c, "factor")) s.factor = to_double(xml_attr(c, "factor"));
    } else {
      s.take = xml_attr(c, "take");
      s.hand = xml_attr(c, "hand");
      s.start = parse_clip_time(xml_attr(c, "start")).value_or(ClipTime{});
      s.end = parse_clip_time(xml_attr(c, "end")).value_or(ClipTime{});
    }
    for (auto* a : xml_children(c, "attribute"))
      s.attributes.push_back({xml_attr(a, "name"), xml_attr(a, "source"), to_double(xml_attr(a, "weight")), xml_line(a)});
    for (auto* e : xml_children(c, "event")) {
      ClipEvent ev;
      ev.type = xml_attr(e, "type");
      ev.joint = xml_attr(e, "joint");
      ev.target = xml_attr(e, "target");
      ev.name = xml_attr(e, "name");
      ev.time_text = xml_attr(e, "time");
      ev.time = parse_clip_time(ev.time_text).value_or(ClipTime{});
      ev.line = xml_line(e);
      s.events.push_back(std::move(ev));
    }
    for (auto* n : xml_children(c, "note")) s.note = xml_text(n);
    r.clips.push_back(std::move(s));
  }
  return r;
}

Profile read_profile(const XmlDocument& doc) {
  Profile p;
  const xmlNode* root = doc.root();
  p.name = xml_attr(root, "name");
  p.archetype = xml_attr(root, "archetype");
  p.line = xml_line(root);
  for (auto* n : xml_children(root)) {
    const std::string k = xml_name(n);
    if (k == "skill") p.skill = to_double(xml_text(n));
    else if (k == "style") p.style = to_double(xml_text(n));
    else if (k == "strength") p.strength = to_double(xml_text(n));
    else if (k == "handedness") p.handedness = xml_text(n);
    else if (k == "performer") p.performer = xml_text(n);
    else if (k == "energy") {
      p.energy.max = to_double(xml_attr(n, "max"));
      p.energy.start = xml_has(n, "start") ? to_double(xml_attr(n, "start")) : p.energy.max;
      p.energy.move_drain_per_second = to_double(xml_attr(n, "moveDrainPerSecond"));
      p.energy.punch_drain = to_double(xml_attr(n, "punchDrain"));
      p.energy.rest_recovery_per_second = to_double(xml_attr(n, "restRecoveryPerSecond"));
      p.energy.land_boost = to_double(xml_attr(n, "landBoost"));
      p.energy.tired = to_double(xml_attr(n, "tired"));
      p.energy.line = xml_line(n);
    } else if (k == "colours") {
      for (const char* c : {"skin", "trunks", "gloves", "shoes"}) p.colours[c] = xml_attr(n, c);
    } else if (k == "adjustments") {
      for (auto* a : xml_children(n, "adjustment"))
        p.adjustments.push_back({xml_attr(a, "condition"), to_double(xml_attr(a, "alpha"), 1), xml_line(a)});
    } else if (k == "learning") {
      p.learning = {true, to_double(xml_attr(n, "rewardStep")), to_double(xml_attr(n, "punishStep")),
                    to_double(xml_attr(n, "minAlpha")), to_double(xml_attr(n, "maxAlpha")), xml_line(n)};
    }
  }
  return p;
}

namespace {
std::string xml_escape(const std::string& t) {
  std::string o;
  for (char c : t) {
    switch (c) {
      case '&': o += "&amp;"; break;
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '"': o += "&quot;"; break;
      default: o += c;
    }
  }
  return o;
}
}  // namespace

std::string write_profile(const Profile& p) {
  const auto num = [](double v) { std::ostringstream s; s.precision(9); s << v; return s.str(); };
  std::ostringstream x;
  x << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<profile version=\"1\" name=\"" << xml_escape(p.name) << "\"";
  if (!p.archetype.empty()) x << " archetype=\"" << xml_escape(p.archetype) << "\"";
  x << ">\n  <skill>" << num(p.skill) << "</skill>\n  <style>" << num(p.style) << "</style>\n  <strength>" << num(p.strength)
    << "</strength>\n";
  const auto& e = p.energy;
  x << "  <energy max=\"" << num(e.max) << "\" start=\"" << num(e.start) << "\" moveDrainPerSecond=\"" << num(e.move_drain_per_second)
    << "\" punchDrain=\"" << num(e.punch_drain) << "\" restRecoveryPerSecond=\"" << num(e.rest_recovery_per_second)
    << "\" landBoost=\"" << num(e.land_boost) << "\" tired=\"" << num(e.tired) << "\"/>\n";
  x << "  <handedness>" << xml_escape(p.handedness) << "</handedness>\n  <colours";
  for (const char* c : {"skin", "trunks", "gloves", "shoes"}) {
    auto it = p.colours.find(c);
    x << " " << c << "=\"" << (it == p.colours.end() ? std::string("#808080") : xml_escape(it->second)) << "\"";
  }
  x << "/>\n";
  if (!p.performer.empty()) x << "  <performer>" << xml_escape(p.performer) << "</performer>\n";
  if (p.learning.present)
    x << "  <learning rewardStep=\"" << num(p.learning.reward_step) << "\" punishStep=\"" << num(p.learning.punish_step)
      << "\" minAlpha=\"" << num(p.learning.min_alpha) << "\" maxAlpha=\"" << num(p.learning.max_alpha) << "\"/>\n";
  if (!p.adjustments.empty()) {
    x << "  <adjustments>\n";
    for (const auto& a : p.adjustments)
      x << "    <adjustment condition=\"" << xml_escape(a.condition) << "\" alpha=\"" << num(a.alpha) << "\"/>\n";
    x << "  </adjustments>\n";
  }
  x << "</profile>\n";
  return x.str();
}

namespace {

int read_tree_node(const xmlNode* n, IntentionTree& tree) {
  const int index = static_cast<int>(tree.nodes.size());
  tree.nodes.push_back({});
  tree.nodes[index].line = xml_line(n);
  if (xml_name(n) == "intention") {
    tree.nodes[index].leaf = true;
    tree.nodes[index].name = xml_attr(n, "name");
    return index;
  }
  tree.nodes[index].name = xml_attr(n, "condition");
  for (const char* branch : {"then", "else"}) {
    auto b = xml_children(n, branch);
    if (b.empty()) continue;
    auto inner = xml_children(b[0]);
    if (inner.empty()) continue;
    int child = read_tree_node(inner[0], tree);
    (branch[0] == 't' ? tree.nodes[index].then_child : tree.nodes[index].else_child) = child;
  }
  return index;
}

}  // namespace

IntentionTree read_intention_tree(const XmlDocument& doc) {
  IntentionTree t;
  auto top = xml_children(doc.root(), "if");
  if (!top.empty()) read_tree_node(top[0], t);
  return t;
}

namespace {

void read_tuning_values(const xmlNode* n, const std::string& prefix, Tuning& t) {
  for (const xmlAttr* a = n->properties; a; a = a->next) {
    const std::string attribute = reinterpret_cast<const char*>(a->name);
    t.values.push_back({prefix + "." + attribute, attribute, to_double(xml_attr(n, attribute.c_str())), xml_line(n)});
  }
  for (const xmlNode* c : xml_children(n))
    if (xml_name(c) != "description") read_tuning_values(c, prefix.empty() ? xml_name(c) : prefix + "." + xml_name(c), t);
}

}  // namespace

const TuningValue* Tuning::find(const std::string& name) const {
  for (const auto& v : values)
    if (v.name == name) return &v;
  return nullptr;
}

Tuning read_tuning(const XmlDocument& doc) {
  Tuning t;
  // The root's own attributes (version) are not numbers of the bout.
  for (const xmlNode* c : xml_children(doc.root()))
    if (xml_name(c) != "description") read_tuning_values(c, xml_name(c), t);
  return t;
}

}  // namespace ringside::pipeline
