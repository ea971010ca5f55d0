#include "ringside/motion/error_metric.hpp"

#include <algorithm>
#include <cmath>

#include <glm/mat3x3.hpp>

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

namespace {

// One joint's error at one sample: the farthest its position or one of its three virtual points
// (d along each local axis) moved. The axes in world space are the rotation matrices' columns, so
// a point's move is the position's move plus d times the difference of one column; the largest
// squared distance is found first and its square root taken once (the same maximum: sqrt is
// monotonic and correctly rounded).
glm::dmat3 axes_of(const glm::dquat& q) {
  const double x = q.x, y = q.y, z = q.z, w = q.w;
  return glm::dmat3(1 - 2 * (y * y + z * z), 2 * (x * y + w * z), 2 * (x * z - w * y),
                    2 * (x * y - w * z), 1 - 2 * (x * x + z * z), 2 * (y * z + w * x),
                    2 * (x * z + w * y), 2 * (y * z - w * x), 1 - 2 * (x * x + y * y));
}

double joint_error(const LocalTransform& a, const LocalTransform& b, double d) {
  const glm::dvec3 moved = a.translation - b.translation;
  const glm::dmat3 turned = axes_of(a.rotation) - axes_of(b.rotation);
  double worst = glm::dot(moved, moved);
  for (int axis = 0; axis < 3; ++axis) {
    const glm::dvec3 v = moved + d * turned[axis];
    worst = std::max(worst, glm::dot(v, v));
  }
  return std::sqrt(worst);
}

std::vector<double> sample_times(const Animation& source, const ErrorOptions& opt, double frame_rate) {
  const double rate = opt.rate > 0 ? opt.rate : frame_rate;
  const double duration = source.duration();
  const size_t n = static_cast<size_t>(std::floor(duration * rate + 1e-6)) + 1;
  std::vector<double> times(n);
  for (size_t k = 0; k < n; ++k) times[k] = std::min(duration, k / rate);
  return times;
}

// The report from every joint's errors at every sample (errors[joint][sample]).
ErrorReport report_of(const Take& take, std::vector<std::vector<double>> errors, const std::vector<double>& times,
                      double virtual_point_m) {
  ErrorReport rep;
  rep.virtual_point_m = virtual_point_m;
  rep.samples = times.size();
  std::vector<double> all;
  all.reserve(errors.size() * times.size());
  for (size_t j = 0; j < errors.size(); ++j) {
    all.insert(all.end(), errors[j].begin(), errors[j].end());
    rep.joints.push_back({take.nodes[j].name, stats_of(errors[j], times)});
  }
  // Overall worst time: recover from the per-joint maxima.
  rep.overall = stats_of(all, times);
  for (const auto& j : rep.joints)
    if (j.stats.max_mm >= rep.overall.max_mm) rep.overall.worst_time = j.stats.worst_time;
  return rep;
}

}  // namespace

ErrorReport measure_error(const Take& take, const Animation& source, const Animation& lossy, const ErrorOptions& opt) {
  const std::vector<double> times = sample_times(source, opt, take.frame_rate);
  const size_t n = times.size();
  const size_t joints = take.nodes.size();
  // errors[joint][sample]
  std::vector<std::vector<double>> errors(joints, std::vector<double>(n));
  const double d = opt.virtual_point_m;
  parallel_for(static_cast<int>(n), [&](int k) {
    thread_local std::vector<LocalTransform> la, wa, lb, wb;
    sample_local_pose(take, source, times[k], la);
    local_to_world(take, la, wa);
    sample_local_pose(take, lossy, times[k], lb);
    local_to_world(take, lb, wb);
    for (size_t j = 0; j < joints; ++j) errors[j][k] = joint_error(wa[j], wb[j], d);
  });
  return report_of(take, std::move(errors), times, d);
}

IncrementalError::IncrementalError(const Take& take, const Animation& source, const ErrorOptions& options, double max_mm,
                                   double p99_mm)
    : take_(take), options_(options), max_mm_(max_mm), p99_mm_(p99_mm) {
  times_ = sample_times(source, options, take.frame_rate);
  samples_ = times_.size();
  joints_ = take.nodes.size();
  const size_t all = samples_ * joints_;
  allowed_above_p99_ = all == 0 ? 0 : all - (static_cast<size_t>(std::floor(0.99 * (all - 1))) + 1);
  source_world_.resize(all);
  parallel_for(static_cast<int>(samples_), [&](int k) {
    thread_local std::vector<LocalTransform> local, world;
    sample_local_pose(take, source, times_[k], local);
    local_to_world(take, local, world);
    std::copy(world.begin(), world.end(), source_world_.begin() + static_cast<std::ptrdiff_t>(k * joints_));
  });
  local_.resize(all);
  world_.resize(all);
  cand_local_.resize(all);
  cand_world_.resize(all);
  errors_.assign(joints_, std::vector<double>(samples_));
  cand_errors_.assign(joints_, std::vector<double>(samples_));
  joint_max_.assign(joints_, 0);
  cand_max_.assign(joints_, 0);
  joint_above_.assign(joints_, 0);
  cand_above_.assign(joints_, 0);
  changed_.assign(joints_, 0);
  dirty_.assign(joints_, 0);
}

