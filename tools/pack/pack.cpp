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
#include "ringside/mocap/take_files.hpp"
#include "ringside/mocap/take_gltf.hpp"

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
    rep.timings_ms[stage] = std::chrono::duration<double, std::milli>(t - t0).count();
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
  if (lint->kind != "repertoire")
    return Error::input(o.repertoire, 0, 0, "is not a repertoire (root element <" + lint->kind + ">)");
  for (const auto& f : lint->findings) {
    if (f.where.severity == Severity::Error) return Error{ErrorKind::BadInput, f.where};
    rep.warnings.push_back(f.where);
  }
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

// 2.-3. Every take the repertoire's captured clips use (in manifest order), ingested, cleaned and
// segmented into clips, all in one take with the first take's skeleton.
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
                                              "): one bout asset holds one skeleton");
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
  rep.clips = n_clips;
  std::vector<const Animation*> all;
  for (const auto& a : bout.animations) all.push_back(&a);
  rep.curve_bytes = curve_bytes(all);
  return {};
}

// 5. The mesh: the generated boxer, or --mesh imported and rigged.
Result<std::vector<SkinnedMesh>> pack_mesh(const PackOptions& o, const Take& bout, const std::string& first_take, PackReport& rep) {
  std::vector<SkinnedMesh> lods;
  if (o.mesh.empty()) {
    auto boxer = build_boxer(bout, o.boxer);
    if (!boxer) return at_path(boxer.error(), first_take);
    rep.surface_faces = boxer->surface_faces;
    lods = std::move(boxer.value().lods);
  } else {
    if (auto f = read_file(o.mesh); f) rep.input_bytes += f->size();
    auto imported = import_mesh(o.mesh, bout, o.boxer);
    if (!imported) return at_path(imported.error(), o.mesh);
    lods = std::move(imported.value());
  }
  for (const auto& l : lods) rep.lod_triangles.push_back(l.triangle_count());
  return lods;
}

nlohmann::json cleaned_json(const PackReport& rep) {
  nlohmann::json j = nlohmann::json::array();
  for (const auto& c : rep.cleaned)
    j.push_back({{"take", c.take}, {"keptStart", c.kept_start}, {"keptEnd", c.kept_end}, {"cutoffHz", c.cutoff_hz},
                 {"contacts", c.contacts}, {"jitterBefore", c.jitter_before}, {"jitterAfter", c.jitter_after}});
  return j;
}

// 6. Extras: the repertoire keyed by animation name, the body the runtime needs (parts, hit
// volumes, mirror pairs: found once, here), and how the asset was made.
Result<nlohmann::json> bout_extras(const PackOptions& o, const Take& bout, const std::string& first_take, const PackReport& rep) {
  auto roles = find_body_roles(bout);
  if (!roles) return at_path(roles.error(), first_take);
  auto body = design_body(bout, roles.value());
  if (!body) return at_path(body.error(), first_take);
  nlohmann::json clips = nlohmann::json::object();
  for (const auto& a : bout.animations) clips[a.name] = a.extras["ringside"];
  nlohmann::json take_ids = rep.takes;
  return nlohmann::json{
      {"kind", "bout"},
      {"formatVersion", assets::kBoutFormatVersion},
      {"motionRoot", bout.nodes[bout.root()].name},
      {"frameRate", bout.frame_rate},  // the source rate the clips were cut at (the metrics sample at it)
      {"body", body_extras(bout, roles.value(), body.value())},
      {"repertoire", {{"path", std::filesystem::path(o.repertoire).filename().string()}, {"clips", clips}}},
      {"takes", take_ids},
      {"cleaned", cleaned_json(rep)},
      {"mesh", {{"source", o.mesh.empty() ? std::string("generated") : std::filesystem::path(o.mesh).filename().string()},
                {"lodTriangles", rep.lod_triangles},
                {"draco", o.mesh_options.draco}}},
      {"simplify", {{"toleranceMm", o.tolerance_mm}, {"quantize", o.quantize}}}};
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

  std::set<std::string> used;
  for (const auto& c : linted->repertoire.clips)
    if (!c.derived) used.insert(c.take);
  std::vector<const ManifestTake*> takes;
  for (const auto& t : linted->manifest.takes)
    if (used.count(t.id)) takes.push_back(&t);
  if (takes.empty()) return Error::input(o.repertoire, linted->repertoire.line, 0, "has no captured clips: nothing to pack");
  Take bout;
  if (auto st = ingest_and_segment(linted.value(), takes, clock, bout); !st) return st.error();
  clock.lap("ingest+segment");
  stand_on_floor(bout);

  if (auto st = simplify_clips(o, clock, bout); !st) return st.error();
  clock.lap("simplify");

  clock.progress("mesh", 0, 1);
  auto lods = pack_mesh(o, bout, takes.front()->path, clock.rep);
  if (!lods) return lods.error();
  clock.progress("mesh", 1, 1);
  clock.lap("mesh");

  auto extras = bout_extras(o, bout, takes.front()->path, clock.rep);
  if (!extras) return extras.error();
  bout.extras = nlohmann::json::object();
  bout.extras["ringside"] = std::move(extras).value();

  // 7. Write.
  clock.progress("write", 0, 1);
  GlbBuilder b;
  add_take(b, bout, /*pool=*/true);
  if (auto st = add_skinned_mesh(b, lods.value(), "boxer", o.mesh_options, &clock.rep.mesh); !st) return st.error();
  auto bytes = b.finish();
  clock.progress("write", 1, 1);
  clock.lap("write");
  return bytes;
}

}  // namespace ringside::pipeline
