// Ingest on small hand-made skeletons: option parsing, rigidity warnings, unit detection failures.
#include <gtest/gtest.h>

#include "ringside/mocap/bvh.hpp"
#include "ringside/mocap/ingest.hpp"
#include "ringside/mocap/pose.hpp"

using namespace ringside;
using namespace ringside::pipeline;

namespace {

// A 1.75-unit-tall stick figure (metres), Y-up, facing +Z: hips, spine to head, two legs.
std::string figure(double scale, const std::string& leg_channels = "CHANNELS 3 Zrotation Xrotation Yrotation",
                   const std::string& frames = "0 0.95 0 0 0 0 0 0 0 0 0 0 0 0 0\n0 0.95 0.1 0 10 0 0 0 0 0 0 0 0 0 0\n") {
  auto n = [&](double v) { return std::to_string(v * scale); };
  return "HIERARCHY\nROOT Hips\n{\n OFFSET 0 0 0\n CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
         " JOINT Spine\n {\n  OFFSET 0 " + n(0.3) + " 0\n  CHANNELS 3 Zrotation Xrotation Yrotation\n"
         "  End Site\n  {\n   OFFSET 0 " + n(0.5) + " 0\n  }\n }\n"
         " JOINT LeftLeg\n {\n  OFFSET " + n(0.1) + " 0 0\n  " + leg_channels + "\n"
         "  End Site\n  {\n   OFFSET 0 " + n(-0.95) + " " + n(0.05) + "\n  }\n }\n"
         " JOINT RightLeg\n {\n  OFFSET " + n(-0.1) + " 0 0\n  CHANNELS 3 Zrotation Xrotation Yrotation\n"
         "  End Site\n  {\n   OFFSET 0 " + n(-0.95) + " " + n(0.05) + "\n  }\n }\n}\n"
         "MOTION\nFrames: 2\nFrame Time: 0.5\n" + frames;
}

}  // namespace

TEST(IngestOptions, ParsesUnits) {
  EXPECT_FALSE(parse_units("auto")->metres_per_unit.has_value());
  EXPECT_DOUBLE_EQ(*parse_units("cm")->metres_per_unit, 0.01);
  EXPECT_DOUBLE_EQ(*parse_units("MM")->metres_per_unit, 0.001);
  EXPECT_DOUBLE_EQ(*parse_units("in")->metres_per_unit, 0.0254);
  EXPECT_DOUBLE_EQ(*parse_units("0.056444")->metres_per_unit, 0.056444);
  for (const char* bad : {"", "furlong", "-1", "0", "nan", "1e999", "2x"}) {
    auto r = parse_units(bad);
    ASSERT_FALSE(r.ok()) << bad;
    EXPECT_EQ(r.error().kind, ErrorKind::Usage);
  }
}

TEST(IngestOptions, ParsesUpAxes) {
  EXPECT_FALSE(parse_up("auto")->has_value());
  EXPECT_EQ(*parse_up("z").value(), Axis::PosZ);
  EXPECT_EQ(*parse_up("-Y").value(), Axis::NegY);
  EXPECT_EQ(*parse_up("+x").value(), Axis::PosX);
  EXPECT_FALSE(parse_up("up").ok());
  EXPECT_EQ(parse_up("w").error().kind, ErrorKind::Usage);
}

TEST(Ingest, DetectsEachUnitFromTheStandingHeight) {
  const std::pair<const char*, double> units[] = {{"m", 1}, {"cm", 0.01}, {"mm", 0.001}, {"in", 0.0254}, {"ft", 0.3048}};
  for (auto [name, metres] : units) {
    auto bvh = parse_bvh(figure(1.0 / metres), "fig.bvh");
    ASSERT_TRUE(bvh.ok()) << bvh.error().format();
    IngestReport rep;
    auto take = ingest_bvh(bvh.value(), {}, &rep);
    ASSERT_TRUE(take.ok()) << take.error().format();
    EXPECT_EQ(rep.unit_name, name);
    EXPECT_NEAR(rep.standing_height_m, 1.75, 1e-6);
    EXPECT_NEAR(rest_height(take.value()), 1.75, 1e-5);
  }
}

TEST(Ingest, UndetectableUnitsAreAnErrorThatNamesTheCandidates) {
  auto bvh = parse_bvh(figure(7.0), "giant.bvh");  // 12.25 units: no candidate gives a human
  ASSERT_TRUE(bvh.ok());
  auto take = ingest_bvh(bvh.value(), {});
  ASSERT_FALSE(take.ok());
  EXPECT_EQ(take.error().kind, ErrorKind::BadInput);
  EXPECT_NE(take.error().format().find("giant.bvh: error: cannot tell the units: the rest pose is 12.25 units tall"),
            std::string::npos)
      << take.error().format();
  EXPECT_NE(take.error().format().find("pass --units"), std::string::npos);
  IngestOptions opt;
  opt.units = parse_units("0.1").value();
  IngestReport rep;
  auto given = ingest_bvh(bvh.value(), opt, &rep);
  ASSERT_TRUE(given.ok());
  EXPECT_NEAR(rep.standing_height_m, 1.225, 1e-9);
}

