#include "ringside/motion/error_metric.hpp"

#include <algorithm>
#include <cmath>

#include "ringside/infra/parallel.hpp"
#include "ringside/mocap/pose.hpp"

namespace ringside::pipeline {

namespace {

ErrorStats stats_of(std::vector<double>& errors, const std::vector<double>& times) {
  ErrorStats s;
  if (errors.empty()) return s;
  double sum = 0;
  size_t worst = 0;
  for (size_t i = 0; i < errors.size(); ++i) {
    sum += errors[i];
    if (errors[i] > errors[worst]) worst = i;
  }
  s.max_mm = errors[worst] * 1000;
  s.worst_time = times[worst % times.size()];
  s.mean_mm = sum / errors.size() * 1000;
  const size_t k = static_cast<size_t>(std::floor(0.99 * (errors.size() - 1)));
  std::nth_element(errors.begin(), errors.begin() + k, errors.end());
  s.p99_mm = errors[k] * 1000;
  return s;
}

}  // namespace

ErrorReport measure_error(const Take& take, const Animation& source, const Animation& lossy, const ErrorOptions& opt) {
  ErrorReport rep;
  rep.virtual_point_m = opt.virtual_point_m;
  const double rate = opt.rate > 0 ? opt.rate : take.frame_rate;
  const double duration = source.duration();
  const size_t n = static_cast<size_t>(std::floor(duration * rate + 1e-6)) + 1;
  rep.samples = n;
  std::vector<double> times(n);
  for (size_t k = 0; k < n; ++k) times[k] = std::min(duration, k / rate);
  const size_t joints = take.nodes.size();
  // errors[joint][sample]
  std::vector<std::vector<double>> errors(joints, std::vector<double>(n));
  const double d = opt.virtual_point_m;
  const glm::dvec3 points[3] = {{d, 0, 0}, {0, d, 0}, {0, 0, d}};
  parallel_for(static_cast<int>(n), [&](int k) {
    thread_local std::vector<LocalTransform> la, wa, lb, wb;
    sample_local_pose(take, source, times[k], la);
    local_to_world(take, la, wa);
    sample_local_pose(take, lossy, times[k], lb);
    local_to_world(take, lb, wb);
    for (size_t j = 0; j < joints; ++j) {
      double worst = glm::length(wa[j].translation - wb[j].translation);
      for (const auto& p : points)
        worst = std::max(worst, glm::length((wa[j].translation + wa[j].rotation * p) - (wb[j].translation + wb[j].rotation * p)));
      errors[j][k] = worst;
    }
  });
  std::vector<double> all;
  all.reserve(joints * n);
  for (size_t j = 0; j < joints; ++j) {
    all.insert(all.end(), errors[j].begin(), errors[j].end());
    rep.joints.push_back({take.nodes[j].name, stats_of(errors[j], times)});
  }
  // Overall worst time: recover from the per-joint maxima.
  rep.overall = stats_of(all, times);
  for (const auto& j : rep.joints)
    if (j.stats.max_mm >= rep.overall.max_mm) rep.overall.worst_time = j.stats.worst_time;
  return rep;
}

Result<Animation> match_by_name(const Take& take, const Take& other, const Animation& lossy) {
  Animation out;
  out.name = lossy.name;
  out.extras = lossy.extras;
  for (const auto& t : lossy.tracks) {
    const std::string& name = other.nodes.at(t.node).name;
    const int node = take.find_node(name);
    if (node < 0) return Error::input("", 0, 0, "animation '" + lossy.name + "' animates node '" + name + "', which the source lacks");
    Track m = t;
    m.node = node;
    out.tracks.push_back(std::move(m));
  }
  return out;
}

}  // namespace ringside::pipeline
