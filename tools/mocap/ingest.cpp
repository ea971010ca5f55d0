// BVH -> Take conversion. Detection rules and conventions are documented in docs/ingest.md.
#include "ringside/mocap/ingest.hpp"
#include "ringside/mocap/asf_amc.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cstring>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <map>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include "ringside/infra/format.hpp"
#include "ringside/mocap/naming.hpp"
#include "ringside/infra/parallel.hpp"
#include "sincos.hpp"

namespace ringside::pipeline {

const char* to_string(Axis a) {
  static const char* names[] = {"+X", "+Y", "+Z", "-X", "-Y", "-Z"};
  return names[static_cast<int>(a)];
}

namespace {

struct NamedUnit {
  const char* name;
  double metres;
  const char* label;
};
// Candidate units for detection. "cmu" is the CMU ASF length unit (1/0.45 inch) that the widely
// used BVH conversions of the CMU database keep.
constexpr NamedUnit kUnits[] = {
    {"m", 1.0, "metres"},        {"cm", 0.01, "centimetres"}, {"mm", 0.001, "millimetres"},
    {"in", 0.0254, "inches"},    {"ft", 0.3048, "feet"},      {"cmu", 0.0254 / 0.45, "CMU units (1/0.45 in)"},
};

std::string fmt(const char* f, double v) { return format_number(v, f); }

std::string lower(std::string_view s) {
  std::string out(s);
  for (auto& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

}  // namespace

// The largest length ingest writes: far beyond any capture volume, far inside float's range.
constexpr double kMaxMetres = 1e4;

Result<UnitSpec> parse_units(std::string_view text) {
  std::string t = lower(text);
  if (t == "auto") return UnitSpec{};
  for (const auto& u : kUnits)
    if (t == u.name) return UnitSpec{u.metres, u.name};
  double v = 0;
  auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  if (ec == std::errc() && ptr == t.data() + t.size() && v >= 1e-6 && v <= 1e3)
    return UnitSpec{v, std::string(text)};
  return Error::usage("--units: '" + std::string(text) +
                      "' is not auto, m, cm, mm, in, ft, cmu or a number of metres per unit from 1e-6 to 1000");
}

Result<std::optional<Axis>> parse_up(std::string_view text) {
  std::string t = lower(text);
  if (t == "auto") return std::optional<Axis>{};
  static const std::pair<const char*, Axis> names[] = {
      {"x", Axis::PosX},  {"y", Axis::PosY},  {"z", Axis::PosZ},  {"+x", Axis::PosX}, {"+y", Axis::PosY},
      {"+z", Axis::PosZ}, {"-x", Axis::NegX}, {"-y", Axis::NegY}, {"-z", Axis::NegZ}};
  for (const auto& [n, a] : names)
    if (t == n) return std::optional<Axis>{a};
  return Error::usage("--up: '" + std::string(text) + "' is not auto, x, y, z, -x, -y or -z");
}

namespace {

constexpr double kDegToRad = 3.14159265358979323846 / 180.0;

glm::dquat axis_angle(int axis, double radians) {
  double s = std::sin(radians * 0.5), c = std::cos(radians * 0.5);
  glm::dquat q(c, 0, 0, 0);
  q[axis] = s;  // glm::qua indexes x, y, z, w
  return q;
}

// q * (rotation about the X, Y or Z axis with half-angle sine s and cosine c), expanded: the axis
// quaternion has two non-zero components, so this is 8 multiplies instead of 16.
inline glm::dquat mul_axis(const glm::dquat& q, int axis, double s, double c) {
  switch (axis) {
    case 0: return glm::dquat(q.w * c - q.x * s, q.w * s + q.x * c, q.y * c + q.z * s, q.z * c - q.y * s);
    case 1: return glm::dquat(q.w * c - q.y * s, q.x * c - q.z * s, q.w * s + q.y * c, q.z * c + q.x * s);
    default: return glm::dquat(q.w * c - q.z * s, q.x * c + q.y * s, q.y * c - q.x * s, q.w * s + q.z * c);
  }
}

// A BVH joint's local rotation at one frame: the product of its rotation channels in file order.
glm::dquat joint_rotation(const BvhJoint& j, const float* frame) {
  glm::dquat q(1, 0, 0, 0);
  for (size_t k = 0; k < j.channels.size(); ++k) {
    auto c = j.channels[k];
    if (is_rotation(c)) q = q * axis_angle(channel_axis(c), frame[j.first_channel + k] * kDegToRad);
  }
  return q;
}

// Local translation: the OFFSET, with any position channels replacing their component.
glm::dvec3 joint_translation(const BvhJoint& j, const float* frame) {
  glm::dvec3 p(j.offset[0], j.offset[1], j.offset[2]);
  if (frame)
    for (size_t k = 0; k < j.channels.size(); ++k) {
      auto c = j.channels[k];
      if (!is_rotation(c)) p[channel_axis(c)] = frame[j.first_channel + k];
    }
  return p;
}

// World positions (file axes and units) of every joint followed by every end site.
// frame == nullptr gives the rest pose (zero rotations, OFFSETs only).
void file_space_points(const BvhFile& bvh, const float* frame, std::vector<glm::dvec3>& points,
                       std::vector<glm::dquat>& rot) {
  const size_t nj = bvh.joints.size();
  points.resize(nj + bvh.end_sites.size());
  rot.resize(nj);
  for (size_t i = 0; i < nj; ++i) {
    const auto& j = bvh.joints[i];
    glm::dvec3 t = joint_translation(j, frame);
    glm::dquat r = frame ? joint_rotation(j, frame) : glm::dquat(1, 0, 0, 0);
    if (j.parent < 0) {
      points[i] = t;
      rot[i] = r;
    } else {
      points[i] = points[j.parent] + rot[j.parent] * t;
      rot[i] = rot[j.parent] * r;
    }
  }
  for (size_t e = 0; e < bvh.end_sites.size(); ++e) {
    const auto& s = bvh.end_sites[e];
    points[nj + e] = points[s.parent] + rot[s.parent] * glm::dvec3(s.offset[0], s.offset[1], s.offset[2]);
  }
}

// Rotation that takes the file's up axis to +Y.
glm::dquat up_to_y(Axis up) {
  const double h = 0.5 * 3.14159265358979323846;
  switch (up) {
    case Axis::PosY: return glm::dquat(1, 0, 0, 0);
    case Axis::PosZ: return axis_angle(0, -h);                   // (x,y,z) -> (x, z, -y)
    case Axis::NegZ: return axis_angle(0, h);                    // (x,y,z) -> (x, -z, y)
    case Axis::PosX: return axis_angle(2, h);                    // (x,y,z) -> (-y, x, z)
    case Axis::NegX: return axis_angle(2, -h);                   // (x,y,z) -> (y, -x, z)
    case Axis::NegY: return axis_angle(0, 2 * h);                // (x,y,z) -> (x, -y, -z)
  }
  return glm::dquat(1, 0, 0, 0);
}

Axis signed_axis(const glm::dvec3& v) {
  int a = 0;
  for (int k = 1; k < 3; ++k)
    if (std::abs(v[k]) > std::abs(v[a])) a = k;
  return static_cast<Axis>(v[a] >= 0 ? a : a + 3);
}

glm::dvec3 centroid(const std::vector<glm::dvec3>& pts, const std::vector<int>& idx) {
  glm::dvec3 c(0.0);
  for (int i : idx) c += pts[i];
  return c / static_cast<double>(idx.size());
}

// A rest pose that is not a figure: every OFFSET zero, or all of them along one line (the figure is
// only formed by the motion's channels). Its extent says nothing about the performer's height or facing.
bool degenerate_rest(const BvhFile& bvh, std::string* why) {
  std::vector<glm::dvec3> pts;
  std::vector<glm::dquat> rot;
  file_space_points(bvh, nullptr, pts, rot);
  // Joints only: bone tips (End Sites) carry no channels, so they keep their OFFSETs either way.
  glm::dvec3 lo(std::numeric_limits<double>::infinity()), hi(-std::numeric_limits<double>::infinity());
  for (size_t i = 0; i < bvh.joints.size(); ++i) { lo = glm::min(lo, pts[i]); hi = glm::max(hi, pts[i]); }
  double e[3] = {hi.x - lo.x, hi.y - lo.y, hi.z - lo.z};
  std::sort(e, e + 3);
  if (!(e[2] > 0)) { if (why) *why = "every joint's OFFSET is zero"; return true; }
  if (e[1] < 0.1 * e[2]) {
    if (why) *why = "the OFFSETs lie along one line (" + format_number(e[1] / e[2] * 100, "%.1f") + "% as wide as long)";
    return true;
  }
  return false;
}

// Frames sampled for detection: about 120, spread over the take.
std::vector<int> sampled_frames(const BvhFile& bvh) {
  std::vector<int> out;
  const int step = std::max(1, bvh.frame_count / 120);
  for (int f = 0; f < bvh.frame_count; f += step) out.push_back(f);
  return out;
}

// The median, over sampled frames, of the posed figure's extent along +Y after `to_y` (file units).
double posed_height(const BvhFile& bvh, const glm::dquat& to_y, int* frames_used) {
  std::vector<glm::dvec3> pts;
  std::vector<glm::dquat> rot;
  std::vector<double> heights;
  for (int f : sampled_frames(bvh)) {
    file_space_points(bvh, bvh.frame(f), pts, rot);
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const auto& p : pts) {
      const double y = (to_y * p).y;
      lo = std::min(lo, y);
      hi = std::max(hi, y);
    }
    heights.push_back(hi - lo);
  }
  if (frames_used) *frames_used = static_cast<int>(heights.size());
  if (heights.empty()) return 0;
  std::nth_element(heights.begin(), heights.begin() + heights.size() / 2, heights.end());
  return heights[heights.size() / 2];
}

// Splits the skeleton at its first branching joint into the upper body (the branch holding the
// most tips: head and hands) and the rest (the legs). Tips are end sites and childless joints.
struct BodySplit {
  std::vector<int> upper, lower;  // indices into file_space_points()
  bool ok = false;
  std::string upper_name;
};

BodySplit split_body(const BvhFile& bvh) {
  const int nj = static_cast<int>(bvh.joints.size());
  std::vector<std::vector<int>> kids(nj);      // child joints
  std::vector<std::vector<int>> ends(nj);      // end-site point indices
  for (int i = 1; i < nj; ++i) kids[bvh.joints[i].parent].push_back(i);
  for (size_t e = 0; e < bvh.end_sites.size(); ++e) ends[bvh.end_sites[e].parent].push_back(nj + static_cast<int>(e));
  // Tips below each joint, collected bottom-up (children follow parents in file order).
  std::vector<std::vector<int>> tips(nj);
  for (int i = nj - 1; i >= 0; --i) {
    tips[i] = ends[i];
    if (kids[i].empty() && ends[i].empty()) tips[i].push_back(i);
    for (int c : kids[i]) tips[i].insert(tips[i].end(), tips[c].begin(), tips[c].end());
  }
  BodySplit split;
  int b = 0;
  while (kids[b].size() + ends[b].size() == 1 && kids[b].size() == 1) b = kids[b][0];
  if (kids[b].size() + ends[b].size() < 2) return split;
  // Branches: each child joint's tips, and each end site alone.
  std::vector<std::vector<int>> branches;
  std::vector<std::string> names;
  for (int c : kids[b]) { branches.push_back(tips[c]); names.push_back(bvh.joints[c].name); }
  for (int e : ends[b]) { branches.push_back({e}); names.push_back("End Site"); }
  size_t best = 0;
  for (size_t i = 1; i < branches.size(); ++i)
    if (branches[i].size() > branches[best].size()) best = i;
  bool tie = false;
  for (size_t i = 0; i < branches.size(); ++i) tie = tie || (i != best && branches[i].size() == branches[best].size());
  if (tie) {
    // Equal tip counts (e.g. a head and two feet): the upper body is the branch pointing away from
    // the others in the rest pose.
    std::vector<glm::dvec3> pts;
    std::vector<glm::dquat> rot;
    file_space_points(bvh, nullptr, pts, rot);
    std::vector<glm::dvec3> dir(branches.size());
    for (size_t i = 0; i < branches.size(); ++i) dir[i] = centroid(pts, branches[i]) - pts[b];
    double lowest = std::numeric_limits<double>::infinity(), second = lowest;
    for (size_t i = 0; i < branches.size(); ++i) {
      glm::dvec3 others(0.0);
      for (size_t k = 0; k < branches.size(); ++k)
        if (k != i) others += dir[k];
      double d = glm::dot(dir[i], others);
      if (d < lowest) { second = lowest; lowest = d; best = i; }
      else if (d < second) second = d;
    }
    if (!(lowest < 0 && lowest < second)) return split;  // still ambiguous
  }
  for (size_t i = 0; i < branches.size(); ++i) {
    auto& dst = i == best ? split.upper : split.lower;
    dst.insert(dst.end(), branches[i].begin(), branches[i].end());
  }
  split.upper_name = names[best];
  split.ok = !split.upper.empty() && !split.lower.empty();
  return split;
}

void detect_up(const BvhFile& bvh, IngestReport& rep) {
  BodySplit split = split_body(bvh);
  std::vector<glm::dvec3> pts;
  std::vector<glm::dquat> rot;
  if (!split.ok) {
    const bool posed = degenerate_rest(bvh, nullptr);
    file_space_points(bvh, posed ? bvh.frame(0) : nullptr, pts, rot);
    glm::dvec3 lo(std::numeric_limits<double>::infinity()), hi(-std::numeric_limits<double>::infinity());
    for (const auto& p : pts) { lo = glm::min(lo, p); hi = glm::max(hi, p); }
    glm::dvec3 ext = hi - lo;
    rep.up = signed_axis(ext);
    rep.up_evidence = std::string("no upper-body/legs split in the hierarchy; chose the longest extent of the ") +
                      (posed ? "first frame's pose (the rest pose is not a figure)" : "rest pose");
    rep.warnings.push_back({bvh.path, 0, 0, Severity::Warning,
                            std::string("could not tell the up axis from the hierarchy; guessed ") +
                                to_string(rep.up) + " (pass --up to be sure)"});
    return;
  }
  glm::dvec3 sum(0.0);
  int votes[6] = {0, 0, 0, 0, 0, 0}, sampled = 0;
  for (int f : sampled_frames(bvh)) {
    file_space_points(bvh, bvh.frame(f), pts, rot);
    glm::dvec3 v = centroid(pts, split.upper) - centroid(pts, split.lower);
    double len = glm::length(v);
    if (len <= 0) continue;
    sum += v / len;
    ++votes[static_cast<int>(signed_axis(v))];
    ++sampled;
  }
  rep.up = signed_axis(sum);
  int agree = votes[static_cast<int>(rep.up)];
  rep.up_evidence = "the upper body ('" + split.upper_name + "' branch) is above the feet along " +
                    to_string(rep.up) + " in " + std::to_string(agree) + " of " + std::to_string(sampled) +
                    " sampled frames";
  if (sampled == 0 || agree * 2 < sampled)
    rep.warnings.push_back({bvh.path, 0, 0, Severity::Warning,
                            std::string("up axis ") + to_string(rep.up) + " is uncertain: " + rep.up_evidence +
                                " (pass --up to be sure)"});
}

// Left-minus-right vectors of the joint pairs, summed: in the rest pose, or (posed) over sampled
// frames in the frame of the hierarchy's root joint, which is where the rest pose would stand.
void detect_facing(const BvhFile& bvh, const glm::dquat& to_y, bool posed, IngestReport& rep) {
  std::vector<glm::dvec3> pts;
  std::vector<glm::dquat> rot;
  std::vector<std::vector<glm::dvec3>> poses;
  if (!posed) {
    file_space_points(bvh, nullptr, pts, rot);
    poses.push_back(pts);
  } else {
    for (int f : sampled_frames(bvh)) {
      file_space_points(bvh, bvh.frame(f), pts, rot);
      const glm::dquat inv = glm::conjugate(rot[0]);
      for (auto& p : pts) p = inv * (p - pts[0]);
      poses.push_back(pts);
    }
  }
  std::map<std::string, int> left, right;
  for (size_t i = 0; i < bvh.joints.size(); ++i) {
    std::string key;
    int s = side_of(bvh.joints[i].name, key);
    if (s > 0) left[key] = static_cast<int>(i);
    if (s < 0) right[key] = static_cast<int>(i);
  }
  glm::dvec3 lv(0.0);
  int pairs = 0;
  for (const auto& [key, li] : left) {
    auto it = right.find(key);
    if (it == right.end()) continue;
    for (const auto& p : poses) lv += to_y * (p[li] - p[it->second]);
    ++pairs;
  }
  lv.y = 0;
  if (pairs == 0 || glm::length(lv) < 1e-9) {
    rep.facing_quarter_turns = 0;
    rep.facing_evidence = "no left/right joint pairs by name; facing kept as in the file";
    return;
  }
  glm::dvec3 forward(-lv.z, 0.0, lv.x);  // left x up
  double heading = std::atan2(forward.x, forward.z) / (0.5 * 3.14159265358979323846);
  int k = static_cast<int>(std::lround(heading));
  k = ((k % 4) + 4) % 4;
  rep.facing_quarter_turns = k;
  static const char* dirs[] = {"+Z", "+X", "-Z", "-X"};
  rep.facing_evidence = std::to_string(pairs) + " left/right joint pairs put the " +
                        (posed ? "posed frames (in the root joint's frame; the rest pose is not a figure)" : "rest pose") +
                        " facing " + dirs[k] +
                        (k == 0 ? "; no turn needed" : "; turned " + std::to_string(k * 90) + " deg about +Y");
}

std::string unique_name(std::string base, const std::vector<Node>& nodes) {
  auto taken = [&](const std::string& n) {
    return std::any_of(nodes.begin(), nodes.end(), [&](const Node& x) { return x.name == n; });
  };
  if (!taken(base)) return base;
  for (int i = 2;; ++i)
    if (!taken(base + std::to_string(i))) return base + std::to_string(i);
}

}  // namespace

namespace {

// The candidate unit that makes `height_units` a human height, nearest 1.75 m; null when none does.
const NamedUnit* human_unit(double height_units) {
  const NamedUnit* best = nullptr;
  for (const auto& u : kUnits) {
    const double h = height_units * u.metres;
    if (h >= kMinHumanHeight && h <= kMaxHumanHeight &&
        (!best || std::abs(std::log(h / 1.75)) < std::abs(std::log(height_units * best->metres / 1.75))))
      best = &u;
  }
  return best;
}

// The rest pose's extent along the up axis, in file units.
double rest_height_units(const BvhFile& bvh, const glm::dquat& to_y) {
  std::vector<glm::dvec3> pts;
  std::vector<glm::dquat> rot;
  file_space_points(bvh, nullptr, pts, rot);
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const auto& p : pts) {
    double y = (to_y * p).y;
    lo = std::min(lo, y);
    hi = std::max(hi, y);
  }
  return hi - lo;
}

// The figure's height in file units: the rest pose's, or the posed frames' when the rest pose is not
// a figure or gives no human height in any unit.
void measure_height(const BvhFile& bvh, const IngestOptions& options, const glm::dquat& to_y, bool rest_degenerate, double rest_height,
                    IngestReport& rep) {
  rep.standing_height_units = rest_height;
  const bool auto_units = !options.units.metres_per_unit;
  if (rest_degenerate || (auto_units && !human_unit(rep.standing_height_units))) {
    if (!rest_degenerate)
      rep.rest_pose_problem = "the rest pose is " + fmt("%.4g", rep.standing_height_units) +
                              " units tall, no human height in any candidate unit";
    int used = 0;
    rep.standing_height_units = posed_height(bvh, to_y, &used);
    rep.height_source = "posed frames";
    rep.rest_pose_problem += "; measured the median height of " + std::to_string(used) + " posed frames instead";
  }
}

// Units from the measured height: the one candidate in the human band, or an error that lists what
// each candidate gives.
Status detect_units(const BvhFile& bvh, double rest_height, bool rest_degenerate, IngestReport& rep) {
  const std::string measured = rep.height_source == "rest pose" ? "rest pose" : "posed figure (median of sampled frames)";
  rep.units_detected = true;
  const NamedUnit* best = human_unit(rep.standing_height_units);
  std::string tried;
  for (const auto& u : kUnits)
    tried += std::string(tried.empty() ? "" : ", ") + u.name + " " + fmt("%.3g m", rep.standing_height_units * u.metres);
  const std::string heights =
      rest_degenerate ? "the posed figure (median of sampled frames) is " + fmt("%.4g", rep.standing_height_units) +
                            " units tall along " + to_string(rep.up) + " (" + rep.rest_pose_problem + ")"
                      : "the rest pose is " + fmt("%.4g", rest_height) + " units tall along " + to_string(rep.up) +
                            " and the posed figure " + fmt("%.4g", rep.standing_height_units) + " (median of sampled frames)";
  if (!best)
    return Error::input(bvh.path, 0, 0,
                        "cannot tell the units: " + heights + ", and no candidate gives a human height of " +
                            fmt("%.1f", kMinHumanHeight) + "-" + fmt("%.1f", kMaxHumanHeight) + " m (" + tried +
                            "); pass --units");
  rep.metres_per_unit = best->metres;
  rep.unit_name = best->name;
  rep.units_evidence = measured + " " + fmt("%.4g", rep.standing_height_units) + " units tall = " +
                       fmt("%.3f", rep.standing_height_units * best->metres) + " m in " + best->label +
                       ", the only candidate in the human band " + fmt("%.1f", kMinHumanHeight) + "-" +
                       fmt("%.1f", kMaxHumanHeight) + " m";
  if (!rep.rest_pose_problem.empty()) rep.units_evidence += " (" + rep.rest_pose_problem + ")";
  return {};
}

// Every length that reaches the output must be a float a glTF reader accepts, and a figure's:
// an OFFSET or a position beyond kMaxMetres is a broken file, not a take (docs/reliability.md).
Status check_lengths(const BvhFile& bvh, double s) {
  for (const auto& j : bvh.joints)
    for (double v : j.offset)
      if (!(std::abs(v * s) <= kMaxMetres))
        return Error::input(bvh.path, j.line, 0, "joint '" + j.name + "' has an OFFSET " + fmt("%.4g", v * s) +
                                                     " m long; lengths beyond " + fmt("%g", kMaxMetres) + " m are refused");
  for (const auto& e : bvh.end_sites)
    for (double v : e.offset)
      if (!(std::abs(v * s) <= kMaxMetres))
        return Error::input(bvh.path, e.line, 0, "End Site OFFSET " + fmt("%.4g", v * s) + " m long; lengths beyond " +
                                                     fmt("%g", kMaxMetres) + " m are refused");
  for (const auto& j : bvh.joints)
    for (size_t c = 0; c < j.channels.size(); ++c) {
      if (is_rotation(j.channels[c])) continue;
      for (int f = 0; f < bvh.frame_count; ++f) {
        const double v = bvh.motion[static_cast<size_t>(f) * bvh.channel_count + j.first_channel + c] * s;
        if (!(std::abs(v) <= kMaxMetres))
          return Error::input(bvh.path, j.line, 0, "joint '" + j.name + "': " + to_string(j.channels[c]) + " at frame " +
                                                       std::to_string(f + 1) + " is " + fmt("%.4g", v) + " m; positions beyond " +
                                                       fmt("%g", kMaxMetres) + " m are refused");
      }
    }
  return {};
}

// The skeleton: a node per joint, then one per End Site, offsets in metres in the output frame `Q`.
void add_skeleton(const BvhFile& bvh, const glm::dquat& Q, double s, Take& take) {
  const int nj = static_cast<int>(bvh.joints.size());
  take.nodes.reserve(nj + bvh.end_sites.size());
  for (int i = 0; i < nj; ++i) {
    const auto& j = bvh.joints[i];
    Node n;
    n.name = unique_name(j.name, take.nodes);
    n.parent = j.parent;
    glm::dvec3 o = Q * (glm::dvec3(j.offset[0], j.offset[1], j.offset[2]) * s);
    n.translation = {static_cast<float>(o.x), static_cast<float>(o.y), static_cast<float>(o.z)};
    take.nodes.push_back(std::move(n));
  }
  for (const auto& e : bvh.end_sites) {
    Node n;
    n.name = unique_name(bvh.joints[e.parent].name + "_End", take.nodes);
    n.parent = e.parent;
    n.end_site = true;
    glm::dvec3 o = Q * (glm::dvec3(e.offset[0], e.offset[1], e.offset[2]) * s);
    n.translation = {static_cast<float>(o.x), static_cast<float>(o.y), static_cast<float>(o.z)};
    take.nodes.push_back(std::move(n));
  }
}

// Position channels, measured in metres: how far each joint's channels put it from its OFFSET,
// and how far it travels from its first frame; and whether any of its channels changes.
struct PositionUse {
  double from_offset = 0, range = 0;
  int worst_frame = 0;
  bool varies = false;
};

std::vector<PositionUse> position_use(const BvhFile& bvh, double s) {
  const int nj = static_cast<int>(bvh.joints.size()), nf = bvh.frame_count;
  std::vector<PositionUse> use(nj);
  for (int i = 0; i < nj; ++i) {
    const auto& j = bvh.joints[i];
    for (size_t k = 0; k < j.channels.size() && !use[i].varies; ++k) {
      const int c = j.first_channel + static_cast<int>(k);
      const float v0 = bvh.frame(0)[c];
      for (int f = 1; f < nf && !use[i].varies; ++f) use[i].varies = bvh.frame(f)[c] != v0;
    }
    if (!j.has_position()) continue;
    const glm::dvec3 off(j.offset[0], j.offset[1], j.offset[2]), first = joint_translation(j, bvh.frame(0));
    for (int f = 0; f < nf; ++f) {
      const glm::dvec3 p = joint_translation(j, bvh.frame(f));
      const double d = glm::length(p - off) * s;
      if (d > use[i].from_offset) { use[i].from_offset = d; use[i].worst_frame = f; }
      use[i].range = std::max(use[i].range, glm::length(p - first) * s);
    }
  }
  return use;
}

constexpr double kMovesM = 0.001, kKeepM = 1e-5;

// The motion root: the root when its positions move; otherwise the first joint whose positions move
// by more than 1 mm on the chain from the root down to the first branching joint (the hips), below
// ancestors whose channels never change (a static `Root` or `joint_Root` above `Hips`).
int find_motion_root(const BvhFile& bvh, const std::vector<PositionUse>& use, IngestReport& rep) {
  const int nj = static_cast<int>(bvh.joints.size());
  int motion = 0;
  if (!(use[0].range > kMovesM)) {
    std::vector<int> child_count(nj, 0), only_child(nj, -1);
    for (int i = 1; i < nj; ++i) {
      ++child_count[bvh.joints[i].parent];
      only_child[bvh.joints[i].parent] = i;
    }
    for (const auto& e : bvh.end_sites) ++child_count[e.parent];
    for (int i = 0; child_count[i] == 1 && only_child[i] > 0 && !use[i].varies;) {
      i = only_child[i];
      if (use[i].range > kMovesM) { motion = i; break; }
    }
  }
  rep.motion_root = motion;
  if (motion == 0)
    rep.motion_root_evidence = "the root '" + bvh.joints[0].name + "'" +
                               (use[0].range > kMovesM ? " travels " + fmt("%.2f", use[0].range) + " m"
                                                       : " (no joint's positions carry travel)");
  else
    rep.motion_root_evidence = "the root '" + bvh.joints[0].name + "' is static; '" + bvh.joints[motion].name +
                               "' below it travels " + fmt("%.2f", use[motion].range) + " m";
  return motion;
}

// What became of each joint's position channels, for the take's extras.
struct TranslationChoices {
  nlohmann::json dropped = nlohmann::json::array(), kept = nlohmann::json::array();
};

// The motion root's translation track (always present, so clips can carry root motion); any other
// joint whose position channels differ from its OFFSET keeps a translation track of its own.
TranslationChoices add_translation_tracks(const BvhFile& bvh, int motion_root, const std::vector<PositionUse>& use, const glm::dquat& Q,
                                          double s, const std::vector<float>& times, Animation& anim, IngestReport& rep) {
  TranslationChoices out;
  const int nj = static_cast<int>(bvh.joints.size()), nf = bvh.frame_count;
  for (int i = 0; i < nj; ++i) {
    const auto& j = bvh.joints[i];
    const bool is_motion_root = i == motion_root;
    if (!is_motion_root && !j.has_position()) continue;
    if (!is_motion_root && !(use[i].from_offset > kKeepM)) {
      // Position channels that repeat the OFFSET: nothing is lost by not keeping them.
      out.dropped.push_back({{"joint", j.name}, {"maxDeviationMetres", use[i].from_offset}, {"frame", use[i].worst_frame + 1}});
      continue;
    }
    Track t;
    t.node = i;
    t.path = TrackPath::Translation;
    t.times = times;
    t.values.resize(static_cast<size_t>(nf) * 3);
    for (int f = 0; f < nf; ++f) {
      glm::dvec3 p = Q * (joint_translation(j, bvh.frame(f)) * s);
      for (int k = 0; k < 3; ++k) t.values[f * 3 + k] = static_cast<float>(p[k]);
    }
    anim.tracks.push_back(std::move(t));
    if (is_motion_root) continue;
    rep.kept_translations.push_back({j.name, use[i].from_offset, use[i].range});
    out.kept.push_back({{"joint", j.name}, {"maxFromOffsetMetres", use[i].from_offset}, {"rangeMetres", use[i].range}});
    if (use[i].range > kMovesM)
      rep.warnings.push_back({bvh.path, j.line, 0, Severity::Warning,
                              "joint '" + j.name + "' has position channels that move (up to " +
                                  fmt("%.1f", use[i].range * 1000) + " mm over the take, " +
                                  fmt("%.1f", use[i].from_offset * 1000) + " mm from its OFFSET at frame " +
                                  std::to_string(use[i].worst_frame + 1) + "): kept as a translation track"});
  }
  return out;
}

// One joint's rotation channels as a quaternion track in the output frame `Q`.
void fill_rotation_track(const BvhFile& bvh, int i, const glm::dquat& Q, const std::vector<float>& times, Track& t) {
  const auto& j = bvh.joints[i];
  const int nf = bvh.frame_count;
  const glm::dquat Qi = glm::conjugate(Q);
  const bool identity = Q == glm::dquat(1, 0, 0, 0);  // Y-up, facing +Z: conjugation is a no-op
  t.node = i;
  t.path = TrackPath::Rotation;
  t.times = times;
  // The joint's rotation channels (file order): value index and axis.
  int idx[6], axis[6], count = 0;
  for (size_t k = 0; k < j.channels.size(); ++k)
    if (is_rotation(j.channels[k])) {
      idx[count] = j.first_channel + static_cast<int>(k);
      axis[count++] = channel_axis(j.channels[k]);
    }
  // Blocks of keys: their half-angles first, then the sines and cosines in one vectorized pass
  // (small enough to stay in cache), then the products.
  constexpr int kBlock = 256;
  double half[kBlock * 6], sn[kBlock * 6], cs[kBlock * 6];
  t.values.resize(static_cast<size_t>(nf) * 4);
  float* out = t.values.data();
  glm::dquat prev(1, 0, 0, 0);
  for (int f0 = 0; f0 < nf; f0 += kBlock) {
    const int keys = std::min(kBlock, nf - f0);
    for (int f = 0; f < keys; ++f) {
      const float* frame = bvh.frame(f0 + f);
      for (int k = 0; k < count; ++k) half[f * count + k] = frame[idx[k]] * kDegToRad * 0.5;
    }
    detail::sincos_n(half, sn, cs, static_cast<size_t>(keys) * count);
    for (int f = 0; f < keys; ++f) {
      glm::dquat q(1, 0, 0, 0);
      for (int k = 0; k < count; ++k) q = mul_axis(q, axis[k], sn[f * count + k], cs[f * count + k]);
      if (!identity) q = Q * q * Qi;
      // One sign per key, continuous along the track (w >= 0 at the first key), so that component-wise
      // consumers and slerp see no spurious flips.
      if (f0 + f == 0 ? q.w < 0 : glm::dot(q, prev) < 0) q = -q;
      prev = q;
      float* o = out + 4 * static_cast<size_t>(f0 + f);
      o[0] = static_cast<float>(q.x);
      o[1] = static_cast<float>(q.y);
      o[2] = static_cast<float>(q.z);
      o[3] = static_cast<float>(q.w);
    }
  }
}

// Rotation tracks, one per joint with rotation channels, converted in parallel into their slots.
void add_rotation_tracks(const BvhFile& bvh, const glm::dquat& Q, const std::vector<float>& times, Animation& anim) {
  std::vector<int> rotated;
  for (int i = 0; i < static_cast<int>(bvh.joints.size()); ++i)
    if (bvh.joints[i].has_rotation()) rotated.push_back(i);
  const size_t first_rotation = anim.tracks.size();
  anim.tracks.resize(first_rotation + rotated.size());
  parallel_for(static_cast<int>(rotated.size()),
               [&](int r) { fill_rotation_track(bvh, rotated[r], Q, times, anim.tracks[first_rotation + r]); });
}

// The take's "ringside" extras: its source and every choice ingest made, with the evidence.
nlohmann::json take_extras(const BvhFile& bvh, const IngestOptions& options, const Take& take, const IngestReport& rep,
                           const TranslationChoices& translations) {
  nlohmann::json source = {{"path", bvh.path},
                           {"format", "bvh"},
                           {"frames", bvh.frame_count},
                           {"frameTime", bvh.frame_time},
                           {"channels", bvh.channel_count}};
  if (!options.source_sha256.empty()) source["sha256"] = options.source_sha256;
  nlohmann::json extras = {
      {"kind", "take"},
      {"formatVersion", 1},
      {"source", source},
      {"frameRate", take.frame_rate},
      {"upAxis", {{"source", to_string(rep.up)}, {"detected", rep.up_detected}, {"evidence", rep.up_evidence}}},
      {"units",
       {{"name", rep.unit_name},
        {"metresPerUnit", rep.metres_per_unit},
        {"detected", rep.units_detected},
        {"standingHeightUnits", rep.standing_height_units},
        {"standingHeightMetres", rep.standing_height_m},
        {"evidence", rep.units_evidence}}},
      {"facing", {{"quarterTurns", rep.facing_quarter_turns}, {"evidence", rep.facing_evidence}}},
      {"motionRoot", {{"joint", bvh.joints[take.motion_root].name}, {"evidence", rep.motion_root_evidence}}},
      {"heightSource", rep.height_source},
      {"keptTranslations", translations.kept},
      {"droppedTranslations", translations.dropped},
  };
  if (!rep.rest_pose_problem.empty()) extras["restPoseProblem"] = rep.rest_pose_problem;
  return extras;
}

}  // namespace

Result<Take> ingest_bvh(const BvhFile& bvh, const IngestOptions& options, IngestReport* report_out) {
  IngestReport rep;
  rep.warnings = bvh.warnings;
  if (bvh.joints.empty()) return Error::input(bvh.path, 0, 0, "the hierarchy has no joints");
  if (bvh.frame_count <= 0) return Error::input(bvh.path, 0, 0, "the take has zero frames");

  // Up axis, then units from the figure's height along it.
  if (options.up) {
    rep.up = *options.up;
    rep.up_evidence = "given with --up";
  } else {
    detect_up(bvh, rep);
    rep.up_detected = true;
  }
  const glm::dquat to_y = up_to_y(rep.up);
  const bool rest_degenerate = degenerate_rest(bvh, &rep.rest_pose_problem);
  const double rest_height = rest_height_units(bvh, to_y);
  measure_height(bvh, options, to_y, rest_degenerate, rest_height, rep);
  if (options.units.metres_per_unit) {
    rep.metres_per_unit = *options.units.metres_per_unit;
    rep.unit_name = options.units.name;
    rep.units_evidence = options.units_evidence.empty() ? "given with --units" : options.units_evidence;
  } else if (auto st = detect_units(bvh, rest_height, rest_degenerate, rep); !st) {
    return st.error();
  }
  rep.standing_height_m = rep.standing_height_units * rep.metres_per_unit;
  const double s = rep.metres_per_unit;
  if (auto st = check_lengths(bvh, s); !st) return st.error();

  // Facing.
  if (options.auto_facing) {
    detect_facing(bvh, to_y, rest_degenerate, rep);
  } else {
    rep.facing_evidence = "kept as in the file (--facing keep)";
  }
  const glm::dquat yaw = axis_angle(1, -rep.facing_quarter_turns * 0.5 * 3.14159265358979323846);
  const glm::dquat Q = yaw * to_y;

  Take take;
  take.frame_rate = 1.0 / bvh.frame_time;
  add_skeleton(bvh, Q, s, take);
  Animation anim;
  anim.name = options.name.empty() ? std::filesystem::path(bvh.path).stem().string() : options.name;
  std::vector<float> times(bvh.frame_count);
  for (int f = 0; f < bvh.frame_count; ++f) times[f] = static_cast<float>(f * bvh.frame_time);
  const auto use = position_use(bvh, s);
  take.motion_root = find_motion_root(bvh, use, rep);
  const auto translations = add_translation_tracks(bvh, take.motion_root, use, Q, s, times, anim, rep);
  add_rotation_tracks(bvh, Q, times, anim);
  // Root's rest translation: its OFFSET (BVH position channels replace it when animated).
  take.animations.push_back(std::move(anim));
  take.extras["ringside"] = take_extras(bvh, options, take, rep, translations);
  if (report_out) *report_out = std::move(rep);
  return take;
}

Result<Take> ingest_asf_amc(const AsfSkeleton& skeleton, const AmcMotion& motion, double frame_rate,
                            const IngestOptions& options, IngestReport* report, const std::string& skeleton_sha256) {
  auto bvh = asf_amc_to_bvh(skeleton, motion, frame_rate);
  if (!bvh) return bvh.error();
  IngestOptions o = options;
  if (o.name.empty()) o.name = std::filesystem::path(motion.path).stem().string();
  if (!o.units.metres_per_unit) {
    o.units.metres_per_unit = skeleton.metres_per_unit();
    o.units.name = "asf";
    o.units_evidence = "the ASF's :units length " + format_number(skeleton.length, "%g") + ": 1 unit = 1/" +
                       format_number(skeleton.length, "%g") + " inch";
  }
  auto take = ingest_bvh(bvh.value(), o, report);
  if (!take) return take.error();
  auto& source = take->extras["ringside"]["source"];
  source = {{"path", motion.path},
            {"format", "asf/amc"},
            {"skeleton", skeleton.path},
            {"frames", motion.frame_count},
            {"firstFrameNumber", motion.first_frame_number},
            {"frameTime", bvh->frame_time},
            {"frameRateGiven", frame_rate},
            {"channels", motion.channel_count},
            {"angles", motion.degrees ? "degrees" : "radians"}};
  if (!options.source_sha256.empty()) source["sha256"] = options.source_sha256;
  if (!skeleton_sha256.empty()) source["skeletonSha256"] = skeleton_sha256;
  return take;
}

}  // namespace ringside::pipeline
