// Retargeting on synthetic skeletons (tests/retarget/synthetic_humanoid.hpp): other bone axes and
// rest poses give the same world motion, longer or differently proportioned legs keep planted feet
// planted, the glove reaches the source's impact point in arm lengths, and bad inputs say why.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "ringside/mocap/pose.hpp"
#include "ringside/retarget/borrow.hpp"
#include "ringside/retarget/retarget.hpp"
#include "synthetic_humanoid.hpp"

using namespace ringside;
using namespace ringside::pipeline;
using synthetic::Shape;

namespace {

constexpr double kPi = 3.14159265358979323846;

std::vector<glm::dvec3> positions(const Take& take, const Animation& a, double t) {
  std::vector<LocalTransform> local, world;
  sample_local_pose(take, a, t, local);
  local_to_world(take, local, world);
  std::vector<glm::dvec3> out;
  for (const auto& w : world) out.push_back(w.translation);
  return out;
}

void put(Track& t, const glm::dquat& q) { t.values.insert(t.values.end(), {float(q.x), float(q.y), float(q.z), float(q.w)}); }

// Every joint swings about its own axis (its rest rotation kept underneath), the root travels and
// turns: one second at the take's rate.
Animation wobble(const Take& take) {
  Animation a;
  a.name = "wobble";
  const int n = static_cast<int>(take.frame_rate) + 1;
  std::vector<float> times;
  for (int k = 0; k < n; ++k) times.push_back(static_cast<float>(k / take.frame_rate));
  for (size_t i = 0; i < take.nodes.size(); ++i) {
    if (take.nodes[i].end_site) continue;
    Track t{static_cast<int>(i), TrackPath::Rotation, times, {}};
    const glm::dvec3 axis = glm::normalize(glm::dvec3(std::cos(2.3 * i), 0.5 + std::sin(1.1 * i), std::sin(0.4 * i + 1)));
    for (float time : times)
      put(t, to_dquat(take.nodes[i].rotation) * glm::angleAxis(0.6 * std::sin(2 * kPi * time + i), axis));
    a.tracks.push_back(std::move(t));
  }
  Track root{0, TrackPath::Translation, times, {}};
  for (float time : times)
    root.values.insert(root.values.end(), {float(0.1 * std::sin(2 * kPi * time)), float(synthetic::hips_height({}) + 0.03 * std::sin(4 * kPi * time)), float(0.3 * time)});
  a.tracks.push_back(std::move(root));
  return a;
}

RetargetOptions plain() {
  RetargetOptions o;
  o.lock_feet = false;
  o.keep_impact = false;
  return o;
}

double worst_position_difference(const Take& a, const Animation& aa, const Take& b, const Animation& ba) {
  double worst = 0;
  for (int k = 0; k <= static_cast<int>(a.frame_rate); ++k) {
    const auto pa = positions(a, aa, k / a.frame_rate), pb = positions(b, ba, k / a.frame_rate);
    for (size_t i = 0; i < pa.size(); ++i) worst = std::max(worst, glm::length(pa[i] - pb[i]));
  }
  return worst;
}

// Both feet planted where they stand at rest while the hips squat, sway and lean forward: the legs
// solved analytically (knees forward), the feet level, on the source skeleton with identity rests.
Animation squat(const Take& take, const Shape& s) {
  Animation a = wobble(take);
  a.name = "squat";
  a.tracks.clear();
  const int n = static_cast<int>(take.frame_rate) + 1;
  std::vector<float> times;
  for (int k = 0; k < n; ++k) times.push_back(static_cast<float>(k / take.frame_rate));
  std::vector<Track> rot(take.nodes.size());
  for (size_t i = 0; i < take.nodes.size(); ++i) rot[i] = {static_cast<int>(i), TrackPath::Rotation, times, {}};
  Track root{0, TrackPath::Translation, times, {}};
  const double H = synthetic::hips_height(s);
  for (float time : times) {
    const double u = 2 * kPi * time;
    const glm::dvec3 hips(0.04 * std::sin(u), H - 0.08 * (1 - std::cos(u)), 0.05 * std::sin(u));
    root.values.insert(root.values.end(), {float(hips.x), float(hips.y), float(hips.z)});
    for (size_t i = 0; i < take.nodes.size(); ++i) put(rot[i], glm::dquat(1, 0, 0, 0));
    for (int side : {+1, -1}) {
      const std::string p = side > 0 ? "Left" : "Right";
      const int up = take.find_node(p + "UpLeg"), knee = take.find_node(p + "Knee"), ankle = take.find_node(p + "Ankle");
      const glm::dvec3 hip = hips + glm::dvec3(side * s.hip_half, -0.05, 0), foot(side * s.hip_half, s.ankle, 0);
      const double d = glm::distance(hip, foot), x = (s.thigh * s.thigh - s.shin * s.shin + d * d) / (2 * d);
      const glm::dvec3 axis = (foot - hip) / d;
      glm::dvec3 fwd = glm::dvec3(0, 0, 1) - axis * axis.z;
      fwd = glm::normalize(fwd);
      const glm::dvec3 k = hip + axis * x + fwd * std::sqrt(std::max(0.0, s.thigh * s.thigh - x * x));
      const auto between = [](glm::dvec3 from, glm::dvec3 to) {
        from = glm::normalize(from), to = glm::normalize(to);
        return glm::normalize(glm::dquat(1 + glm::dot(from, to), glm::cross(from, to)));
      };
      const glm::dquat thigh_w = between({0, -1, 0}, k - hip), shin_w = between({0, -1, 0}, foot - k);
      const size_t at = rot[up].values.size() - 4;
      auto set = [&](int node, const glm::dquat& q) {
        for (int c = 0; c < 4; ++c) rot[node].values[at + c] = c < 3 ? float(q[c]) : float(q.w);
      };
      set(up, thigh_w);
      set(knee, glm::conjugate(thigh_w) * shin_w);
      set(ankle, glm::conjugate(shin_w));
    }
  }
  for (size_t i = 0; i < take.nodes.size(); ++i)
    if (!take.nodes[i].end_site) a.tracks.push_back(std::move(rot[i]));
  a.tracks.push_back(std::move(root));
  a.extras["ringside"]["events"] = {{{"type", "contact"}, {"time", 0.0}, {"duration", 1.0}, {"joint", "LeftToes"}},
                                    {{"type", "contact"}, {"time", 0.0}, {"duration", 1.0}, {"joint", "RightToes"}}};
  return a;
}

// The right arm throws a hook: the shoulder swings it forward and the elbow bends to 90 degrees at
// the impact (0.5 s).
Animation hook(const Take& take) {
  Animation a = wobble(take);
  a.name = "hook";
  for (auto& t : a.tracks) {
    if (t.path != TrackPath::Rotation) continue;
    const std::string& name = take.nodes[t.node].name;
    for (size_t k = 0; k < t.key_count(); ++k) {
      const double u = std::sin(kPi * t.times[k]);  // 0 -> 1 at 0.5 s -> 0
      glm::dquat q(1, 0, 0, 0);
      if (name == "RightShoulder") q = glm::angleAxis(-0.9 * u, glm::dvec3(0, 1, 0));
      else if (name == "RightElbow") q = glm::angleAxis(-kPi / 2 * u, glm::dvec3(0, 1, 0));
      else if (name != "Hips") q = glm::dquat(1, 0, 0, 0);
      else q = glm::angleAxis(0.2 * u, glm::dvec3(0, 1, 0));
      q = to_dquat(take.nodes[t.node].rotation) * q;
      for (int c = 0; c < 3; ++c) t.values[k * 4 + c] = float(q[c]);
      t.values[k * 4 + 3] = float(q.w);
    }
  }
  a.extras["ringside"]["events"] = {{{"type", "impact"}, {"time", 0.5}, {"joint", "RightWrist"}, {"target", "head"}}};
  return a;
}

}  // namespace

