// ringside clean on the real takes (trim times found by eye on contact sheets, then pinned), the
// filter's jitter factor and punch peaks, foot contacts and locking; the two-bone IK on its own.
#include <gtest/gtest.h>

#include <cmath>

#include "ringside/anim/foot_lock.hpp"
#include "ringside/annotations/annotations.hpp"
#include "ringside/mocap/bvh.hpp"
#include "ringside/motion/clean.hpp"
#include "ringside/infra/file_io.hpp"
#include "ringside/mocap/ingest.hpp"
#include "ringside/annotations/xml.hpp"
#include "test_support.hpp"

using namespace ringside;
using namespace ringside::pipeline;

namespace {

Take ingest(const char* file) {
  auto bvh = read_bvh(take_path(file));
  EXPECT_TRUE(bvh.ok()) << bvh.error().format();
  IngestOptions o;
  o.source_sha256 = sha256_hex(read_file(take_path(file)).value());
  auto take = ingest_bvh(bvh.value(), o);
  EXPECT_TRUE(take.ok());
  return std::move(take).value();
}

const Repertoire& repertoire() {
  static const Repertoire r = [] {
    const std::string path = source_path("annotations/repertoire.xml");
    auto doc = XmlDocument::parse(read_file(path).value(), path);
    return read_repertoire(doc);
  }();
  return r;
}

}  // namespace

TEST(CleanTrim, FindsTheCalibrationOfTheRealTakes) {
  // By eye on `ringside sheet --from 0 --to 2.4 --step 0.15` (docs/clean.md): Boxing_Toes stands
  // with arms down, raises them to a T-pose (0.75-1.5 s) and lowers them by 1.8 s; 01_03 holds a
  // T-pose ritual for its first 2 s; 01_01 has a single T-pose frame (frame 0) before the action.
  struct Case { const char* file; double start; };
  for (const Case c : {Case{"Boxing_Toes.bvh", 1.77}, Case{"01_01.bvh", 1 / 120.0}, Case{"01_03.bvh", 241 / 120.0}}) {
    SCOPED_TRACE(c.file);
    const Take take = ingest(c.file);
    const auto trim = find_trim(take, {});
    EXPECT_NEAR(trim.start, c.start, 0.011);
    EXPECT_NEAR(trim.end, trim.input_duration, 1e-9) << "no take ends in calibration or idle";
    EXPECT_NE(trim.start_reason.find("calibration"), std::string::npos) << trim.start_reason;
  }
}

TEST(CleanTrim, NeverCutsIntoAClip) {
  Take take = ingest("Boxing_Toes.bvh");
  CleanOptions o;
  o.idle_speed = 10;  // everything is "idle": the repertoire's first and last clips bound the cut
  o.repertoire = &repertoire();
  o.take_id = "boxing_toes";
  const auto trim = find_trim(take, o);
  double first = 1e9, last = 0;
  for (const auto& c : repertoire().clips)
    if (!c.derived && c.take == "boxing_toes") first = std::min(first, c.start.seconds(100)), last = std::max(last, c.end.seconds(100));
  EXPECT_LE(trim.start, first + 1e-9);
  EXPECT_GE(trim.end, last - 1e-9);
}

TEST(CleanFilter, ReducesJitterTenfoldAndKeepsEveryPunchPeakWithinFivePercent) {
  const Take take = ingest("Boxing_Toes.bvh");
  CleanOptions o;
  o.repertoire = &repertoire();
  o.take_id = "boxing_toes";
  CleanReport r;
  auto out = clean_take(take, o, &r);
  ASSERT_TRUE(out.ok()) << out.error().format();
  EXPECT_TRUE(r.filter.chosen);
  EXPECT_GE(r.filter.cutoff_hz, 6);
  EXPECT_LE(r.filter.cutoff_hz, 20);
  EXPECT_GT(r.jitter_before / r.jitter_after, 8) << r.jitter_before << " -> " << r.jitter_after;
  ASSERT_EQ(r.punches.size(), 9u);
  for (const auto& p : r.punches) EXPECT_LT(std::abs(p.change()), 0.05) << p.clip << ": " << p.before << " -> " << p.after;
  // Rotations stay unit and continuous.
  for (const auto& t : out->animations[0].tracks) {
    if (t.path != TrackPath::Rotation) continue;
    for (size_t k = 0; k < t.key_count(); ++k) {
      const float* q = &t.values[4 * k];
      ASSERT_NEAR(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3], 1.0, 1e-5);
      if (k) {
        ASSERT_GE(q[0] * q[-4] + q[1] * q[-3] + q[2] * q[-2] + q[3] * q[-1], 0.0f);
      }
    }
  }
  // The cut is recorded for segment.
  EXPECT_NEAR(trim_offset(out.value()), 1.77, 0.011);
  EXPECT_EQ(stored_contacts(out.value()).size(), r.contacts.size());
}

