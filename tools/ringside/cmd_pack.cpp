// ringside pack --repertoire R.xml [--mesh M] [--tolerance-mm T] [--no-draco] -o bout.glb
#include <unistd.h>

#include <chrono>
#include <algorithm>
#include <cstdio>
#include <memory>
#include <vector>

#include "cli.hpp"
#include "ringside/annotations/annotations.hpp"
#include "ringside/annotations/xml.hpp"
#include "ringside/infra/file_io.hpp"
#include "ringside/pack/pack.hpp"

namespace ringside::cli {

namespace {

struct PackArgs {
  std::string repertoire, mesh, output;
  double tolerance_mm = 0.25, spacing_mm = 8;
  bool no_draco = false, no_lods = false, no_quantize = false, json = false, quiet = false;
};

// What pack read beside the repertoire and the mesh: the repertoire's manifest and its takes (read
// again once the pack has succeeded, so both are known to load).
std::vector<std::string> files_read(const PackArgs& a) {
  using namespace ringside::pipeline;
  std::vector<std::string> in = {a.repertoire, a.mesh};
  auto text = read_file(a.repertoire);
  if (!text) return in;
  const auto doc = XmlDocument::parse(std::move(text).value(), a.repertoire);
  auto manifest = load_manifest(read_repertoire(doc).manifest_path());
  if (!manifest) return in;
  in.push_back(manifest->path);
  for (const auto& t : manifest->takes) {
    in.push_back(t.path);
    in.push_back(t.skeleton);
  }
  return in;
}

int run_pack(const PackArgs& a) {
  if (auto st = pipeline::check_output(a.output, {a.repertoire, a.mesh}); !st) return report(st.error());
  using namespace ringside::pipeline;
  PackOptions o;
  o.repertoire = a.repertoire;
  o.mesh = a.mesh;
  o.tolerance_mm = a.tolerance_mm;
  o.quantize = !a.no_quantize;
  o.mesh_options.draco = !a.no_draco;
  o.mesh_options.lods = !a.no_lods;
  o.boxer.spacing_m = a.spacing_mm / 1000.0;
  const bool tty = !a.quiet && !a.json && isatty(STDERR_FILENO);
  if (tty)
    o.progress = [](const std::string& stage, int done, int total) {
      std::fprintf(stderr, "\rpack: %-10s %3d/%-3d", stage.c_str(), done, total);
      std::fflush(stderr);
    };
  const auto t0 = std::chrono::steady_clock::now();
  PackReport rep;
  auto bytes = pack_bout(o, &rep);
  if (tty) std::fprintf(stderr, "\r%40s\r", "");
  if (!bytes) return report(bytes.error());
  if (!a.quiet)
    for (const auto& w : rep.warnings) report(w);
  // -o onto the manifest or a take would destroy the pack's sources: refused before writing.
  const std::vector<std::string> outputs = {a.output}, inputs = files_read(a);
  if (auto st = check_outputs(outputs, inputs); !st) return report(st.error());
  if (auto st = write_file_atomic(a.output, bytes.value()); !st) return report(st.error());
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  const size_t out = bytes->size();
  if (a.json) {
    nlohmann::json j = {{"output", {{"path", a.output}, {"bytes", out}}},
                        {"inputBytes", rep.input_bytes},
                        {"takes", rep.takes},
                        {"clips", rep.clips},
                        {"toleranceMm", a.tolerance_mm},
                        {"maxErrorMm", rep.max_error_mm},
                        {"p99ErrorMm", rep.max_p99_mm},
                        {"curveBytes", rep.curve_bytes},
                        {"mesh", {{"draco", !a.no_draco}, {"bytes", rep.mesh.vertex_bytes}, {"vertices", rep.mesh.vertices},
                                  {"triangles", rep.mesh.triangles}, {"lodTriangles", rep.lod_triangles},
                                  {"surfaceTriangles", rep.surface_faces}}},
                        {"cleaned", [&] {
                           nlohmann::json c = nlohmann::json::array();
                           for (const auto& x : rep.cleaned)
                             c.push_back({{"take", x.take}, {"keptStart", x.kept_start}, {"keptEnd", x.kept_end},
                                          {"cutoffHz", x.cutoff_hz}, {"contacts", x.contacts}});
                           return c;
                         }()},
                        {"performers", [&] {
                           nlohmann::json c = nlohmann::json::array();
                           for (const auto& x : rep.performers)
                             c.push_back({{"id", x.id}, {"takes", x.takes}, {"clips", x.clips}, {"retargeted", x.retargeted},
                                          {"stance", x.stance}});
                           return c;
                         }()},
                        {"retargeted", [&] {
                           nlohmann::json c = nlohmann::json::array();
                           for (const auto& x : rep.retargeted)
                             c.push_back({{"performer", x.performer}, {"from", x.from}, {"clip", x.clip}, {"action", x.action},
                                          {"maxFootSlideM", x.max_foot_slide_m}, {"gloveError", x.glove_error},
                                          {"kneeFlips", x.knee_flips}, {"elbowFlips", x.elbow_flips},
                                          {"contacts", x.contacts}, {"impacts", x.impacts}});
                           return c;
                         }()},
                        {"warnings", rep.warnings.size()},
                        {"timingsMs", rep.timings_ms},
                        {"totalMs", ms}};
    std::printf("%s\n", j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace).c_str());
  } else if (!a.quiet) {
    std::printf("wrote %s: %zu bytes (inputs %zu bytes, %.1f:1) in %.1f s\n", a.output.c_str(), out, rep.input_bytes,
                out ? double(rep.input_bytes) / out : 0.0, ms / 1000);
    std::printf("  clips     %d from %zu take(s), curves %zu bytes, error max %.3f mm p99 %.3f mm (budget %.3f mm)\n",
                rep.clips, rep.takes.size(), rep.curve_bytes, rep.max_error_mm, rep.max_p99_mm, a.tolerance_mm);
    for (const auto& c : rep.cleaned)
      std::printf("  cleaned   %s: kept %.2f-%.2f s, %.1f Hz low-pass (jitter %.0f -> %.0f m/s^3), %d foot contacts\n",
                  c.take.c_str(), c.kept_start, c.kept_end, c.cutoff_hz, c.jitter_before, c.jitter_after, c.contacts);
    std::printf("  mesh      %s, %zu bytes%s", a.mesh.empty() ? "generated boxer" : a.mesh.c_str(), rep.mesh.vertex_bytes,
                a.no_draco ? "" : " (Draco)");
    if (!rep.lod_triangles.empty()) {
      std::printf(", levels of detail:");
      for (auto t : rep.lod_triangles) std::printf(" %zu", t);
      std::printf(" triangles");
    }
    std::printf("\n");
    if (rep.performers.size() > 1)
      for (const auto& p : rep.performers)
      {
        std::printf("  performer %s (%s): %d clips, %d of them retargeted from another performer; mesh levels:", p.id.c_str(),
                    p.stance.c_str(), p.clips, p.retargeted);
        for (auto t : p.lod_triangles) std::printf(" %zu", t);
        std::printf(" triangles\n");
      }
    double slide = 0, glove = 0;
    int flips = 0;
    for (const auto& r : rep.retargeted) {
      slide = std::max(slide, r.max_foot_slide_m);
      glove = std::max(glove, r.glove_error);
      flips += r.knee_flips + r.elbow_flips;
    }
    if (!rep.retargeted.empty())
      std::printf("  retargeted %zu clips: worst foot slide %.2f mm per contact, worst glove error %.2f%% of an arm at impact, %d knee/elbow flips\n",
                  rep.retargeted.size(), slide * 1000, glove * 100, flips);
  }
  return kOk;
}

}  // namespace

