// Mocap files in, by content: a BVH file, or an ASF skeleton with its AMC motion (given in either
// order). What `ringside ingest`, `inspect` and `pack` call, so that each reads every format the
// same way.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "ringside/core/error.hpp"
#include "ringside/mocap/ingest.hpp"
#include "ringside/mocap/take.hpp"

namespace ringside::pipeline {

enum class MocapFormat { Unknown, Bvh, Asf, Amc };
const char* to_string(MocapFormat f);

// The format of a file from its first meaningful line (comments and blanks skipped): HIERARCHY is
// BVH; an ASF section (:version, :name, :units, :documentation, :root, :bonedata, :hierarchy) is
// ASF; an AMC header (:FULLY-SPECIFIED, :DEGREES, :RADIANS) or a lone frame number is AMC.
MocapFormat detect_mocap_format(std::string_view text);

struct TakeFileOptions {
  IngestOptions ingest;
  double amc_rate = kDefaultAmcRate;  // Hz, for AMC motion (the files do not store a rate)
  bool strict = false;                // BVH: reject motion lines beyond the declared frame count
  bool hash = true;                   // store the files' sha256 in the take's extras
};

// Reads and ingests one take from `paths`: {take.bvh} or {skeleton.asf, motion.amc} in either
// order. Usage errors name what is missing (an ASF without its AMC, two BVH files, ...).
Result<Take> ingest_take_files(const std::vector<std::string>& paths, const TakeFileOptions& options,
                               IngestReport* report = nullptr);

}  // namespace ringside::pipeline