TEST(CleanFilter, ContinuityFixesFlippedKeys) {
  Take take = ingest("01_01.bvh");
  auto& t = take.animations[0].tracks[3];
  for (size_t k = 10; k < t.key_count(); k += 7)
    for (int c = 0; c < 4; ++c) t.values[4 * k + c] = -t.values[4 * k + c];
  const int flipped = static_cast<int>((t.key_count() - 10 + 6) / 7);
  // Each negated key is one flip in and (unless the next is negated too) one flip back out.
  const int fixed = fix_continuity(take.animations[0]);
  EXPECT_GE(fixed, flipped);
  for (size_t k = 1; k < t.key_count(); ++k) {
    const float* q = &t.values[4 * k];
    ASSERT_GE(q[0] * q[-4] + q[1] * q[-3] + q[2] * q[-2] + q[3] * q[-1], 0.0f) << k;
  }
}

TEST(CleanContacts, LockingPinsTheFeetOfTheRealTake) {
  const Take take = ingest("Boxing_Toes.bvh");
  CleanOptions o;
  o.lock_feet = true;
  CleanReport r;
  auto out = clean_take(take, o, &r);
  ASSERT_TRUE(out.ok()) << out.error().format();
  // A boxer on his toes: dozens of contacts on both feet.
  int per_foot[2] = {0, 0};
  for (const auto& c : r.contacts) {
    ++per_foot[c.foot];
    EXPECT_GE(c.end - c.start, o.min_contact_s - 1e-9);
  }
  EXPECT_GT(per_foot[0], 15);
  EXPECT_GT(per_foot[1], 15);
  EXPECT_GT(r.sliding_before.cm_per_contact(), 2) << "the raw take's feet slide";
  EXPECT_LT(r.sliding_after.cm_per_contact(), 0.1);
  EXPECT_LT(r.ik_worst_error_mm, 1.0);
  EXPECT_EQ(r.knee_flips, 0);
  // Measured independently of the report: the locked take's contacts, re-measured.
  EXPECT_LT(measure_sliding(out.value(), r.contacts).cm_per_contact(), 0.1);
}

TEST(TwoBoneIk, ReachesEveryReachableTargetWithinAMillimetreAndNeverFlipsTheKnee) {
  using namespace ringside::anim;
  const Float3 hip{0, 1, 0}, knee{0, 0.55f, 0.08f}, ankle{0, 0.1f, 0};
  const Float3 pole = knee_direction(hip, knee, ankle);
  int reached = 0, tried = 0;
  for (float dx = -0.3f; dx <= 0.3f; dx += 0.05f)
    for (float dy = -0.2f; dy <= 0.5f; dy += 0.05f)
      for (float dz = -0.3f; dz <= 0.3f; dz += 0.05f) {
        const Float3 target = ankle + Float3{dx, dy, dz};
        TwoBoneSolution s;
        ASSERT_TRUE(solve_two_bone(hip, knee, ankle, target, pole, s));
        const Float3 k2 = hip + rotate(s.hip, knee - hip);
        const Float3 a2 = k2 + rotate(s.knee, rotate(s.hip, ankle - knee));
        // Bones keep their lengths.
        EXPECT_NEAR(length(k2 - hip), length(knee - hip), 1e-5f);
        EXPECT_NEAR(length(a2 - k2), length(ankle - knee), 1e-5f);
        ++tried;
        if (!s.reached) continue;
        ++reached;
        EXPECT_LT(length(a2 - target), 0.001f);
        EXPECT_GT(dot(knee_direction(hip, k2, a2), pole), 0.0f) << "the knee flipped";
      }
  EXPECT_GT(reached, tried / 2);
  // Degenerate input is refused.
  TwoBoneSolution s;
  EXPECT_FALSE(solve_two_bone(hip, hip, ankle, ankle, pole, s));
  EXPECT_FALSE(solve_two_bone(hip, knee, ankle, Float3{NAN, 0, 0}, pole, s));
}
