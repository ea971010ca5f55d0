// ringside clean TAKE.glb -o OUT.glb [--no-trim] [--no-continuity] [--no-filter] [--filter-hz F]
//                [--no-contacts] [--lock-feet] [--repertoire R.xml] [--json]
#include <cstdio>
#include <filesystem>
#include <vector>

#include "cli.hpp"
#include "ringside/annotations/annotations.hpp"
#include "ringside/motion/clean.hpp"
#include "ringside/infra/file_io.hpp"
#include "ringside/infra/format.hpp"
#include "ringside/annotations/lint.hpp"
#include "ringside/motion/segment.hpp"
#include "ringside/mocap/take_gltf.hpp"
#include "ringside/annotations/xml.hpp"

namespace ringside::cli {

namespace {

struct CleanArgs {
  std::string input, output, repertoire, plot;
  double plot_from = 2, plot_to = 6;
  bool no_trim = false, no_continuity = false, no_filter = false, no_contacts = false, lock_feet = false;
  double filter_hz = 0;
  bool json = false, quiet = false, plot_given = false;
};

constexpr double kCleanPlotPps = 300;  // plot_clean's pixels per second

nlohmann::json report_json(const pipeline::CleanReport& r) {
  nlohmann::json punches = nlohmann::json::array();
  for (const auto& p : r.punches)
    punches.push_back({{"clip", p.clip}, {"peakBefore", p.before}, {"peakAfter", p.after}, {"change", p.change()}});
  nlohmann::json residuals = nlohmann::json::array();
  for (const auto& [fc, res] : r.filter.residuals) residuals.push_back({{"cutoffHz", fc}, {"residualDeg", res}});
  const auto sliding = [](const pipeline::SlidingStats& s) {
    return nlohmann::json{{"contacts", s.contacts},
                          {"seconds", s.seconds},
                          {"cmPerContact", s.cm_per_contact()},
                          {"cmPerSecond", s.cm_per_second()},
                          {"worstContactCm", s.worst_cm}};
  };
  return {{"trim",
           {{"applied", r.trim.applied},
            {"start", r.trim.start},
            {"end", r.trim.end},
            {"inputDuration", r.trim.input_duration},
            {"startReason", r.trim.start_reason},
            {"endReason", r.trim.end_reason}}},
          {"continuity", {{"flipsFixed", r.flips_fixed}}},
          {"filter",
           {{"applied", r.filter.applied},
            {"cutoffHz", r.filter.cutoff_hz},
            {"chosen", r.filter.chosen},
            {"noiseDeg", r.filter.noise_deg},
            {"evidence", r.filter.evidence},
            {"residuals", residuals}}},
          {"jitter", {{"before", r.jitter_before}, {"filtered", r.jitter_filtered}, {"after", r.jitter_after},
                      {"filterFactor", r.jitter_filtered > 0 ? r.jitter_before / r.jitter_filtered : 0},
                      {"factor", r.jitter_after > 0 ? r.jitter_before / r.jitter_after : 0}}},
          {"punches", punches},
          {"contacts", r.contacts.size()},
          {"sliding", {{"before", sliding(r.sliding_before)}, {"after", sliding(r.sliding_after)}}},
          {"ik", {{"worstErrorMm", r.ik_worst_error_mm}, {"unreachable", r.ik_unreachable}, {"kneeFlips", r.knee_flips}}}};
}

int run_clean(const CleanArgs& a) {
  using namespace ringside::pipeline;
  // -o and --plot against the inputs and each other, before any work.
  const std::vector<std::string> outputs = {a.output, a.plot}, inputs = {a.input, a.repertoire};
  if (a.plot_given && a.plot.empty()) return report(Error::usage("--plot \"\" names no file; name a PNG to write"));
  // -o is required: "" is a usage error (check_outputs skips an empty, optional one).
  if (a.output.empty()) return report(Error::usage("the output path is empty (-o \"\"); name a file to write"));
  if (auto st = check_outputs(outputs, inputs); !st) return report(st.error());
  if (!(a.filter_hz >= 0) || !std::isfinite(a.filter_hz)) return report(Error::usage("--filter-hz must be a positive number of hertz"));
  // The plot's width is 300 px per second (plot_clean): bounded as `ringside plot` bounds its own.
  if (!a.plot.empty()) {
    if (!(a.plot_from >= 0 && a.plot_from < a.plot_to))
      return report(Error::usage("--plot-from " + format_number(a.plot_from, "%g") + " must be at least 0 and before --plot-to (" +
                                 format_number(a.plot_to, "%g") + ")"));
    if ((a.plot_to - a.plot_from) * kCleanPlotPps > 65535)
      return report(Error::usage("the plot would be " + format_number((a.plot_to - a.plot_from) * kCleanPlotPps, "%.0f") +
                                 " px wide (the limit is 65535, 300 px per second): narrow --plot-from/--plot-to"));
  }
  auto take = read_take_gltf(a.input);
  if (!take) return report(take.error());
  CleanOptions o;
  o.trim = !a.no_trim;
  o.continuity = !a.no_continuity;
  o.filter = !a.no_filter;
  o.filter_hz = a.filter_hz;
  o.contacts = !a.no_contacts;
  o.lock_feet = a.lock_feet;
  Repertoire rep;
  if (!a.repertoire.empty()) {
    auto lint = lint_file(a.repertoire);
    if (!lint) return report(lint.error());
    if (lint->errors() > 0) {
      for (const auto& f : lint->findings) report(f.where);
      return kBadInput;
    }
    auto text = read_file(a.repertoire);
    if (!text) return report(text.error());
    auto doc = XmlDocument::parse(std::move(text).value(), a.repertoire);
    rep = read_repertoire(doc);
    auto manifest = load_manifest(rep.manifest_path());
    if (!manifest) return report(manifest.error());
    const ManifestTake* mt = manifest_take_of(take.value(), manifest.value());
    if (!mt) return report(Error::input(a.input, 0, 0, "its source is not a take of " + manifest->path + " (the repertoire's manifest)"));
    o.repertoire = &rep;
    o.take_id = mt->id;
  }
  CleanReport r;
  auto out = clean_take(take.value(), o, &r);
  if (!out) {
    Error e = out.error();
    if (e.where.path.empty()) e.where.path = a.input;
    return report(e);
  }
  // -o and --plot all or none: a failure in either leaves neither (and an existing file unchanged).
  OutputSet set;
  if (auto st = check_finite(out.value(), a.input); !st) return report(st.error());
  const auto glb = write_take_glb(out.value());
  const size_t bytes = glb.size();
  if (auto st = set.add(a.output, {reinterpret_cast<const char*>(glb.data()), glb.size()}); !st) return report(st.error());
  if (!a.plot.empty()) {
    const auto png = plot_clean(take.value(), out.value(), r.contacts, a.plot_from, a.plot_to).png();
    if (auto st = set.add(a.plot, {reinterpret_cast<const char*>(png.data()), png.size()}); !st) return report(st.error());
  }
  if (auto st = set.commit(); !st) return report(st.error());
  if (a.json) {
    nlohmann::json j = report_json(r);
    j["output"] = {{"path", a.output}, {"bytes", bytes}};
    std::printf("%s\n", j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace).c_str());
    return kOk;
  }
  if (a.quiet) return kOk;
  if (o.trim)
    std::printf("trim        kept %.2f-%.2f s of %.2f s; start: %s; end: %s\n", r.trim.start, r.trim.end,
                r.trim.input_duration, r.trim.start_reason.c_str(), r.trim.end_reason.c_str());
  if (o.continuity) std::printf("continuity  %d hemisphere flips fixed\n", r.flips_fixed);
  if (o.filter)
    std::printf("filter      %.1f Hz zero-phase low-pass (%s): jitter %.0f -> %.0f m/s^3 (%.1fx less)\n", r.filter.cutoff_hz,
                r.filter.evidence.c_str(), r.jitter_before, r.jitter_filtered,
                r.jitter_filtered > 0 ? r.jitter_before / r.jitter_filtered : 0.0);
  for (const auto& p : r.punches)
    std::printf("  punch %-16s peak fist speed %.2f -> %.2f m/s (%+.1f%%)\n", p.clip.c_str(), p.before, p.after, p.change() * 100);
  if (o.contacts || o.lock_feet)
    std::printf("contacts    %zu foot contacts (%.1f s); sliding %.2f cm per contact raw, %.2f cleaned (%.2f -> %.2f cm/s of contact)\n",
                r.contacts.size(), r.sliding_before.seconds, r.sliding_before.cm_per_contact(), r.sliding_after.cm_per_contact(),
                r.sliding_before.cm_per_second(), r.sliding_after.cm_per_second());
  if (o.lock_feet)
    std::printf("lock feet   IK worst %.3f mm off target, %d unreachable frames, %d knee flips; jitter %.0f m/s^3 with the locks\n",
                r.ik_worst_error_mm, r.ik_unreachable, r.knee_flips, r.jitter_after);
  std::printf("wrote %s: %zu bytes\n", a.output.c_str(), static_cast<size_t>(bytes));
  return kOk;
}

}  // namespace

