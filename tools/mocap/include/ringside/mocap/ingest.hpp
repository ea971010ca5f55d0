// BVH -> Take: axis and unit conversion to glTF conventions (+Y up, metres, +Z forward), Euler
// channels to unit quaternions, with the detection rules documented in docs/ingest.md.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "ringside/core/error.hpp"
#include "ringside/mocap/bvh.hpp"
#include "ringside/mocap/take.hpp"

namespace ringside::pipeline {

// The file axis that points up: +X, +Y, +Z, -X, -Y, -Z.
enum class Axis { PosX, PosY, PosZ, NegX, NegY, NegZ };
const char* to_string(Axis a);

struct UnitSpec {
  std::optional<double> metres_per_unit;  // empty: detect from the standing height
  std::string name;                        // "m", "cm", ..., or the number as given
};

// Parses "auto|m|cm|mm|in|ft|cmu|<metres per unit>".
Result<UnitSpec> parse_units(std::string_view text);
// Parses "auto|x|y|z|+x|-x|...": empty optional for auto.
Result<std::optional<Axis>> parse_up(std::string_view text);

struct IngestOptions {
  std::optional<Axis> up;          // empty: detect
  UnitSpec units;                  // metres_per_unit empty: detect
  bool auto_facing = true;         // rotate by a multiple of 90 deg about +Y so the rest pose faces +Z
  std::string name;                // animation name; default: the file's stem
  std::string source_sha256;       // stored in extras when given
  std::string units_evidence;      // why the given units hold (default: "given with --units")
};

struct IngestReport {
  Axis up = Axis::PosY;
  bool up_detected = false;
  std::string up_evidence;
  double metres_per_unit = 1;
  std::string unit_name;
  bool units_detected = false;
  double standing_height_units = 0;   // the figure's extent along the up axis, file units
  double standing_height_m = 0;
  // Where the height was measured: "rest pose", or "posed frames" (the median over sampled frames)
  // when the rest pose is not a figure (zero OFFSETs, or all along one line) or gives no human height.
  std::string height_source = "rest pose";
  std::string rest_pose_problem;      // why the rest pose was not used; empty when it was
  std::string units_evidence;
  int facing_quarter_turns = 0;       // applied yaw, in multiples of 90 deg
  std::string facing_evidence;
  // The joint whose translation carries the travel: the root, or the shallowest joint with moving
  // position channels below a static root (docs/ingest.md, "Translation below the root").
  int motion_root = 0;
  std::string motion_root_evidence;
  // Joints other than the motion root whose position channels differ from their OFFSET: each keeps a
  // translation track, so nothing the file says is lost.
  struct KeptTranslation {
    std::string joint;
    double max_from_offset_m = 0;  // largest distance of the channels' position from the OFFSET
    double range_m = 0;            // largest distance from the first frame's position (0: constant)
  };
  std::vector<KeptTranslation> kept_translations;
  std::vector<Diagnostic> warnings;
};

// Human height band used to recognise units (metres).
inline constexpr double kMinHumanHeight = 1.2;
inline constexpr double kMaxHumanHeight = 2.3;

Result<Take> ingest_bvh(const BvhFile& bvh, const IngestOptions& options, IngestReport* report = nullptr);

struct AsfSkeleton;
struct AmcMotion;
// ASF/AMC -> Take, through asf_amc_to_bvh and the same conversion: a take of the same shape (motion
// root, units, facing, report, extras) as a BVH one. Units, when not given, are the ASF's own
// (`:units length`); the animation is named after the AMC file; extras.ringside.source names both
// files. `frame_rate` in Hz: AMC files do not store one (CMU captures at 120 Hz).
inline constexpr double kDefaultAmcRate = 120;
Result<Take> ingest_asf_amc(const AsfSkeleton& skeleton, const AmcMotion& motion, double frame_rate,
                            const IngestOptions& options, IngestReport* report = nullptr,
                            const std::string& skeleton_sha256 = {});

}  // namespace ringside::pipeline