TEST(Retarget, OtherBoneAxesGiveTheSameWorldMotion) {
  const Take a = synthetic::humanoid({});
  Shape twisted;
  twisted.rest_twist = 1.2;
  twisted.numbered = true;
  const Take b = synthetic::humanoid(twisted);
  // Same rest positions, other rest rotations: the local quaternions differ...
  ASSERT_GT(std::abs(b.nodes[3].rotation[3] - 1.0f), 0.01f);
  const Animation clip = wobble(a);
  auto on_b = retarget_clip(a, clip, b, plain());
  ASSERT_TRUE(on_b.ok()) << on_b.error().format();
  // ... but every joint and bone tip is where it was.
  const double there = worst_position_difference(a, clip, b, on_b.value());
  EXPECT_LT(there, 1e-4) << there;
  // And back again.
  Take b_clip = b;
  b_clip.animations = {on_b.value()};
  auto back = retarget_clip(b_clip, on_b.value(), a, plain());
  ASSERT_TRUE(back.ok()) << back.error().format();
  EXPECT_LT(worst_position_difference(a, clip, a, back.value()), 1e-4);
  std::printf("other bone axes: largest joint difference %.6f mm\n", there * 1000);
}

TEST(Retarget, AnotherRestPoseGivesTheSameWorldMotion) {
  const Take t_pose = synthetic::humanoid({});
  Shape a;
  a.a_pose = true;
  a.rest_twist = 0.4;
  const Take a_pose = synthetic::humanoid(a);
  const Animation clip = wobble(t_pose);
  auto out = retarget_clip(t_pose, clip, a_pose, plain());
  ASSERT_TRUE(out.ok()) << out.error().format();
  const double worst = worst_position_difference(t_pose, clip, a_pose, out.value());
  EXPECT_LT(worst, 1e-4) << worst;
}

