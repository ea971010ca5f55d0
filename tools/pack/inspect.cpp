#include "ringside/pack/inspect.hpp"

#include "ringside/motion/clean.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <set>

#include "ringside/core/vocabulary.hpp"
#include "ringside/mocap/bvh.hpp"
#include "ringside/mocap/take_files.hpp"
#include "ringside/infra/file_io.hpp"
#include "ringside/infra/format.hpp"
#include "ringside/pack/pack.hpp"
#include "ringside/mocap/pose.hpp"
#include "ringside/mocap/take_gltf.hpp"
#include "ringside/sim/realism.hpp"
#include "ringside/simreport/realism.hpp"

namespace ringside::pipeline {

namespace {

std::uint32_t le32(const std::string& b, size_t at) {
  std::uint32_t v = 0;
  for (int i = 0; i < 4; ++i) v |= static_cast<std::uint32_t>(static_cast<unsigned char>(b[at + i])) << (8 * i);
  return v;
}

void summarise_take(const Take& take, Summary& s) {
  // Depth-first listing (nodes are stored parents first).
  std::vector<int> depth(take.nodes.size(), 0);
  std::vector<int> roots;
  const auto kids = take.child_lists(&roots);
  std::vector<int> stack(roots.rbegin(), roots.rend());
  while (!stack.empty()) {
    int i = stack.back();
    stack.pop_back();
    const auto& n = take.nodes[i];
    if (n.parent >= 0) depth[i] = depth[n.parent] + 1;
    s.joints.push_back({n.name, n.parent, depth[i], n.end_site, ""});
    for (auto it = kids[i].rbegin(); it != kids[i].rend(); ++it) stack.push_back(*it);
  }
  s.joint_count = take.joint_count();
  s.end_site_count = static_cast<int>(take.nodes.size()) - s.joint_count;
  s.frame_rate = take.frame_rate;
  s.standing_height_m = rest_height(take);
  for (const auto& a : take.animations) {
    AnimationSummary as;
    as.name = a.name;
    as.tracks = static_cast<int>(a.tracks.size());
    as.duration = a.duration();
    std::set<std::vector<float>> times;
    for (const auto& t : a.tracks) {
      (t.path == TrackPath::Rotation ? as.rotation_tracks : as.translation_tracks)++;
      as.keys += static_cast<std::int64_t>(t.key_count());
      as.frames = std::max(as.frames, static_cast<int>(t.key_count()));
      as.data_bytes += static_cast<std::int64_t>(t.values.size() * 4);
      if (times.insert(t.times).second) as.data_bytes += static_cast<std::int64_t>(t.times.size() * 4);
    }
    // The travel of the animation's motion root: the take's, else (a bout of several performers,
    // each animation on its performer's nodes) the shallowest node the animation translates.
    const Track* root = a.find(take.root(), TrackPath::Translation);
    for (const auto& t : a.tracks)
      if (!root && t.path == TrackPath::Translation) root = &t;
      else if (root && root->node != take.root() && t.path == TrackPath::Translation && depth[t.node] < depth[root->node]) root = &t;
    if (root && !root->values.empty()) {
      const auto& v = root->values;
      const size_t n = root->key_count();
      for (size_t k = 1; k < n; ++k)
        as.root_path_m += std::hypot(v[k * 3] - v[k * 3 - 3], v[k * 3 + 2] - v[k * 3 - 1]);
      as.root_net_m = std::hypot(v[(n - 1) * 3] - v[0], v[(n - 1) * 3 + 2] - v[2]);
    }
    s.animations.push_back(std::move(as));
  }
}

// Jitter and foot sliding of every animation (glTF inputs; a BVH is summarised as ingest reads it,
// unfiltered, which `clean` reports).
void measure_motion(const Take& take, Summary& s) {
  if (!(take.frame_rate > 0)) return;
  for (size_t i = 0; i < take.animations.size(); ++i) {
    auto& as = s.animations[i];
    as.jitter = measure_jitter(take, static_cast<int>(i));
    auto contacts = clip_contacts(take, static_cast<int>(i));
    if (contacts.empty() && i == 0) contacts = stored_contacts(take);
    const SlidingStats st = measure_sliding(take, contacts, static_cast<int>(i));
    as.contacts = st.contacts;
    as.contact_s = st.seconds;
    as.sliding_m = st.travel_m;
  }
}

std::string thousands(std::int64_t v) {
  std::string d = std::to_string(v), out;
  int n = static_cast<int>(d.size());
  for (int i = 0; i < n; ++i) {
    out += d[i];
    if ((n - i - 1) % 3 == 0 && i != n - 1) out += ',';
  }
  return out;
}

std::string f(const char* fmt, double v) { return format_number(v, fmt); }

enum class Format { Glb, Gltf, Bvh, Unknown };

// The performers of a bout asset: each one's nodes (his root's subtree, mesh leaves left out), his
// skin, and his clips by action with how each was made.
void summarise_performers(const nlohmann::json& doc, const Take& take, Summary& s) {
  if (!s.extras.contains("ringside") || !s.extras["ringside"].is_object()) return;
  const auto& list = s.extras["ringside"].value("performers", nlohmann::json::array());
  if (!list.is_array() || !doc.contains("nodes") || !doc["nodes"].is_array()) return;
  const auto& nodes = doc["nodes"];
  for (const auto& e : list) {
    if (!e.is_object()) continue;
    PerformerSummary p;
    p.id = e.value("id", std::string());
    p.stance = e.value("stance", std::string());
    const int root = e.contains("root") && e["root"].is_number_integer() ? e["root"].get<int>() : -1;
    std::vector<int> stack;
    if (root >= 0 && root < static_cast<int>(nodes.size())) stack.push_back(root);
    for (size_t guard = 0; !stack.empty() && guard <= nodes.size(); ++guard) {
      const auto& n = nodes[stack.back()];
      stack.pop_back();
      if (!n.is_object() || (n.contains("mesh") && !n.contains("children"))) continue;
      const bool end = n.contains("extras") && n["extras"].is_object() && n["extras"].contains("ringside") &&
                       n["extras"]["ringside"].is_object() && n["extras"]["ringside"].value("endSite", false);
      ++(end ? p.end_sites : p.joints);
      for (const auto& c : n.value("children", nlohmann::json::array()))
        if (c.is_number_integer() && c.get<int>() >= 0 && c.get<int>() < static_cast<int>(nodes.size())) stack.push_back(c.get<int>());
    }
    const int mesh = e.contains("mesh") && e["mesh"].is_number_integer() ? e["mesh"].get<int>() : -1;
    if (mesh >= 0 && mesh < static_cast<int>(nodes.size()) && nodes[mesh].contains("skin") && doc.contains("skins")) {
      const auto& skins = doc["skins"];
      const auto skin = nodes[mesh]["skin"];
      if (skin.is_number_integer() && skin.get<int>() >= 0 && skin.get<int>() < static_cast<int>(skins.size()))
        p.skin_joints = static_cast<int>(skins[skin.get<int>()].value("joints", nlohmann::json::array()).size());
    }
    for (const auto& c : e.value("clips", nlohmann::json::array())) {
      if (!c.is_number_integer() || c.get<int>() < 0 || c.get<int>() >= static_cast<int>(take.animations.size())) continue;
      const auto& a = take.animations[c.get<int>()];
      const auto& rs = a.extras.contains("ringside") && a.extras["ringside"].is_object() ? a.extras["ringside"] : nlohmann::json::object();
      const std::string action = rs.contains("action") && rs["action"].is_string() ? rs["action"].get<std::string>() : "(none)";
      auto it = std::find_if(p.actions.begin(), p.actions.end(), [&](const auto& x) { return x.first == action; });
      if (it == p.actions.end()) it = p.actions.insert(p.actions.end(), {action, {}});
      it->second.push_back({a.name, rs.contains("derived"), rs.contains("retargeted")});
    }
    s.performers.push_back(std::move(p));
  }
}

// A replay's realism (extras.ringside.realism, written by `ringside bout --export`): its frames
// rebuilt from the recorded local poses, its events, through the meter `ringside sim --realism` uses.
Status measure_replay_realism(const Take& take, Summary& s) {
  const auto& rs = s.extras["ringside"];
  auto parsed = simreport::parse_realism_extras(rs["realism"]);
  if (!parsed) return Error::input(s.path, 0, 0, parsed.error().where.message);
  auto& r = parsed.value();
  const auto names = rs.value("corners", nlohmann::json::array());
  if (!names.is_array() || names.size() != 2 || !names[0].is_string() || !names[1].is_string() || take.animations.empty())
    return Error::input(s.path, 0, 0, "a replay names its two corners and has its bout animation");
  const Animation& anim = take.animations.front();
  // Each corner's node in the take ("<corner>_<name>"), and its tracks.
  std::array<std::vector<const Track*>, 2> rot, trans;
  std::array<std::vector<int>, 2> node;
  size_t frames = 0;
  for (const auto& t : anim.tracks) frames = std::max(frames, t.key_count());
  for (int c = 0; c < 2; ++c) {
    const std::string prefix = names[c].get<std::string>() + "_";
    for (const auto& n : r.nodes[c]) {
      int found = -1;
      for (size_t i = 0; i < take.nodes.size() && found < 0; ++i)
        if (take.nodes[i].name == prefix + n) found = static_cast<int>(i);
      if (found < 0) return Error::input(s.path, 0, 0, "the replay lacks node '" + prefix + n + "' that its realism extras name");
      node[c].push_back(found);
    }
    rot[c].assign(take.nodes.size(), nullptr);
    trans[c].assign(take.nodes.size(), nullptr);
  }
  for (const auto& t : anim.tracks)
    for (int c = 0; c < 2; ++c)
      if (t.node >= 0 && static_cast<size_t>(t.node) < take.nodes.size())
        (t.path == TrackPath::Rotation ? rot[c] : trans[c])[t.node] = &t;
  sim::RealismMeter meter(r.bodies, r.ring_half_size, r.frame_dt);
  std::array<std::vector<anim::Transform>, 2> local, world;
  size_t next_event = 0;
  for (size_t k = 0; k < frames; ++k) {
    for (; next_event < r.events.size() && r.events[next_event].frame <= static_cast<int>(k); ++next_event) meter.add_event(r.events[next_event]);
    for (int c = 0; c < 2; ++c) {
      local[c].resize(node[c].size());
      for (size_t i = 0; i < node[c].size(); ++i) {
        const Node& n = take.nodes[node[c][i]];
        anim::Transform t{{n.translation[0], n.translation[1], n.translation[2]}, {n.rotation[0], n.rotation[1], n.rotation[2], n.rotation[3]}};
        if (const Track* q = rot[c][node[c][i]]; q && q->key_count() > 0) {
          const size_t at = 4 * std::min(k, q->key_count() - 1);
          t.rotation = {q->values[at], q->values[at + 1], q->values[at + 2], q->values[at + 3]};
        }
        if (const Track* p = trans[c][node[c][i]]; p && p->key_count() > 0) {
          const size_t at = 3 * std::min(k, p->key_count() - 1);
          t.translation = {p->values[at], p->values[at + 1], p->values[at + 2]};
        }
        local[c][i] = t;
      }
      sim::world_from_local(r.bodies[c].parents, local[c], world[c]);
    }
    meter.add_frame(world[0], world[1]);
  }
  for (int c = 0; c < 2; ++c) meter.set_intentions(c, r.recover_s[c], r.intention_s[c]);
  meter.set_end(r.clock);
  const auto report = meter.report();
  s.realism = simreport::realism_json(report);
  s.realism_table = simreport::realism_table(report, "  realism");
  return {};
}

// The format from the bytes: a GLB's magic, a glTF's opening brace, a BVH's HIERARCHY keyword.
// Only when the bytes say nothing does the name decide, so that a damaged take still gets the BVH
// reader's (or the glTF loader's) precise message.
Format detect_format(const std::string& b, const std::string& path) {
  if (b.size() >= 4 && std::memcmp(b.data(), "glTF", 4) == 0) return Format::Glb;
  size_t i = b.compare(0, 3, "\xEF\xBB\xBF") == 0 ? 3 : 0;  // a UTF-8 byte-order mark
  while (i < b.size() && std::isspace(static_cast<unsigned char>(b[i]))) ++i;
  if (i < b.size() && b[i] == '{') return Format::Gltf;
  size_t e = i;
  while (e < b.size() && std::isalpha(static_cast<unsigned char>(b[e]))) ++e;
  std::string word = b.substr(i, e - i);
  for (auto& c : word) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  if (word == "HIERARCHY") return Format::Bvh;
  std::string ext = path.substr(path.find_last_of("/.") == std::string::npos ? path.size() : path.find_last_of("/."));
  for (auto& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext == ".glb") return Format::Glb;
  if (ext == ".gltf") return Format::Gltf;
  if (ext == ".bvh") return Format::Bvh;
  return Format::Unknown;
}

}  // namespace

Result<Summary> inspect_file(const std::string& path, const InspectOptions& options) {
  auto bytes = read_file(path);
  if (!bytes) return bytes.error();
  Summary s;
  s.path = path;
  s.file_bytes = static_cast<std::int64_t>(bytes.value().size());
  const std::string& b = bytes.value();
  const Format format = detect_format(b, path);
  if (format == Format::Unknown) {
    std::string start = b.substr(0, b.find('\n') == std::string::npos ? 24 : std::min<size_t>(24, b.find('\n')));
    return Error::input(path, 0, 0, "not a BVH or glTF file" + (start.empty() ? std::string(" (it is empty)") : " (it begins '" + start + "')") +
                                        "; inspect reads .bvh takes, ASF/AMC pairs and .glb/.gltf assets");
  }
  const bool is_glb = b.size() >= 4 && std::memcmp(b.data(), "glTF", 4) == 0;
  if (format != Format::Bvh) {
    s.format = is_glb ? "glb" : "gltf";
    if (is_glb && b.size() >= 20) {  // chunk lengths from the GLB header
      s.json_bytes = le32(b, 12);
      if (static_cast<std::int64_t>(b.size()) >= 28 + s.json_bytes) s.bin_bytes = le32(b, 20 + s.json_bytes);
    }
    auto take = read_take_gltf_memory(b, path);
    if (!take) return take.error();
    s.extras = take->extras;
    summarise_take(take.value(), s);
    if (s.extras.contains("ringside") && s.extras["ringside"].is_object() && s.extras["ringside"].value("kind", "") == "replay" &&
        s.extras["ringside"].contains("realism"))
      if (auto st = measure_replay_realism(take.value(), s); !st) return st.error();
    if (options.motion) measure_motion(take.value(), s);
    // The mesh: structure from the JSON, counts from a real (Draco-decoding) read.
    const std::string json_text = is_glb ? (b.size() >= 20 + static_cast<size_t>(s.json_bytes) ? b.substr(20, s.json_bytes) : "") : b;
    const auto doc = nlohmann::json::parse(json_text, nullptr, false);
    // The performers' description is the asset's own JSON: a wrong type there is the file's fault.
    try {
      if (!doc.is_discarded()) summarise_performers(doc, take.value(), s);
    } catch (const nlohmann::json::exception& e) {
      return Error::input(path, 0, 0, std::string("malformed extras.ringside.performers or its skins and meshes: ") + e.what());
    }
    if (!doc.is_discarded() && doc.contains("meshes") && doc["meshes"].is_array() && !doc["meshes"].empty()) {
      bool skinned = false;
      auto mesh = read_gltf_mesh(path, take.value(), &skinned);
      if (mesh) {
        s.mesh.present = true;
        s.mesh.vertices = static_cast<std::int64_t>(mesh->vertex_count());
        s.mesh.triangles = static_cast<std::int64_t>(mesh->triangle_count());
        s.mesh.skin_joints = skinned ? static_cast<int>(mesh->skin_joints.size()) : 0;
        for (const auto& m : mesh->materials) s.mesh.materials.push_back(m.name);
        s.mesh.levels = static_cast<int>(doc["meshes"].size());
        for (const auto& n : doc.value("nodes", nlohmann::json::array()))
          if (n.contains("mesh") && n.contains("skin")) {
            s.mesh.name = n.value("name", "");
            break;
          }
        // A bout of several performers: the line is the first performer's mesh (each one's is listed with him).
        if (!s.performers.empty()) {
          s.mesh.skin_joints = s.performers.front().skin_joints;
          for (const auto& n : doc.value("nodes", nlohmann::json::array()))
            if (n.contains("mesh") && n.contains("skin")) {
              s.mesh.levels = 1;
              if (n.contains("extensions") && n["extensions"].contains("MSFT_lod"))
                s.mesh.levels += static_cast<int>(n["extensions"]["MSFT_lod"].value("ids", nlohmann::json::array()).size());
              break;
            }
        }
        const auto& m0 = doc["meshes"][0];
        s.mesh.primitives = static_cast<int>(m0.value("primitives", nlohmann::json::array()).size());
        for (const auto& e : doc.value("extensionsUsed", nlohmann::json::array()))
          s.mesh.draco = s.mesh.draco || e == "KHR_draco_mesh_compression";
      }
    }
    return s;
  }
  s.format = "bvh";
  auto bvh = parse_bvh(b, path);
  if (!bvh) return bvh.error();
  auto take = ingest_bvh(bvh.value(), options.bvh, &s.ingest);
  if (!take) return take.error();
  s.channel_count = bvh->channel_count;
  summarise_take(take.value(), s);
  if (options.motion) measure_motion(take.value(), s);
  for (auto& j : s.joints) {
    if (j.end_site) continue;
    for (const auto& bj : bvh->joints)
      if (bj.name == j.name) {
        for (auto c : bj.channels) j.channels += std::string(j.channels.empty() ? "" : " ") + to_string(c);
        break;
      }
  }
  return s;
}

Result<Summary> inspect_files(const std::vector<std::string>& paths, const InspectOptions& options) {
  if (paths.size() == 1) {
    // A lone ASF or AMC: ingest_take_files says which half is missing.
    auto head = MappedFile::open(paths[0]);
    const auto f = head ? detect_mocap_format(head->bytes()) : MocapFormat::Unknown;
    if (f != MocapFormat::Asf && f != MocapFormat::Amc) return inspect_file(paths[0], options);
  }
  if (paths.empty() || paths.size() > 2) return Error::usage("inspect reads one file, or an ASF skeleton and its AMC motion");
  TakeFileOptions to;
  to.ingest = options.bvh;
  to.amc_rate = options.amc_rate;
  Summary s;
  auto take = ingest_take_files(paths, to, &s.ingest);
  if (!take) return take.error();
  const auto& source = take->extras["ringside"]["source"];
  s.path = source.value("skeleton", paths[0]) + " + " + source.value("path", paths[1]);
  s.format = "asf/amc";
  for (const auto& p : paths) {
    std::error_code ec;
    const auto n = std::filesystem::file_size(p, ec);
    if (!ec) s.file_bytes += static_cast<std::int64_t>(n);
  }
  s.channel_count = source.value("channels", 0);
  summarise_take(take.value(), s);
  if (options.motion) measure_motion(take.value(), s);
  return s;
}

int PerformerSummary::clip_count() const {
  int n = 0;
  for (const auto& a : actions) n += static_cast<int>(a.second.size());
  return n;
}

// Clips per action (rows) and performer (columns), each cell
// "captured+derived+retargeted", and the captured total across performers.
std::string clips_per_action_table(const std::vector<PerformerSummary>& performers) {
  std::vector<std::string> actions;
  for (const auto& p : performers)
    for (const auto& a : p.actions)
      if (std::find(actions.begin(), actions.end(), a.first) == actions.end()) actions.push_back(a.first);
  // In the vocabulary's order (guard, block, steps, turns, punches, ...); names it lacks last.
  const auto rank = [](const std::string& a) {
    const auto id = vocabulary::action_id(a);
    return id ? static_cast<int>(*id) : vocabulary::kActionCount;
  };
  std::stable_sort(actions.begin(), actions.end(), [&](const auto& a, const auto& b) { return rank(a) < rank(b); });
  char buf[64];
  std::string o = "  clips per action (captured+derived+retargeted)\n    " + std::string(18, ' ');
  for (const auto& p : performers) {
    std::snprintf(buf, sizeof buf, "%-14s", p.id.c_str());
    o += buf;
  }
  o += "captured in all\n";
  for (const auto& action : actions) {
    std::snprintf(buf, sizeof buf, "    %-18s", action.c_str());
    o += buf;
    int captured_all = 0;
    for (const auto& p : performers) {
      int c = 0, d = 0, r = 0;
      for (const auto& a : p.actions)
        if (a.first == action)
          for (const auto& clip : a.second) (clip.retargeted ? r : clip.derived ? d : c)++;
      captured_all += c;
      std::snprintf(buf, sizeof buf, "%-14s", (std::to_string(c) + "+" + std::to_string(d) + "+" + std::to_string(r)).c_str());
      o += buf;
    }
    o += std::to_string(captured_all) + "\n";
  }
  return o;
}

std::string to_text(const Summary& s) {
  std::string o;
  o += s.path + " (" + s.format + ", " + thousands(s.file_bytes) + " bytes";
  if (s.format == "glb") o += ": JSON " + thousands(s.json_bytes) + ", BIN " + thousands(s.bin_bytes);
  o += ")\n";
  // The whole asset first: what it holds, then its parts.
  int tracks = 0;
  std::int64_t keys = 0;
  double total = 0, shortest = 0, longest = 0;
  for (const auto& a : s.animations) {
    tracks += a.tracks;
    keys += a.keys;
    total += a.duration;
    shortest = &a == &s.animations[0] ? a.duration : std::min(shortest, a.duration);
    longest = std::max(longest, a.duration);
  }
  if (s.animations.size() == 1) {  // a take: its frames are the whole asset
    const auto& a = s.animations[0];
    o += "  frames       " + std::to_string(a.frames) + " at " + f("%.6g", s.frame_rate) + " Hz, " +
         f("%.3f", a.duration) + " s\n";
  } else if (s.animations.size() > 1) {
    o += "  clips        " + std::to_string(s.animations.size()) + ", " + f("%.3f", total) + " s in all (" +
         f("%.3f", shortest) + " to " + f("%.3f", longest) + " s each) at " + f("%.6g", s.frame_rate) + " Hz, " +
         std::to_string(tracks) + " tracks, " + thousands(keys) + " keys\n";
  }
  if (s.mesh.present) {
    o += "  mesh         " + (s.mesh.name.empty() ? std::string("(unnamed)") : s.mesh.name) + ": " + thousands(s.mesh.vertices) +
         " vertices, " + thousands(s.mesh.triangles) + " triangles in " + std::to_string(s.mesh.primitives) + " primitives";
    if (s.mesh.skin_joints) o += ", skin of " + std::to_string(s.mesh.skin_joints) + " joints";
    o += s.mesh.draco ? ", Draco" : ", uncompressed";
    if (s.mesh.levels > 1) o += ", " + std::to_string(s.mesh.levels) + " levels of detail";
    o += "\n  materials   ";
    for (const auto& m : s.mesh.materials) o += " " + m;
    o += "\n";
  }
  if (!s.performers.empty()) o += "  performers   " + std::to_string(s.performers.size()) + "\n";
  for (const auto& p : s.performers) {
    o += "    " + p.id + ": " + (p.stance.empty() ? std::string("stance unknown") : p.stance) + ", " + std::to_string(p.joints) +
         " joints (+" + std::to_string(p.end_sites) + " end sites), skin of " + std::to_string(p.skin_joints) + " joints, " +
         std::to_string(p.clip_count()) + " clips\n";
    for (const auto& [action, clips] : p.actions) {
      o += "      " + action + ":";
      for (const auto& c : clips)
        o += " " + c.name + (c.retargeted ? " (retargeted)" : c.derived ? " (derived)" : "");
      o += "\n";
    }
  }
  if (s.performers.size() > 1) o += clips_per_action_table(s.performers);
  o += s.realism_table;
  o += "  joints       " + std::to_string(s.joint_count) + " (+" + std::to_string(s.end_site_count) + " end sites)";
  if (s.from_mocap()) o += ", " + std::to_string(s.channel_count) + " channels";
  o += "\n";
  o += "  height       " + f("%.3f", s.standing_height_m) + " m (rest pose)\n";
  if (s.from_mocap()) {
    o += std::string("  up axis      ") + to_string(s.ingest.up) + (s.ingest.up_detected ? " (detected: " : " (") +
         s.ingest.up_evidence + ")\n";
    o += "  units        " + s.ingest.unit_name + " = " + f("%.6g", s.ingest.metres_per_unit) + " m" +
         (s.ingest.units_detected ? " (detected: " : " (") + s.ingest.units_evidence + ")\n";
    o += "  facing       " + s.ingest.facing_evidence + "\n";
  }
  o += "  animations   " + std::to_string(s.animations.size()) + " (" + std::to_string(tracks) + " tracks)\n";
  for (const auto& a : s.animations)
    o += "    " + a.name + ": " + std::to_string(a.tracks) + " tracks (" + std::to_string(a.rotation_tracks) +
         " rotation, " + std::to_string(a.translation_tracks) + " translation), " + thousands(a.keys) + " keys, " +
         f("%.3f", a.duration) + " s, root travel " + f("%.2f", a.root_path_m) + " m path / " +
         f("%.2f", a.root_net_m) + " m net, " + thousands(a.data_bytes) + " bytes of curves" +
         (a.jitter > 0 ? ", jitter " + f("%.0f", a.jitter) + " m/s^3" : std::string()) +
         (a.contacts ? ", " + std::to_string(a.contacts) + " foot contacts sliding " + f("%.2f", a.sliding_m * 100 / a.contacts) + " cm each"
                     : std::string()) +
         "\n";
  o += "  skeleton\n";
  for (const auto& j : s.joints) {
    o += std::string(4 + 2 * j.depth, ' ') + j.name;
    if (j.end_site) o += " (end site)";
    if (!j.channels.empty()) o += " [" + j.channels + "]";
    o += "\n";
  }
  return o;
}

nlohmann::json to_json(const Summary& s) {
  nlohmann::json j;
  j["path"] = s.path;
  j["format"] = s.format;
  j["bytes"] = {{"file", s.file_bytes}};
  if (s.format == "glb") {
    j["bytes"]["json"] = s.json_bytes;
    j["bytes"]["bin"] = s.bin_bytes;
  }
  j["jointCount"] = s.joint_count;
  j["endSiteCount"] = s.end_site_count;
  j["frameRate"] = s.frame_rate;
  j["standingHeightMetres"] = s.standing_height_m;
  if (!s.animations.empty()) {
    j["frames"] = s.animations[0].frames;
    j["duration"] = s.animations[0].duration;
  }
  nlohmann::json joints = nlohmann::json::array();
  for (const auto& x : s.joints) {
    nlohmann::json e = {{"name", x.name}, {"parent", x.parent}, {"depth", x.depth}, {"endSite", x.end_site}};
    if (!x.channels.empty()) e["channels"] = x.channels;
    joints.push_back(std::move(e));
  }
  j["joints"] = std::move(joints);
  nlohmann::json anims = nlohmann::json::array();
  int tracks = 0;
  for (const auto& a : s.animations) {
    tracks += a.tracks;
    anims.push_back({{"name", a.name},
                     {"tracks", a.tracks},
                     {"rotationTracks", a.rotation_tracks},
                     {"translationTracks", a.translation_tracks},
                     {"keys", a.keys},
                     {"frames", a.frames},
                     {"duration", a.duration},
                     {"rootPathMetres", a.root_path_m},
                     {"rootNetMetres", a.root_net_m},
                     {"dataBytes", a.data_bytes},
                     {"jitter", a.jitter},
                     {"footContacts", a.contacts},
                     {"contactSeconds", a.contact_s},
                     {"slidingCmPerContact", a.contacts ? a.sliding_m * 100 / a.contacts : 0.0}});
  }
  double total = 0;
  for (const auto& a : s.animations) total += a.duration;
  j["animationCount"] = s.animations.size();
  j["totalDuration"] = total;  // seconds, over every animation
  j["trackCount"] = tracks;
  j["animations"] = std::move(anims);
  if (s.from_mocap()) {
    j["channelCount"] = s.channel_count;
    j["upAxis"] = {{"axis", to_string(s.ingest.up)}, {"detected", s.ingest.up_detected}, {"evidence", s.ingest.up_evidence}};
    j["units"] = {{"name", s.ingest.unit_name},
                  {"metresPerUnit", s.ingest.metres_per_unit},
                  {"detected", s.ingest.units_detected},
                  {"standingHeightUnits", s.ingest.standing_height_units},
                  {"evidence", s.ingest.units_evidence}};
    j["facing"] = {{"quarterTurns", s.ingest.facing_quarter_turns}, {"evidence", s.ingest.facing_evidence}};
  }
  if (s.mesh.present)
    j["mesh"] = {{"name", s.mesh.name},         {"vertices", s.mesh.vertices}, {"triangles", s.mesh.triangles},
                 {"primitives", s.mesh.primitives}, {"levels", s.mesh.levels},   {"skinJoints", s.mesh.skin_joints},
                 {"draco", s.mesh.draco},         {"materials", s.mesh.materials}};
  if (!s.performers.empty()) {
    nlohmann::json ps = nlohmann::json::array();
    for (const auto& p : s.performers) {
      nlohmann::json actions = nlohmann::json::object();
      for (const auto& [action, clips] : p.actions) {
        auto& list = actions[action] = nlohmann::json::array();
        for (const auto& c : clips) list.push_back({{"name", c.name}, {"derived", c.derived}, {"retargeted", c.retargeted}});
      }
      ps.push_back({{"id", p.id}, {"stance", p.stance}, {"joints", p.joints}, {"endSites", p.end_sites},
                    {"skinJoints", p.skin_joints}, {"clips", p.clip_count()}, {"actions", actions}});
    }
    j["performers"] = std::move(ps);
  }
  if (!s.realism.is_null()) j["realism"] = s.realism;
  if (!s.extras.empty()) {
    j["extras"] = s.extras;
    if (j["extras"].contains("ringside") && j["extras"]["ringside"].is_object()) j["extras"]["ringside"].erase("realism");  // its input: large, and measured above
  }
  return j;
}

}  // namespace ringside::pipeline
