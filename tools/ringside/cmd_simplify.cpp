// ringside simplify IN.glb -o OUT.glb [--tolerance-mm T] [--p99-mm P] [--quantize] [--cubic] [--report FILE.json]
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>

#include "cli.hpp"
#include "ringside/infra/file_io.hpp"
#include "ringside/mesh/meshopt.hpp"
#include "ringside/motion/simplify.hpp"
#include "ringside/mocap/take_gltf.hpp"

namespace ringside::cli {

namespace {

struct SimplifyArgs {
  std::string input, output, report;
  double tolerance_mm = 0.25, p99_mm = 0, virtual_point_mm = 30;
  bool quantize = false, meshopt = false, cubic = false, json = false, quiet = false;
};

nlohmann::json stats_json(const pipeline::ErrorStats& s) {
  return {{"maxMm", s.max_mm}, {"p99Mm", s.p99_mm}, {"meanMm", s.mean_mm}, {"worstTimeS", s.worst_time}};
}

using namespace ringside::pipeline;

// Every animation simplified under the budget, into `out` (a copy of the take), with the totals.
Status simplify_all(const SimplifyArgs& a, const Take& take, const SimplifyOptions& opt, Take& out,
                    std::vector<SimplifiedAnimation>& results, SimplifyStats& total) {
  const bool progress = !a.quiet && !a.json && isatty(STDERR_FILENO) && take.animations.size() > 1;
  out = take;
  for (size_t i = 0; i < take.animations.size(); ++i) {
    if (progress) std::fprintf(stderr, "\rsimplifying %zu/%zu %-32s", i + 1, take.animations.size(), take.animations[i].name.c_str());
    auto r = simplify_animation(take, take.animations[i], opt);
    if (!r) {
      Error e = r.error();
      if (e.where.path.empty() && e.kind == ErrorKind::BadInput) e.where.path = a.input;
      return e;
    }
    out.animations[i] = r->animation;
    total.keys_before += r->stats.keys_before;
    total.keys_after += r->stats.keys_after;
    total.raw_bytes += r->stats.raw_bytes;
    total.tracks += r->stats.tracks;
    total.constant_tracks += r->stats.constant_tracks;
    total.quantized_tracks += r->stats.quantized_tracks;
    results.push_back(std::move(r).value());
  }
  if (progress) std::fprintf(stderr, "\r%60s\r", "");
  std::vector<const Animation*> before, after;
  for (const auto& an : take.animations) before.push_back(&an);
  for (const auto& an : out.animations) after.push_back(&an);
  total.curve_bytes_before = curve_bytes(before);
  total.curve_bytes_after = curve_bytes(after);
  auto& rs = out.extras["ringside"];
  if (!rs.is_object()) rs = nlohmann::json::object();
  rs["simplify"] = {{"toleranceMm", a.tolerance_mm}, {"quantize", a.quantize}, {"meshopt", a.meshopt}, {"virtualPointMm", a.virtual_point_mm}};
  if (a.cubic) rs["simplify"]["cubic"] = true;
  if (a.p99_mm > 0) rs["simplify"]["p99Mm"] = a.p99_mm;
  return {};
}

// The output GLB: written now, or with --report staged in `outputs` (both files or neither); its size.
Result<std::uintmax_t> write_simplified(const SimplifyArgs& a, const Take& out, pipeline::OutputSet& outputs) {
  if (a.report.empty()) {
    if (auto st = write_take_glb(out, a.output, {.meshopt = a.meshopt}); !st) return st.error();
    return std::filesystem::file_size(a.output);
  }
  if (auto st = check_finite(out, a.output); !st) return st.error();
  const auto plain = write_take_glb(out);
  std::string bytes(reinterpret_cast<const char*>(plain.data()), plain.size());
  if (a.meshopt) {
    auto packed = encode_meshopt(bytes, a.output);
    if (!packed) return packed.error();
    bytes = std::move(packed).value();
  }
  const std::uintmax_t size = bytes.size();
  if (auto st = outputs.add(a.output, bytes); !st) return st.error();
  return size;
}

// The worst error over all animations.
ErrorStats worst_of(const std::vector<SimplifiedAnimation>& results) {
  ErrorStats worst;
  for (const auto& r : results) {
    if (r.error.overall.max_mm >= worst.max_mm) worst.worst_time = r.error.overall.worst_time;
    worst.max_mm = std::max(worst.max_mm, r.error.overall.max_mm);
    worst.p99_mm = std::max(worst.p99_mm, r.error.overall.p99_mm);
    worst.mean_mm = std::max(worst.mean_mm, r.error.overall.mean_mm);
  }
  return worst;
}

// Per animation (and per joint): keys before and after, bytes, the search, the error.
nlohmann::json animation_json(const Take& take, const Animation& source, const SimplifiedAnimation& r) {
  nlohmann::json aj = {{"name", r.animation.name}, {"samples", r.error.samples},
                       {"keysBefore", r.stats.keys_before}, {"keysAfter", r.stats.keys_after},
                       {"curveBytesAfter", r.stats.curve_bytes_after}, {"rawBytes", r.stats.raw_bytes},
                       {"scale", r.stats.scale}, {"evaluations", r.stats.iterations},
                       {"error", stats_json(r.error.overall)}, {"joints", nlohmann::json::array()}};
  for (const auto& je : r.error.joints) {
    const int node = take.find_node(je.joint);
    size_t kb = 0, ka = 0;
    for (const auto& t : source.tracks) kb += t.node == node ? t.key_count() : 0;
    for (const auto& t : r.animation.tracks) ka += t.node == node ? t.key_count() : 0;
    aj["joints"].push_back({{"joint", je.joint}, {"keysBefore", kb}, {"keysAfter", ka}, {"error", stats_json(je.stats)}});
  }
  return aj;
}

struct SimplifyResult {
  SimplifyStats total;
  ErrorStats worst;
  std::uintmax_t file_before = 0, file_after = 0;
  double seconds = 0;
};

nlohmann::json simplify_report(const SimplifyArgs& a, const Take& take, const std::vector<SimplifiedAnimation>& results,
                               const SimplifyResult& s) {
  const auto& total = s.total;
  nlohmann::json j = {
      {"input", a.input}, {"output", a.output},
      {"toleranceMm", a.tolerance_mm}, {"p99BoundMm", a.p99_mm}, {"quantize", a.quantize}, {"meshopt", a.meshopt},
      {"virtualPointMm", a.virtual_point_mm},
      {"keysBefore", total.keys_before}, {"keysAfter", total.keys_after},
      {"curveBytesBefore", total.curve_bytes_before}, {"curveBytesAfter", total.curve_bytes_after},
      {"fileBytesBefore", s.file_before}, {"fileBytesAfter", s.file_after},
      {"rawBytes", total.raw_bytes},
      {"ratioCurves", static_cast<double>(total.raw_bytes) / total.curve_bytes_after},
      {"ratioFile", static_cast<double>(total.raw_bytes) / s.file_after},
      {"tracks", total.tracks}, {"constantTracks", total.constant_tracks}, {"quantizedTracks", total.quantized_tracks},
      {"error", stats_json(s.worst)}, {"seconds", s.seconds},
      {"animations", nlohmann::json::array()}};
  for (size_t i = 0; i < results.size(); ++i) j["animations"].push_back(animation_json(take, take.animations[i], results[i]));
  return j;
}

void print_simplify_summary(const SimplifyArgs& a, size_t animations, const SimplifyResult& s) {
  const auto& total = s.total;
  std::printf("%s: %zu animation(s), %zu tracks (%zu constant, %zu quantized)\n", a.input.c_str(), animations,
              total.tracks, total.constant_tracks, total.quantized_tracks);
  std::printf("keys   %zu -> %zu (%.1f%%)\n", total.keys_before, total.keys_after, 100.0 * total.keys_after / total.keys_before);
  std::printf("curves %zu -> %zu bytes; raw %zu bytes; ratio %.2f:1 (whole file %zu -> %zu bytes, %.2f:1)\n",
              total.curve_bytes_before, total.curve_bytes_after, total.raw_bytes,
              static_cast<double>(total.raw_bytes) / total.curve_bytes_after, static_cast<size_t>(s.file_before),
              static_cast<size_t>(s.file_after), static_cast<double>(total.raw_bytes) / s.file_after);
  std::printf("error  max %.4f mm, p99 %.4f mm, mean %.4f mm (budget %.4g mm, virtual points at %g mm)\n", s.worst.max_mm,
              s.worst.p99_mm, s.worst.mean_mm, a.tolerance_mm, a.virtual_point_mm);
  std::printf("time   %.3f s (%.1f MB/s of raw data)\nwrote %s\n", s.seconds, total.raw_bytes / 1e6 / s.seconds, a.output.c_str());
}

int run_simplify(const SimplifyArgs& a) {
  const std::vector<std::string> output_paths = {a.output, a.report}, inputs = {a.input};
  // -o is required: "" is a usage error (check_outputs skips an empty, optional one).
  if (a.output.empty()) return report(Error::usage("the output path is empty (-o \"\"); name a file to write"));
  if (auto st = pipeline::check_outputs(output_paths, inputs); !st) return report(st.error());
  const auto t0 = std::chrono::steady_clock::now();
  auto take = read_take_gltf(a.input);
  if (!take) return report(take.error());
  if (take->animations.empty()) return report(Error::input(a.input, 0, 0, "the file has no animations to simplify"));
  if (!(take->frame_rate > 0)) return report(Error::input(a.input, 0, 0, "the source frame rate is unknown"));
  SimplifyOptions opt;
  opt.tolerance_m = a.tolerance_mm / 1000;
  opt.p99_m = a.p99_mm / 1000;
  opt.virtual_point_m = a.virtual_point_mm / 1000;
  opt.quantize = a.quantize;
  opt.meshopt = a.meshopt;
  opt.cubic = a.cubic;

  Take out;
  std::vector<SimplifiedAnimation> results;
  SimplifyResult s;
  if (auto st = simplify_all(a, take.value(), opt, out, results, s.total); !st) return report(st.error());
  pipeline::OutputSet outputs;
  auto written = write_simplified(a, out, outputs);
  if (!written) return report(written.error());
  s.file_after = written.value();
  s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  s.file_before = std::filesystem::file_size(a.input);
  s.worst = worst_of(results);
  nlohmann::json j = simplify_report(a, take.value(), results, s);
  if (!a.report.empty()) {
    if (auto st = outputs.add(a.report, j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n"); !st)
      return report(st.error());
    if (auto st = outputs.commit(); !st) return report(st.error());
  }
  if (a.json) {
    j.erase("animations");
    std::printf("%s\n", j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace).c_str());
  } else if (!a.quiet) {
    print_simplify_summary(a, results.size(), s);
  }
  return kOk;
}

}  // namespace

void add_simplify(CLI::App& app, int& exit) {
  auto args = std::make_shared<SimplifyArgs>();
  auto* cmd = app.add_subcommand("simplify", "Reduce and quantize animation keys under a world-space error budget");
  cmd->add_option("input", args->input, "glTF take or clip file (from ingest or segment)")->required();
  cmd->add_option("-o,--output", args->output, "glTF binary to write (written atomically)")->required();
  cmd->add_option("--tolerance-mm", args->tolerance_mm, "largest world-space virtual-point error, mm")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--p99-mm", args->p99_mm, "also bound the 99th percentile of the error, mm (0: no bound)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--virtual-point-mm", args->virtual_point_mm, "virtual point distance from each joint, mm")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_flag("--quantize", args->quantize, "store rotations as normalized int16 (glTF core) within the same budget");
  cmd->add_flag("--meshopt", args->meshopt,
                "also compress with EXT_meshopt_compression (three.js, gltfpack read it; not core glTF); with --quantize, "
                "rotations take the fewest lattice bits the budget allows");
  cmd->add_flag("--cubic", args->cubic,
                "let tracks take glTF CUBICSPLINE keys (value and tangents, float32) where they cost fewer bytes than "
                "LINEAR keys, within the same budget");
  auto* report_option = cmd->add_option("--report", args->report, "write the figures, per animation and joint, as JSON");
  cmd->add_flag("--json", args->json, "print the summary as JSON");
  cmd->add_flag("-q,--quiet", args->quiet, "print nothing but errors");
  cmd->footer("Error metric: docs/error_metrics.md. Exit codes: 0 ok, 1 bad input data, 2 bad usage, 3 I/O failure.\n"
              "Example: ringside simplify build/assets/take.glb -o build/take_small.glb --tolerance-mm 0.25 --quantize");
  cmd->callback([args, &exit, report_option] {
    // --report "" would be taken for no --report: a usage error, like -o "".
    exit = report_option->count() > 0 && args->report.empty() ? report(Error::usage("--report \"\" names no file; name a JSON file to write"))
                                                               : run_simplify(*args);
  });
}

}  // namespace ringside::cli