TEST(Retarget, PairsJointsByRoleAndReportsTheRest) {
  Shape rich;  // the CMU layout: hip bones, a longer spine, fingers
  rich.hip_bone = rich.fingers = true;
  rich.spine = 4;
  const Take cmu_like = synthetic::humanoid(rich), plain_take = synthetic::humanoid({});
  auto down = retarget_mapping(cmu_like, plain_take);
  ASSERT_TRUE(down.ok()) << down.error().format();
  auto has = [](const std::vector<std::string>& v, const std::string& s) { return std::find(v.begin(), v.end(), s) != v.end(); };
  for (const char* j : {"LeftFingerBase", "LeftFingers", "RightThumb", "LeftHipBone", "RightHipBone"}) EXPECT_TRUE(has(down->dropped, j)) << j;
  EXPECT_TRUE(down->unmapped.empty());
  const auto pair_of = [&](const RetargetReport& r, const std::string& target) {
    for (const auto& m : r.mapped) if (m.target == target) return m;
    return RetargetMapping{};
  };
  EXPECT_EQ(pair_of(down.value(), "LeftUpLeg").source, "LeftUpLeg");
  EXPECT_EQ(pair_of(down.value(), "LeftUpLeg").role, "left leg upper");
  EXPECT_EQ(pair_of(down.value(), "RightWrist").role, "right arm lower");
  EXPECT_EQ(pair_of(down.value(), "Spine2").source, "Spine4");  // the chest: where the arms branch
  EXPECT_EQ(pair_of(down.value(), "Spine1").source, "Spine2");  // half way up, by proportion
  auto up = retarget_mapping(plain_take, cmu_like);
  ASSERT_TRUE(up.ok());
  for (const char* j : {"LeftHipBone", "LeftFingerBase", "RightThumb"}) EXPECT_TRUE(has(up->unmapped, j)) << j;
  EXPECT_EQ(pair_of(up.value(), "Spine4").source, "Spine2");
}

