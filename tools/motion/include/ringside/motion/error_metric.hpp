// The world-space error of a lossy animation against its source (docs/error_metrics.md): for every
// joint and every source sample, how far virtual points at a fixed distance from the joint move,
// with both animations sampled as the runtime samples them (glTF LINEAR: slerp / lerp).
#pragma once

#include <string>
#include <vector>

#include "ringside/core/error.hpp"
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

// `lossy`, an animation of another file's hierarchy (another tool's output), re-expressed on the
// nodes of `take` by node name, so measure_error can compare it. Tracks on nodes `take` lacks are an
// error; nodes the other file lacks keep their rest transforms.
Result<Animation> match_by_name(const Take& take, const Take& other, const Animation& lossy);

}  // namespace ringside::pipeline
