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

// Where ingest_take_files spent its time (milliseconds): `ringside ingest --timing` prints them.
struct IngestStageTimes {
  double parse = 0;    // reading and parsing the files (the hash runs alongside, on another core)
  double hash = 0;     // waiting for the hash after the parse
  double convert = 0;  // the conversion to a take
};

struct TakeFileOptions {
  IngestOptions ingest;
  double amc_rate = kDefaultAmcRate;  // Hz, for AMC motion (the files do not store a rate)
  bool strict = false;                // BVH: reject motion lines beyond the declared frame count
  bool hash = true;                   // store the files' sha256 in the take's extras
  // One file that is not ASF or AMC goes to the BVH reader, whose errors say what is wrong in it
  // (`ringside ingest`); otherwise it is refused as none of the formats.
  bool unknown_as_bvh = false;
  IngestStageTimes* times = nullptr;  // filled when given
};

// Reads and ingests one take from `paths`: {take.bvh} or {skeleton.asf, motion.amc} in either
// order. Usage errors name what is missing (an ASF without its AMC, two BVH files, ...). This is the
// whole of `ringside ingest` but for the GLB writer (write_take_glb) and the printing; the files'
// hash runs on a second thread while they are parsed.
Result<Take> ingest_take_files(const std::vector<std::string>& paths, const TakeFileOptions& options,
                               IngestReport* report = nullptr);

}  // namespace ringside::pipeline