TEST(Retarget, LongerLegsOfOtherProportionsKeepFeetPlanted) {
  const Shape s;
  const Take source = synthetic::humanoid(s);
  Shape tall;
  tall.thigh = 0.54;   // longer, and thighs longer than shins
  tall.shin = 0.44;
  tall.rest_twist = 0.5;
  const Take target = synthetic::humanoid(tall);
  const Animation clip = squat(source, s);
  RetargetOptions unlocked = plain(), locked;
  RetargetReport loose, held;
  ASSERT_TRUE(retarget_clip(source, clip, target, unlocked, &loose).ok());
  auto out = retarget_clip(source, clip, target, locked, &held);
  ASSERT_TRUE(out.ok()) << out.error().format();
  ASSERT_EQ(held.clips.size(), 1u);
  const auto& m = held.clips[0];
  std::printf("legs %.3fx: foot slide source %.2f mm, unlocked %.2f mm, locked %.2f mm; knee flips %d\n", m.leg_scale,
              m.source_foot_slide_m * 1000, loose.clips[0].max_foot_slide_m * 1000, m.max_foot_slide_m * 1000, m.knee_flips);
  // Leg length: the hip joints' rest height (5 cm under the root) above the feet's lowest point (the toes, 2 cm up).
  EXPECT_NEAR(m.leg_scale, (synthetic::hips_height(tall) - 0.07) / (synthetic::hips_height(s) - 0.07), 1e-6);
  EXPECT_EQ(m.contacts, 2);
  EXPECT_LT(m.source_foot_slide_m, 1e-3);
  EXPECT_GT(loose.clips[0].max_foot_slide_m, 0.01);  // the proportions alone make the feet slide...
  EXPECT_LE(m.max_foot_slide_m, 0.01);               // ... and the lock holds them
  EXPECT_EQ(m.knee_flips, 0);
  EXPECT_EQ(m.elbow_flips, 0);
  // The events name the target's joints.
  const auto& ev = out->extras["ringside"]["events"];
  EXPECT_EQ(ev[0]["joint"], "LeftToes");
  EXPECT_EQ(out->extras["ringside"]["retargeted"]["clip"], "squat");
}

TEST(Retarget, TheGloveReachesTheSourceImpactInArmLengths) {
  const Take source = synthetic::humanoid({});
  Shape boxer;
  boxer.upper_arm = 0.36;  // longer arms, the upper arm longer than the forearm
  boxer.forearm = 0.25;
  boxer.numbered = true;
  const Take target = synthetic::humanoid(boxer);
  const Animation clip = hook(source);
  RetargetReport free_arm, reached;
  RetargetOptions no_ik = plain();
  ASSERT_TRUE(retarget_clip(source, clip, target, no_ik, &free_arm).ok());
  auto out = retarget_clip(source, clip, target, RetargetOptions{}, &reached);
  ASSERT_TRUE(out.ok()) << out.error().format();
  const auto& m = reached.clips[0];
  std::printf("hook: glove error at the impact %.2f%% without the arm IK, %.3f%% with; elbow flips %d\n",
              free_arm.clips[0].glove_path_error * 100, m.glove_path_error * 100, m.elbow_flips);
  EXPECT_EQ(m.impacts, 1);
  EXPECT_GT(free_arm.clips[0].glove_path_error, 0.05);
  EXPECT_LE(m.glove_path_error, 0.05);
  EXPECT_LT(m.glove_path_error, 0.005);
  EXPECT_EQ(m.elbow_flips, 0);
  // The impact's joint is the target's wrist (numbered names).
  EXPECT_EQ(out->extras["ringside"]["events"][0]["joint"], target.nodes[target.find_node("n" + std::to_string(source.find_node("RightWrist")))].name);
}

