// ringside error SOURCE.glb LOSSY.glb [--json]: the world-space error metric between two files.
#include <cstdio>
#include <filesystem>

#include "cli.hpp"
#include "ringside/motion/error_metric.hpp"
#include "ringside/mocap/take_gltf.hpp"

namespace ringside::cli {

namespace {

struct ErrorArgs {
  std::string source, lossy;
  double virtual_point_mm = 30;
  bool json = false, joints = false;
};

int run_error(const ErrorArgs& a) {
  using namespace ringside::pipeline;
  auto src = read_take_gltf(a.source);
  if (!src) return report(src.error());
  auto lossy = read_take_gltf(a.lossy);
  if (!lossy) return report(lossy.error());
  if (!(src->frame_rate > 0)) return report(Error::input(a.source, 0, 0, "the source frame rate is unknown"));
  ErrorOptions opt;
  opt.virtual_point_m = a.virtual_point_mm / 1000;
  nlohmann::json j = {{"source", a.source}, {"lossy", a.lossy}, {"virtualPointMm", a.virtual_point_mm},
                      {"lossyFileBytes", std::filesystem::file_size(a.lossy)}, {"animations", nlohmann::json::array()}};
  for (const auto& sa : src->animations) {
    // The same name, or the only animation of each file.
    const Animation* la = nullptr;
    for (const auto& c : lossy->animations) if (c.name == sa.name) la = &c;
    if (!la && src->animations.size() == 1 && lossy->animations.size() == 1) la = &lossy->animations[0];
    if (!la) return report(Error::input(a.lossy, 0, 0, "has no animation named '" + sa.name + "'"));
    auto matched = match_by_name(src.value(), lossy.value(), *la);
    if (!matched) {
      Error e = matched.error();
      e.where.path = a.lossy;
      return report(e);
    }
    ErrorReport r = measure_error(src.value(), sa, matched.value(), opt);
    nlohmann::json aj = {{"name", sa.name}, {"samples", r.samples}, {"maxMm", r.overall.max_mm},
                         {"p99Mm", r.overall.p99_mm}, {"meanMm", r.overall.mean_mm}, {"worstTimeS", r.overall.worst_time}};
    if (a.joints)
      for (const auto& je : r.joints)
        aj["joints"].push_back({{"joint", je.joint}, {"maxMm", je.stats.max_mm}, {"p99Mm", je.stats.p99_mm}, {"meanMm", je.stats.mean_mm}});
    if (!a.json) {
      std::printf("%s: max %.4f mm (at %.2f s), p99 %.4f mm, mean %.4f mm over %zu samples\n", sa.name.c_str(),
                  r.overall.max_mm, r.overall.worst_time, r.overall.p99_mm, r.overall.mean_mm, r.samples);
      if (a.joints)
        for (const auto& je : r.joints)
          std::printf("  %-24s max %.4f  p99 %.4f  mean %.4f\n", je.joint.c_str(), je.stats.max_mm, je.stats.p99_mm, je.stats.mean_mm);
    }
    j["animations"].push_back(std::move(aj));
  }
  if (a.json) std::printf("%s\n", j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace).c_str());
  return kOk;
}

}  // namespace

void add_error(CLI::App& app, int& exit) {
  auto args = std::make_shared<ErrorArgs>();
  auto* cmd = app.add_subcommand("error", "Measure the world-space error of a lossy glTF animation against its source");
  cmd->add_option("source", args->source, "the reference glTF (e.g. from ingest)")->required();
  cmd->add_option("lossy", args->lossy, "the lossy glTF (ours, gltfpack's with or without -c, ...); nodes matched by name")->required();
  cmd->add_option("--virtual-point-mm", args->virtual_point_mm, "virtual point distance from each joint, mm")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_flag("--joints", args->joints, "also per joint");
  cmd->add_flag("--json", args->json, "print the figures as JSON");
  cmd->footer("Metric: docs/error_metrics.md. Exit codes: 0 ok, 1 bad input data, 2 bad usage, 3 I/O failure.\n"
              "Example: ringside error build/assets/take.glb build/take_small.glb --joints");
  cmd->callback([args, &exit] { exit = run_error(*args); });
}

}  // namespace ringside::cli