void add_clean(CLI::App& app, int& exit) {
  auto args = std::make_shared<CleanArgs>();
  auto* cmd = app.add_subcommand("clean", "Clean a take: trim calibration/idle frames, fix quaternion flips, low-pass filter, "
                                          "detect foot contacts, lock the feet (docs/clean.md)");
  cmd->add_option("input", args->input, "take.glb (as ingest writes it)")->required();
  cmd->add_option("-o,--output", args->output, "cleaned take.glb to write (written atomically)")->required();
  cmd->add_flag("--no-trim", args->no_trim, "keep leading/trailing calibration and idle frames");
  cmd->add_flag("--no-continuity", args->no_continuity, "leave quaternion hemisphere flips");
  cmd->add_flag("--no-filter", args->no_filter, "do not low-pass filter");
  cmd->add_option("--filter-hz", args->filter_hz, "low-pass cutoff in Hz (default: chosen from the take's noise)");
  cmd->add_flag("--no-contacts", args->no_contacts, "do not detect foot contacts");
  cmd->add_flag("--lock-feet", args->lock_feet, "pin each foot where its contact began (two-bone IK)");
  cmd->add_option("--repertoire", args->repertoire,
                  "repertoire whose clips of this take trimming keeps and whose punches' peak speeds are reported");
  auto* plot = cmd->add_option("--plot", args->plot, "also write a before/after PNG (jitteriest joint, one foot's height and speed)");
  cmd->add_option("--plot-from", args->plot_from, "plot start, seconds of the cleaned take")->capture_default_str();
  cmd->add_option("--plot-to", args->plot_to, "plot end, seconds")->capture_default_str();
  cmd->add_flag("--json", args->json, "print the report as JSON");
  cmd->add_flag("-q,--quiet", args->quiet, "print nothing but errors");
  cmd->footer("Exit codes: 0 ok, 1 bad input data, 2 bad usage, 3 I/O failure.\n"
              "Example: ringside clean build/take.glb --repertoire annotations/repertoire.xml --lock-feet -o build/take_clean.glb");
  cmd->callback([args, &exit, plot] {
    args->plot_given = plot->count() > 0;
    exit = run_clean(*args);
  });
}

}  // namespace ringside::cli