TEST(Retarget, AClipOverAnotherSkeletonIsRefused) {
  Shape rich;
  rich.hip_bone = rich.fingers = true;
  rich.spine = 4;
  const Take big = synthetic::humanoid(rich), small = synthetic::humanoid({});
  const Animation clip = wobble(big);
  auto r = retarget_clip(small, clip, big, plain());
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().format().find("over another skeleton"), std::string::npos) << r.error().format();
  Animation on_end_site = wobble(small);
  on_end_site.tracks[0].node = small.find_node("HeadEnd");
  auto e = retarget_clip(small, on_end_site, big, plain());
  ASSERT_FALSE(e.ok());
  EXPECT_NE(e.error().format().find("'HeadEnd', an End Site of the source skeleton"), std::string::npos) << e.error().format();
}

TEST(Retarget, ATakeWithoutLimbsIsRefused) {
  Take stick;
  stick.frame_rate = 30;
  stick.nodes = {{"Hips", -1, {0, 1, 0}}, {"Spine", 0, {0, 0.4, 0}}, {"Head", 1, {0, 0.4, 0}}, {"Top", 2, {0, 0.2, 0}, {0, 0, 0, 1}, true}};
  const Take body = synthetic::humanoid({});
  auto r = retarget_clip(body, wobble(body), stick, plain());
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().format().find("the target skeleton: cannot find the left arm"), std::string::npos) << r.error().format();
  auto s = retarget_clip(stick, wobble(stick), body, plain());
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().format().find("the source skeleton: "), std::string::npos) << s.error().format();
  Take no_rate = body;
  no_rate.frame_rate = 0;
  auto n = retarget_clip(no_rate, wobble(body), body, plain());
  ASSERT_FALSE(n.ok());
  EXPECT_NE(n.error().format().find("no frame rate"), std::string::npos);
}

// borrow_missing_actions: what one performer lacks comes from the first who has it, flagged.
namespace {
Animation acting(const Take& take, const std::string& name, const std::string& action) {
  Animation a = wobble(take);
  a.name = name;
  a.extras["ringside"]["action"] = action;
  return a;
}
int count_action(const Take& t, const std::string& action) {
  int n = 0;
  for (const auto& a : t.animations) n += a.extras["ringside"].value("action", std::string()) == action;
  return n;
}
}  // namespace

TEST(Borrow, EachPerformerGetsTheActionsOnlyOthersHaveFlaggedAndNeverLentOn) {
  Shape tall, short_armed, third;
  tall.thigh = 0.5;
  short_armed.upper_arm = 0.24;
  third.spine = 3;
  Take a = humanoid(tall), b = humanoid(short_armed), c = humanoid(third);
  a.animations = {acting(a, "jab_01", "jab"), acting(a, "jab_02", "jab"), acting(a, "guard_01", "guard")};
  b.animations = {acting(b, "guard_01", "guard"), acting(b, "fall_01", "fall")};
  std::vector<PerformerClips> p{{"a", &a}, {"b", &b}, {"c", &c}};
  BorrowReport report;
  ASSERT_TRUE(borrow_missing_actions(p, {}, &report).ok());
  // a lacks fall (from b); b lacks jab (from a); c lacks all three: jab and guard from a, fall from b.
  EXPECT_EQ(count_action(a, "fall"), 1);
  EXPECT_EQ(count_action(b, "jab"), 2);
  EXPECT_EQ(count_action(b, "guard"), 1);  // b's own: nothing borrowed for what he has
  EXPECT_EQ(count_action(c, "jab"), 2);
  EXPECT_EQ(count_action(c, "guard"), 1);
  EXPECT_EQ(count_action(c, "fall"), 1);
  EXPECT_EQ(report.clips.size(), 1u + 2u + 4u);
  for (const auto& clip : c.animations) {
    const auto& r = clip.extras["ringside"]["retargeted"];
    const std::string act = clip.extras["ringside"]["action"];
    EXPECT_EQ(r["from"], act == "fall" ? "b" : "a") << clip.name;  // from the first who captured it
    EXPECT_TRUE(r["metrics"].contains("gloveError"));
  }
  // b's own guard_01 is not borrowed onto b; a's guard_01 borrowed onto c keeps its name.
  EXPECT_FALSE(b.animations[0].extras["ringside"].contains("retargeted"));
  EXPECT_EQ(c.animations.size(), 4u);
}

