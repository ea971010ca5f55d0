// The world-space error of a lossy animation against its source (docs/error_metrics.md): for every
// joint and every source sample, how far virtual points at a fixed distance from the joint move,
// with both animations sampled as the runtime samples them (glTF LINEAR: slerp / lerp).
#pragma once

#include <string>
#include <vector>

#include "ringside/core/error.hpp"
#include "ringside/mocap/pose.hpp"
#include "ringside/mocap/take.hpp"

namespace ringside::pipeline {

struct ErrorStats {
  double max_mm = 0, p99_mm = 0, mean_mm = 0;
  double worst_time = 0;  // seconds, where max_mm occurs
};

struct JointError {
  std::string joint;
  ErrorStats stats;
};

struct ErrorReport {
  double virtual_point_m = 0.03;
  size_t samples = 0;          // source samples compared
  ErrorStats overall;          // over every joint and sample
  std::vector<JointError> joints;
};

struct ErrorOptions {
  double virtual_point_m = 0.03;  // ACL's default: 3 cm
  double rate = 0;                // samples per second; 0 = the take's frame rate
};

// Compares `lossy` with `source` (same node hierarchy) at every sample of the source's duration.
ErrorReport measure_error(const Take& take, const Animation& source, const Animation& lossy, const ErrorOptions& options = {});

// The same metric for a search that measures many candidates against one source, each differing
// from the last accepted one in a few nodes' tracks (simplify's per-track loosening): the source's
// world transforms are computed once, and a candidate re-samples only the tracks that changed and
// re-measures only their nodes' subtrees; the rest is cached per sample. Its figures equal
// measure_error's exactly (same operations in the same order). Not thread-safe.
class IncrementalError {
 public:
  // max_mm: the bound on the largest error; p99_mm: on the 99th percentile (0: none).
  IncrementalError(const Take& take, const Animation& source, const ErrorOptions& options, double max_mm, double p99_mm = 0);

  // Measures a candidate against the accepted one (the first candidate: every node) and says
  // whether it meets the bounds. accept() makes it the accepted one.
  bool try_candidate(const Animation& lossy);
  void accept();

  // The accepted candidate's full report, as measure_error would give it.
  ErrorReport report() const;
  // Nodes re-measured by the last try_candidate (for tests and the benchmark's curiosity).
  size_t last_nodes_measured() const { return last_nodes_; }

 private:
  const Take& take_;
  ErrorOptions options_;
  double max_mm_, p99_mm_;
  size_t samples_ = 0, joints_ = 0, allowed_above_p99_ = 0;
  std::vector<double> times_;
  std::vector<std::vector<int>> tracks_of_node_;  // indices into the accepted/candidate tracks
  std::vector<LocalTransform> source_world_;      // [sample * joints + joint]
  // Accepted candidate: its tracks, local and world transforms, errors [joint][sample], and per
  // joint the largest error and the count of errors over the p99 bound.
  Animation accepted_;
  bool have_accepted_ = false;
  std::vector<LocalTransform> local_, world_;
  std::vector<std::vector<double>> errors_;
  std::vector<double> joint_max_;
  std::vector<size_t> joint_above_;
  // The last candidate, for the nodes it re-measured.
  Animation candidate_;
  std::vector<char> changed_, dirty_;
  std::vector<LocalTransform> cand_local_, cand_world_;
  std::vector<std::vector<double>> cand_errors_;
  std::vector<double> cand_max_;
  std::vector<size_t> cand_above_;
  size_t last_nodes_ = 0;
};

// `lossy`, an animation of another file's hierarchy (another tool's output), re-expressed on the
// nodes of `take` by node name, so measure_error can compare it. Tracks on nodes `take` lacks are an
// error; nodes the other file lacks keep their rest transforms.
Result<Animation> match_by_name(const Take& take, const Take& other, const Animation& lossy);

}  // namespace ringside::pipeline
