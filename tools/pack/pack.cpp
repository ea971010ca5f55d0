#include "ringside/pack/pack.hpp"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <set>

#include "ringside/assets/bout_asset.hpp"
#include "ringside/annotations/annotations.hpp"
#include "ringside/mocap/bvh.hpp"
#include "ringside/motion/clean.hpp"
#include "ringside/infra/file_io.hpp"
#include "ringside/infra/format.hpp"
#include "ringside/infra/glb_builder.hpp"
#include "ringside/mocap/ingest.hpp"
#include "ringside/annotations/lint.hpp"
#include "ringside/infra/parallel.hpp"
#include "ringside/mocap/pose.hpp"
#include "ringside/motion/segment.hpp"
#include "ringside/motion/simplify.hpp"
#include "ringside/retarget/borrow.hpp"
#include "ringside/mocap/take_files.hpp"
#include "ringside/mocap/take_gltf.hpp"
#include "ringside/core/vocabulary.hpp"

namespace ringside::pipeline {

namespace {

using Clock = std::chrono::steady_clock;

Error at_path(Error e, const std::string& path) {
  if (e.where.path.empty()) e.where.path = path;
  return e;
}

bool same_skeleton(const Take& a, const Take& b) {
  if (a.nodes.size() != b.nodes.size() || a.root() != b.root()) return false;
  for (size_t i = 0; i < a.nodes.size(); ++i)
    if (a.nodes[i].name != b.nodes[i].name || a.nodes[i].parent != b.nodes[i].parent) return false;
  return true;
}

// Moves the motion root's rest translation so that the rest pose stands on the floor (y = 0): the
// bind pose of the mesh is then the skeleton standing in the ring. Animations set the motion root's
// translation themselves, so clips are unchanged (a static node above it is left where it is).
void stand_on_floor(Take& take) {
  std::vector<LocalTransform> local, world;
  rest_local_pose(take, local);
  local_to_world(take, local, world);
  double lo = 0;
  for (size_t i = 0; i < world.size(); ++i) lo = i ? std::min(lo, world[i].translation.y) : world[i].translation.y;
  auto& root = take.nodes[take.root()].translation;
  root[1] = static_cast<float>(root[1] - lo);
}

// The stages' progress callback and their timings (PackReport::timings_ms).
struct StageClock {
  const PackOptions& o;
  PackReport& rep;
  Clock::time_point t0 = Clock::now();
  void progress(const std::string& stage, int done, int total) const {
    if (o.progress) o.progress(stage, done, total);
  }
  void lap(const char* stage) {
    const auto t = Clock::now();
    rep.timings_ms[stage] = rep.timings_ms.value(stage, 0.0) + std::chrono::duration<double, std::milli>(t - t0).count();
    t0 = t;
  }
};

struct LintedRepertoire {
  Repertoire repertoire;
  Manifest manifest;
};

// 1. Lint: an error stops the pack; warnings are reported.
Result<LintedRepertoire> lint_repertoire(const PackOptions& o, PackReport& rep) {
  auto lint = lint_file(o.repertoire);
  if (!lint) return lint.error();
  // A repertoire that does not parse is refused at libxml2's line:col, not as "not a repertoire".
  if (auto refusal = load_refusal(lint.value(), "repertoire", "a repertoire")) return Error{ErrorKind::BadInput, *refusal};
  for (const auto& f : lint->findings) rep.warnings.push_back(f.where);
  auto text = read_file(o.repertoire);
  if (!text) return text.error();
  rep.input_bytes += text->size();
  auto doc = XmlDocument::parse(std::move(text).value(), o.repertoire);
  LintedRepertoire out{read_repertoire(doc), {}};
  auto manifest = load_manifest(out.repertoire.manifest_path());
  if (!manifest) return manifest.error();
  out.manifest = std::move(manifest).value();
  return out;
}

// Ingests one take and cleans it as the manifest says (docs/clean.md).
Result<Take> ingest_and_clean(const ManifestTake& mt, const Repertoire& repertoire, PackReport& rep) {
  std::vector<std::string> files{mt.path};
  if (mt.format == "asf") files.insert(files.begin(), mt.skeleton);
  for (const auto& f : files) {
    std::error_code ec;
    const auto bytes = std::filesystem::file_size(f, ec);
    if (!ec) rep.input_bytes += bytes;
  }
  TakeFileOptions to;
  if (mt.format == "asf" && mt.frame_rate > 0) to.amc_rate = mt.frame_rate;  // the manifest says what AMC does not
  IngestReport ir;
  auto take = ingest_take_files(files, to, &ir);
  if (!take) return at_path(take.error(), mt.path);
  for (auto& w : ir.warnings) rep.warnings.push_back(w);
  rep.takes.push_back(mt.id);
  if (!mt.clean.present) return take;
  CleanOptions co = clean_options(mt.clean);
  co.repertoire = &repertoire;
  co.take_id = mt.id;
  CleanReport cr;
  auto cleaned = clean_take(take.value(), co, &cr);
  if (!cleaned) return at_path(cleaned.error(), mt.path);
  rep.cleaned.push_back({mt.id, cr.trim.start, cr.trim.end, cr.filter.cutoff_hz, static_cast<int>(cr.contacts.size()),
                         cr.jitter_before, cr.jitter_filtered});
  return cleaned;
}

// 2.-3. Every take of one performer the repertoire's captured clips use (in manifest order),
// ingested, cleaned and segmented into clips, all in one take with his first take's skeleton.
Status ingest_and_segment(const LintedRepertoire& in, const std::vector<const ManifestTake*>& takes, StageClock& clock, Take& bout) {
  int done = 0;
  for (const auto* mt : takes) {
    clock.progress("ingest", done++, static_cast<int>(takes.size()));
    auto take = ingest_and_clean(*mt, in.repertoire, clock.rep);
    if (!take) return take.error();
    SegmentReport sr;
    auto clips = segment_take(take.value(), in.repertoire, in.manifest, &sr);
    if (!clips) return at_path(clips.error(), mt->path);
    for (auto& w : sr.warnings) clock.rep.warnings.push_back(w);
    if (bout.nodes.empty()) {
      bout.nodes = clips->nodes;
      bout.motion_root = clips->motion_root;
      bout.frame_rate = clips->frame_rate;
    } else if (!same_skeleton(bout, clips.value())) {
      return Error::input(mt->path, 0, 0, "its skeleton differs from the first take's (" + takes.front()->id +
                                              ") of performer '" + mt->performer + "': one performer has one skeleton");
    }
    for (auto& a : clips->animations) bout.animations.push_back(std::move(a));
  }
  clock.progress("ingest", done, static_cast<int>(takes.size()));
  return {};
}

// 4. Simplify every clip under the budget (one clip per task; results in their own slots).
Status simplify_clips(const PackOptions& o, StageClock& clock, Take& bout) {
  PackReport& rep = clock.rep;
  SimplifyOptions so;
  so.tolerance_m = o.tolerance_mm / 1000.0;
  so.quantize = o.quantize;
  std::vector<std::optional<Result<SimplifiedAnimation>>> simplified(bout.animations.size());
  std::atomic<int> finished{0};
  const int n_clips = static_cast<int>(bout.animations.size());
  clock.progress("simplify", 0, n_clips);
  parallel_for(n_clips, [&](int i) {
    simplified[i].emplace(simplify_animation(bout, bout.animations[i], so));
    clock.progress("simplify", ++finished, n_clips);
  });
  for (int i = 0; i < n_clips; ++i) {
    auto& r = *simplified[i];
    if (!r) return at_path(r.error(), o.repertoire);
    auto extras = bout.animations[i].extras;
    bout.animations[i] = std::move(r.value().animation);
    bout.animations[i].extras = extras;
    bout.animations[i].extras["ringside"]["simplify"] = {{"toleranceMm", o.tolerance_mm},
                                                          {"maxErrorMm", round_to(r.value().error.overall.max_mm, 1e-4)},
                                                          {"p99ErrorMm", round_to(r.value().error.overall.p99_mm, 1e-4)}};
    rep.max_error_mm = std::max(rep.max_error_mm, r.value().error.overall.max_mm);
    rep.max_p99_mm = std::max(rep.max_p99_mm, r.value().error.overall.p99_mm);
  }
  rep.clips += n_clips;
  std::vector<const Animation*> all;
  for (const auto& a : bout.animations) all.push_back(&a);
  rep.curve_bytes += curve_bytes(all);
  return {};
}

// 5. The mesh: the generated boxer, or --mesh imported and rigged.
Result<std::vector<SkinnedMesh>> pack_mesh(const PackOptions& o, const Take& bout, const std::string& first_take, PackReport& rep,
                                           PackReport::Performer& mine) {
  std::vector<SkinnedMesh> lods;
  if (o.mesh.empty()) {
    auto boxer = build_boxer(bout, o.boxer);
    if (!boxer) return at_path(boxer.error(), first_take);
    mine.surface_faces = boxer->surface_faces;
    if (&mine == &rep.performers.front()) rep.surface_faces = boxer->surface_faces;  // the first performer's
    lods = std::move(boxer.value().lods);
  } else {
    if (auto f = read_file(o.mesh); f) rep.input_bytes += f->size();
    auto imported = import_mesh(o.mesh, bout, o.boxer);
    if (!imported) return at_path(imported.error(), o.mesh);
    lods = std::move(imported.value());
  }
  for (const auto& l : lods) mine.lod_triangles.push_back(l.triangle_count());
  if (&mine == &rep.performers.front()) rep.lod_triangles = mine.lod_triangles;
  return lods;
}

nlohmann::json cleaned_json(const PackReport& rep) {
  nlohmann::json j = nlohmann::json::array();
  for (const auto& c : rep.cleaned)
    j.push_back({{"take", c.take}, {"keptStart", c.kept_start}, {"keptEnd", c.kept_end}, {"cutoffHz", c.cutoff_hz},
                 {"contacts", c.contacts}, {"jitterBefore", c.jitter_before}, {"jitterAfter", c.jitter_after}});
  return j;
}

// One performer's part of the asset: his takes, his skeleton and clips (a Take), his mesh, his
// body description (found once, here: parts, hit volumes, mirror pairs) and captured stance.
struct PerformerPack {
  std::string id;
  std::vector<const ManifestTake*> takes;
  Take take;
  std::vector<SkinnedMesh> lods;   // skin joints are his Take's nodes (offset when written)
  nlohmann::json body;
  std::string stance;              // "orthodox" or "southpaw"
  int motion_root = 0;             // in his Take (kept when the Takes are combined)
  double frame_rate = 0;
};

// The performers of the repertoire's captured clips, in manifest order of their first take, each
// with his takes in manifest order.
std::vector<PerformerPack> group_by_performer(const LintedRepertoire& in) {
  std::set<std::string> used;
  for (const auto& c : in.repertoire.clips)
    if (!c.derived) used.insert(c.take);
  std::vector<PerformerPack> out;
  for (const auto& t : in.manifest.takes) {
    if (!used.count(t.id)) continue;
    auto it = std::find_if(out.begin(), out.end(), [&](const PerformerPack& p) { return p.id == t.performer; });
    if (it == out.end()) {
      out.push_back({});
      out.back().id = t.performer;
      it = out.end() - 1;
    }
    it->takes.push_back(&t);
  }
  return out;
}

// Whether one node is the other or below it (the runtime's rule in behaviour's performer_orthodox).
bool on_one_chain(const Take& t, int a, int b) {
  if (a < 0 || b < 0) return false;
  for (int n = a; n >= 0; n = t.nodes[n].parent)
    if (n == b) return true;
  for (int n = b; n >= 0; n = t.nodes[n].parent)
    if (n == a) return true;
  return false;
}

// The stance the clips were captured in, as the runtime reads it (behaviour's performer_orthodox):
// orthodox when the first jab's impact joint lies on the left arm's chain through the wrist (the
// wrist, the hand or the knuckles, whichever the repertoire names), else southpaw.
std::string captured_stance(const PerformerPack& p, const BodyRoles& roles) {
  const std::string jab(vocabulary::kActions[static_cast<int>(vocabulary::ActionId::Jab)].name);
  for (const auto& a : p.take.animations) {
    const auto& rs = a.extras.contains("ringside") ? a.extras["ringside"] : nlohmann::json::object();
    if (rs.value("action", std::string()) != jab || !rs.contains("events")) continue;
    for (const auto& e : rs["events"]) {
      if (e.value("type", std::string()) != "impact") continue;
      const int node = p.take.find_node(e.value("joint", std::string()));
      return on_one_chain(p.take, node, roles.arms[0].lower) ? "orthodox" : "southpaw";
    }
    break;
  }
  return "orthodox";
}

Status describe_body(PerformerPack& p) {
  const std::string& first_take = p.takes.front()->path;
  auto roles = find_body_roles(p.take);
  if (!roles) return at_path(roles.error(), first_take);
  auto body = design_body(p.take, roles.value());
  if (!body) return at_path(body.error(), first_take);
  p.body = body_extras(p.take, roles.value(), body.value());
  return {};
}

// The animation name of a performer's clip: the clip id when the asset has one performer, else
// "<performer>/<clip id>" (a retargeted clip may share its source's id; docs/pack.md).
std::string animation_name(const std::string& performer, const std::string& clip, size_t performers) {
  return performers == 1 ? clip : performer + "/" + clip;
}

// All performers in one Take: each one's nodes after the ones before (parents offset), his clips'
// tracks on his nodes. With one performer it is his take, unchanged.
Take combine(std::vector<PerformerPack>& performers, std::vector<int>& node_offset) {
  if (performers.size() == 1) {
    node_offset = {0};
    return std::move(performers.front().take);
  }
  Take all;
  all.motion_root = performers.front().take.root();
  all.frame_rate = performers.front().take.frame_rate;
  for (auto& p : performers) {
    const int offset = static_cast<int>(all.nodes.size());
    node_offset.push_back(offset);
    for (auto n : p.take.nodes) {
      if (n.parent >= 0) n.parent += offset;
      all.nodes.push_back(std::move(n));
    }
    for (auto& a : p.take.animations) {
      a.name = animation_name(p.id, a.name, performers.size());
      for (auto& t : a.tracks) t.node += offset;
      all.animations.push_back(std::move(a));
    }
  }
  return all;
}

// 6. Extras: the repertoire keyed by animation name, the performers (skeleton root, skin, mesh node,
// stance, body, clips; docs/pack.md), the first performer's motion root and rate at the top (what
// readers of one skeleton use), and how the asset was made.
nlohmann::json bout_extras(const PackOptions& o, const Take& bout, const std::vector<PerformerPack>& performers,
                           const std::vector<int>& node_offset, const std::vector<int>& clip_counts, const PackReport& rep) {
  nlohmann::json clips = nlohmann::json::object();
  for (const auto& a : bout.animations) clips[a.name] = a.extras["ringside"];
  nlohmann::json list = nlohmann::json::array();
  int first_clip = 0;
  for (size_t k = 0; k < performers.size(); ++k) {
    const auto& p = performers[k];
    std::vector<int> anims(clip_counts[k]);
    for (int c = 0; c < clip_counts[k]; ++c) anims[c] = first_clip + c;
    first_clip += clip_counts[k];
    nlohmann::json takes = nlohmann::json::array();
    for (const auto* t : p.takes) takes.push_back(t->id);
    const int root = node_offset[k];  // his nodes' first: the root of his hierarchy
    list.push_back({{"id", p.id},
                    {"root", root},
                    {"motionRoot", bout.nodes[node_offset[k] + p.motion_root].name},
                    {"frameRate", p.frame_rate},
                    {"skin", static_cast<int>(k)},
                    {"mesh", -1},  // his mesh node, set when it is written
                    {"stance", p.stance},
                    {"takes", takes},
                    {"body", p.body},
                    {"clips", anims},
                    {"lodTriangles", rep.performers[k].lod_triangles}});
  }
  nlohmann::json take_ids = rep.takes;
  return nlohmann::json{
      {"kind", "bout"},
      {"formatVersion", assets::kBoutFormatVersion},
      {"motionRoot", bout.nodes[bout.root()].name},
      {"frameRate", bout.frame_rate},  // the source rate the clips were cut at (the metrics sample at it)
      {"performers", list},
      {"repertoire", {{"path", std::filesystem::path(o.repertoire).filename().string()}, {"clips", clips}}},
      {"takes", take_ids},
      {"cleaned", cleaned_json(rep)},
      {"mesh", {{"source", o.mesh.empty() ? std::string("generated") : std::filesystem::path(o.mesh).filename().string()},
                {"lodTriangles", rep.lod_triangles},
                {"draco", o.mesh_options.draco}}},
      {"simplify", {{"toleranceMm", o.tolerance_mm}, {"quantize", o.quantize}}}};
}

// 2.-3. for one performer: his takes ingested and segmented, the rest pose on the floor.
Status cut_performer(const LintedRepertoire& linted, StageClock& clock, PerformerPack& p) {
  clock.rep.performers.push_back({p.id, {}, 0, {}, 0, {}, 0});
  if (auto st = ingest_and_segment(linted, p.takes, clock, p.take); !st) return st;
  stand_on_floor(p.take);
  p.motion_root = p.take.root();
  p.frame_rate = p.take.frame_rate;
  // His captured stance, from his own clips (before any are borrowed).
  auto roles = find_body_roles(p.take);
  if (!roles) return at_path(roles.error(), p.takes.front()->path);
  p.stance = captured_stance(p, roles.value());
  return {};
}

// 3b. The actions a performer's takes lack, borrowed from another performer's clips by retargeting
// (docs/retarget.md, "Borrowing"); from here on they are his clips like any other (simplified,
// listed, loaded), flagged extras.ringside.retargeted.
Status borrow_actions(std::vector<PerformerPack>& performers, PackReport& rep) {
  if (performers.size() < 2) return {};
  std::vector<PerformerClips> clips;
  for (auto& p : performers) clips.push_back({p.id, &p.take, p.stance == "orthodox"});
  BorrowReport borrowed;
  if (auto st = borrow_missing_actions(clips, {}, &borrowed); !st) return st;
  for (const auto& b : borrowed.clips) {
    rep.retargeted.push_back({b.performer, b.from, b.clip, b.action, b.metrics.max_foot_slide_m, b.metrics.glove_path_error,
                              b.metrics.knee_flips, b.metrics.elbow_flips, b.metrics.contacts, b.metrics.impacts});
    for (auto& m : rep.performers)
      if (m.id == b.performer) ++m.retargeted;
  }
  return {};
}

// 4.-5. for one performer: his clips simplified, his body and mesh.
Status finish_performer(const PackOptions& o, StageClock& clock, PerformerPack& p, PackReport::Performer& mine) {
  if (auto st = simplify_clips(o, clock, p.take); !st) return st;
  clock.lap("simplify");
  mine.clips = static_cast<int>(p.take.animations.size());
  for (const auto* t : p.takes) mine.takes.push_back(t->id);
  if (auto st = describe_body(p); !st) return st;
  mine.stance = p.stance;
  clock.progress("mesh", 0, 1);
  auto lods = pack_mesh(o, p.take, p.takes.front()->path, clock.rep, mine);
  if (!lods) return lods.error();
  p.lods = std::move(lods).value();
  clock.progress("mesh", 1, 1);
  clock.lap("mesh");
  return {};
}

}  // namespace

Result<std::vector<std::uint8_t>> pack_bout(const PackOptions& o, PackReport* report) {
  PackReport local_report;
  StageClock clock{o, report ? *report : local_report};
  if (!(o.tolerance_mm > 0) || !std::isfinite(o.tolerance_mm))
    return Error::usage("--tolerance-mm must be a positive number of millimetres");

  clock.progress("lint", 0, 1);
  auto linted = lint_repertoire(o, clock.rep);
  if (!linted) return linted.error();
  clock.lap("lint");

  auto performers = group_by_performer(linted.value());
  if (performers.empty()) return Error::input(o.repertoire, linted->repertoire.line, 0, "has no captured clips: nothing to pack");
  if (performers.size() > 1 && !o.mesh.empty())
    return Error::usage("--mesh with several performers (" + performers.front().id + ", " + performers[1].id +
                        ", ...): an imported mesh fits one skeleton; leave --mesh out to generate each one's");
  for (auto& p : performers)
    if (auto st = cut_performer(linted.value(), clock, p); !st) return st.error();
  clock.lap("ingest+segment");
  clock.progress("retarget", 0, 1);
  if (auto st = borrow_actions(performers, clock.rep); !st) return st.error();
  clock.progress("retarget", 1, 1);
  clock.lap("retarget");
  for (size_t k = 0; k < performers.size(); ++k)
    if (auto st = finish_performer(o, clock, performers[k], clock.rep.performers[k]); !st) return st.error();

  std::vector<int> clip_counts, node_offset;
  for (const auto& p : performers) clip_counts.push_back(static_cast<int>(p.take.animations.size()));
  Take bout = combine(performers, node_offset);
  bout.extras = nlohmann::json::object();
  bout.extras["ringside"] = bout_extras(o, bout, performers, node_offset, clip_counts, clock.rep);

  // 7. Write: the nodes of every performer, then each one's skin and mesh (with his levels of
  // detail), the skin's joints on his nodes and its skeleton his root.
  clock.progress("write", 0, 1);
  // The last check: no non-finite number reaches the asset (it names the node and channel).
  if (auto st = check_finite(bout, o.repertoire); !st) return st.error();
  GlbBuilder b;
  add_take(b, bout, /*pool=*/true);
  for (size_t k = 0; k < performers.size(); ++k) {
    auto& p = performers[k];
    for (auto& l : p.lods)
      for (auto& j : l.skin_joints) j += node_offset[k];
    const int mesh_node = static_cast<int>(b.doc()["nodes"].size());
    const std::string name = performers.size() == 1 ? std::string("boxer") : p.id + "_boxer";
    if (auto st = add_skinned_mesh(b, p.lods, name, o.mesh_options, &clock.rep.mesh); !st) return st.error();
    b.doc()["skins"].back()["skeleton"] = node_offset[k];
    b.doc()["extras"]["ringside"]["performers"][k]["mesh"] = mesh_node;
  }
  auto bytes = b.finish();
  clock.progress("write", 1, 1);
  clock.lap("write");
  return bytes;
}

}  // namespace ringside::pipeline