bool IncrementalError::try_candidate(const Animation& lossy) {
  candidate_ = lossy;
  std::fill(changed_.begin(), changed_.end(), 0);
  // The nodes whose tracks differ from the accepted candidate's (every node the first time).
  if (!have_accepted_ || accepted_.tracks.size() != lossy.tracks.size()) {
    std::fill(changed_.begin(), changed_.end(), 1);
  } else {
    for (size_t i = 0; i < lossy.tracks.size(); ++i) {
      const Track &a = accepted_.tracks[i], &b = lossy.tracks[i];
      if (a.node == b.node && a.path == b.path && a.times == b.times && a.values == b.values) continue;
      for (int node : {a.node, b.node})
        if (node >= 0 && node < static_cast<int>(joints_)) changed_[node] = 1;
    }
  }
  tracks_of_node_.assign(joints_, {});
  for (size_t i = 0; i < lossy.tracks.size(); ++i) {
    const Track& t = lossy.tracks[i];
    if (t.node >= 0 && t.node < static_cast<int>(joints_) && !t.times.empty()) tracks_of_node_[t.node].push_back(static_cast<int>(i));
  }
  // A node is re-measured when its tracks or an ancestor's changed (parents precede children).
  std::vector<int> dirty_nodes;
  for (size_t j = 0; j < joints_; ++j) {
    const int p = take_.nodes[j].parent;
    dirty_[j] = changed_[j] || (p >= 0 && dirty_[p]);
    if (dirty_[j]) dirty_nodes.push_back(static_cast<int>(j));
  }
  last_nodes_ = dirty_nodes.size();

  const double d = options_.virtual_point_m;
  const int chunks = static_cast<int>(std::min<size_t>(samples_, 64));
  parallel_for(chunks, [&](int c) {
    const size_t begin = samples_ * c / chunks, end = samples_ * (c + 1) / chunks;
    for (size_t k = begin; k < end; ++k) {
      const size_t row = k * joints_;
      for (int j : dirty_nodes) {
        LocalTransform local;
        if (changed_[j]) {
          // As sample_local_pose: the rest transform, overridden by the node's tracks in order.
          const auto& n = take_.nodes[j];
          local.translation = glm::dvec3(n.translation[0], n.translation[1], n.translation[2]);
          local.rotation = to_dquat(n.rotation);
          for (int i : tracks_of_node_[j]) {
            const Track& tr = candidate_.tracks[i];
            if (tr.path == TrackPath::Rotation) local.rotation = sample_rotation(tr, times_[k]);
            else local.translation = sample_translation(tr, times_[k]);
          }
          cand_local_[row + j] = local;
        } else {
          local = local_[row + j];
        }
        // As local_to_world.
        LocalTransform& w = cand_world_[row + j];
        const int p = take_.nodes[j].parent;
        if (p < 0) {
          w = local;
        } else {
          const LocalTransform& wp = dirty_[p] ? cand_world_[row + p] : world_[row + p];
          w.translation = wp.translation + wp.rotation * local.translation;
          w.rotation = wp.rotation * local.rotation;
        }
        cand_errors_[j][k] = joint_error(source_world_[row + j], w, d);
      }
    }
  });
  double worst = 0;
  size_t above = 0;
  for (size_t j = 0; j < joints_; ++j) {
    if (dirty_[j]) {
      double m = 0;
      size_t a = 0;
      for (double e : cand_errors_[j]) {
        m = std::max(m, e);
        a += e * 1000 > p99_mm_;
      }
      cand_max_[j] = m;
      cand_above_[j] = a;
    }
    worst = std::max(worst, dirty_[j] ? cand_max_[j] : joint_max_[j]);
    above += dirty_[j] ? cand_above_[j] : joint_above_[j];
  }
  // max: as measure_error's max_mm; p99: its p99_mm <= the bound exactly when at most
  // allowed_above_p99_ errors lie over it.
  return worst * 1000 <= max_mm_ && (p99_mm_ == 0 || above <= allowed_above_p99_);
}

void IncrementalError::accept() {
  for (size_t j = 0; j < joints_; ++j) {
    if (!dirty_[j]) continue;
    for (size_t k = 0; k < samples_; ++k) {
      const size_t at = k * joints_ + j;
      if (changed_[j]) local_[at] = cand_local_[at];
      world_[at] = cand_world_[at];
    }
    errors_[j].swap(cand_errors_[j]);
    joint_max_[j] = cand_max_[j];
    joint_above_[j] = cand_above_[j];
    dirty_[j] = 0;
  }
  accepted_ = std::move(candidate_);
  have_accepted_ = true;
}

ErrorReport IncrementalError::report() const { return report_of(take_, errors_, times_, options_.virtual_point_m); }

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