TEST(Borrow, ANameTakenIsSuffixedAndAMissingTakeIsAnError) {
  Take a = humanoid(Shape{}), b = humanoid(Shape{});
  a.animations = {acting(a, "x_01", "jab")};
  b.animations = {acting(b, "x_01", "guard")};
  std::vector<PerformerClips> p{{"a", &a}, {"b", &b}};
  ASSERT_TRUE(borrow_missing_actions(p, {}).ok());
  ASSERT_EQ(b.animations.size(), 2u);
  EXPECT_EQ(b.animations[1].name, "x_01_from_a");
  EXPECT_EQ(a.animations[1].name, "x_01_from_b");
  std::vector<PerformerClips> broken{{"a", &a}, {"nobody", nullptr}};
  auto st = borrow_missing_actions(broken, {});
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.error().format().find("'nobody' has no take"), std::string::npos);
}

// Between opposite stances the lent clip is mirrored first: a southpaw's step to his left is an
// orthodox boxer's step to his right, its events on the partner joints.
TEST(Borrow, OppositeStancesLendTheMirroredClip) {
  Take a = humanoid(Shape{}), b = humanoid(Shape{});
  Animation step = acting(a, "step_left_01", "step_left");
  step.extras["ringside"]["events"] = nlohmann::json::array({{{"type", "contact"}, {"time", 0.5}, {"joint", "LeftToes"}}});
  a.animations = {step};
  b.animations = {acting(b, "guard_01", "guard")};
  Take a_same = a, b_same = b;
  std::vector<PerformerClips> same{{"a", &a_same, true}, {"b", &b_same, true}};
  ASSERT_TRUE(borrow_missing_actions(same, {}).ok());
  EXPECT_EQ(count_action(b_same, "step_left"), 1);  // same stance: lent as it is
  EXPECT_FALSE(b_same.animations[1].extras["ringside"]["retargeted"]["mirrored"].get<bool>());
  std::vector<PerformerClips> opposite{{"a", &a, false}, {"b", &b, true}};
  ASSERT_TRUE(borrow_missing_actions(opposite, {}).ok());
  // a's step to his left, from the other stance, is b's step to his right.
  EXPECT_EQ(count_action(b, "step_left"), 0);
  ASSERT_EQ(count_action(b, "step_right"), 1);
  const auto& lent = b.animations[1];
  EXPECT_TRUE(lent.extras["ringside"]["retargeted"]["mirrored"].get<bool>());
  EXPECT_EQ(lent.extras["ringside"]["events"][0]["joint"], "RightToes");
  EXPECT_EQ(count_action(a, "guard"), 1);  // and b's guard is a's, mirrored
  // The mirrored motion: the source's left hip drives the target's right one.
  const int src_left = a.find_node("LeftUpLeg"), dst_right = b.find_node("RightUpLeg");
  const Track* in = a.animations[0].find(src_left, TrackPath::Rotation);
  const Track* out = lent.find(dst_right, TrackPath::Rotation);
  ASSERT_TRUE(in && out);
  const auto qi = to_dquat({in->values[40], in->values[41], in->values[42], in->values[43]});
  const auto qo = to_dquat({out->values[40], out->values[41], out->values[42], out->values[43]});
  EXPECT_NEAR(qo.x, qi.x, 1e-3);
  EXPECT_NEAR(qo.y, -qi.y, 1e-3);
  EXPECT_NEAR(qo.z, -qi.z, 1e-3);
}