void add_pack(CLI::App& app, int& exit) {
  auto args = std::make_shared<PackArgs>();
  auto* cmd = app.add_subcommand("pack", "Build the bout asset: skeleton, skinned boxer mesh, every clip, repertoire data");
  cmd->add_option("--repertoire", args->repertoire, "repertoire XML (linted first; an error stops the pack)")->required();
  cmd->add_option("-o,--output", args->output, "glTF binary to write (written atomically)")->required();
  cmd->add_option("--mesh", args->mesh,
                  "use this mesh instead of the generated boxer: OBJ/PLY/OFF/STL in the rest pose (rigged by the body's "
                  "weighting), or a glTF (a skinned one keeps its weights)");
  cmd->add_option("--tolerance-mm", args->tolerance_mm, "simplify budget per clip, mm (docs/error_metrics.md)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--spacing-mm", args->spacing_mm, "grid of the generated body's isosurface, mm")
      ->check(CLI::Range(2.0, 50.0))
      ->capture_default_str();
  cmd->add_flag("--no-draco", args->no_draco, "write the mesh uncompressed (no KHR_draco_mesh_compression)");
  cmd->add_flag("--no-lods", args->no_lods, "write only the finest level of detail (no MSFT_lod)");
  cmd->add_flag("--no-quantize", args->no_quantize, "keep rotations as float32");
  cmd->add_flag("--json", args->json, "print the summary as JSON");
  cmd->add_flag("-q,--quiet", args->quiet, "print nothing but errors");
  cmd->footer("Docs: docs/pack.md. Exit codes: 0 ok, 1 bad input data, 2 bad usage, 3 I/O failure.\n"
              "Example: ringside pack --repertoire annotations/repertoire.xml -o build/assets/bout.glb");
  cmd->callback([args, &exit] { exit = run_pack(*args); });
}

}  // namespace ringside::cli