TEST(Ingest, NonRootPositionChannelsThatMoveKeepATranslationTrack) {
  // LeftLeg gets position channels that stray 2 cm from its OFFSET on frame 2: nothing the file says
  // may be lost, so it keeps a translation track, and a warning says how far it moves.
  std::string t = figure(1.0, "CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation",
                         "0 0.95 0 0 0 0 0 0 0 0.1 0 0 0 0 0 0 0 0\n0 0.95 0 0 0 0 0 0 0 0.1 0.02 0 0 0 0 0 0 0\n");
  auto bvh = parse_bvh(t, "six.bvh");
  ASSERT_TRUE(bvh.ok()) << bvh.error().format();
  IngestReport rep;
  auto take = ingest_bvh(bvh.value(), {}, &rep);
  ASSERT_TRUE(take.ok());
  ASSERT_EQ(rep.warnings.size(), 1u);
  EXPECT_EQ(rep.warnings[0].line, 15);
  EXPECT_EQ(rep.warnings[0].severity, Severity::Warning);
  EXPECT_NE(rep.warnings[0].message.find("'LeftLeg' has position channels that move (up to 20.0 mm over the take, "
                                         "20.0 mm from its OFFSET at frame 2): kept as a translation track"),
            std::string::npos)
      << rep.warnings[0].format();
  const int leg = take->find_node("LeftLeg");
  const Track* kept = take->animations[0].find(leg, TrackPath::Translation);
  ASSERT_NE(kept, nullptr);
  EXPECT_FLOAT_EQ(kept->values[3 + 1], 0.02f);
  EXPECT_EQ(take->root(), 0);
  EXPECT_EQ(take->extras["ringside"]["keptTranslations"].size(), 1u);
  EXPECT_TRUE(take->extras["ringside"]["droppedTranslations"].empty());
}

TEST(Ingest, PositionChannelsThatRepeatTheOffsetAreDroppedSilently) {
  std::string t = figure(1.0, "CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation",
                         "0 0.95 0 0 0 0 0 0 0 0.1 0 0 0 0 0 0 0 0\n0 0.95 0 0 0 0 0 0 0 0.1 0 0 0 0 0 0 0 0\n");
  auto bvh = parse_bvh(t, "six.bvh");
  ASSERT_TRUE(bvh.ok()) << bvh.error().format();
  IngestReport rep;
  auto take = ingest_bvh(bvh.value(), {}, &rep);
  ASSERT_TRUE(take.ok());
  EXPECT_TRUE(rep.warnings.empty());
  int translations = 0;
  for (const auto& tr : take->animations[0].tracks) translations += tr.path == TrackPath::Translation;
  EXPECT_EQ(translations, 1);
  EXPECT_EQ(take->extras["ringside"]["droppedTranslations"].size(), 1u);
}

TEST(Ingest, RootMotionAndRotationsInGltfConventions) {
  auto bvh = parse_bvh(figure(100), "cm.bvh");  // centimetres; frame 2 moves 10 cm along Z, pitches 10 deg
  ASSERT_TRUE(bvh.ok());
  auto take = ingest_bvh(bvh.value(), {});
  ASSERT_TRUE(take.ok());
  const Track* root = take->animations[0].find(0, TrackPath::Translation);
  ASSERT_NE(root, nullptr);
  EXPECT_NEAR(root->values[3 + 2], 0.001, 1e-7);  // 0.1 cm -> 0.001 m
  EXPECT_NEAR(root->values[3 + 1], 0.0095, 1e-7);
  const Track* rot = take->animations[0].find(0, TrackPath::Rotation);
  ASSERT_NE(rot, nullptr);
  // 10 deg about X: (sin 5deg, 0, 0, cos 5deg).
  EXPECT_NEAR(rot->values[4], std::sin(5 * M_PI / 180), 1e-7);
  EXPECT_NEAR(rot->values[7], std::cos(5 * M_PI / 180), 1e-7);
  EXPECT_EQ(take->nodes.size(), 7u);  // 4 joints + 3 end sites
  EXPECT_TRUE(take->nodes[4].end_site);
  EXPECT_EQ(take->nodes[4].name, "Spine_End");
  EXPECT_NEAR(take->frame_rate, 2.0, 1e-12);
  EXPECT_FLOAT_EQ(root->times[1], 0.5f);
}
