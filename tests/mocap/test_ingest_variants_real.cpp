// BVH variants other studios' exporters write, made by the test from the real take: the same motion
// (a) under a static `Root` with six channels on every joint (the hips' positions carry the travel),
// (b) with a rest pose whose bones all lie along +X and rotations that stand the figure up.
// Each is ingested by the pipeline, read back by tinygltf and posed by the test's own matrices, and
// every joint and bone tip must be where the raw BVH numbers of the original put it, within 0.1 mm.
#include <gtest/gtest.h>

#include <cstdlib>

#include <cmath>
#include <fstream>
#include <map>

#include "../support/gltf_reference.hpp"
#include "../support/reference_bvh.hpp"
#include "ringside/assets/bout_asset.hpp"
#include "ringside/mocap/bvh.hpp"
#include "ringside/infra/file_io.hpp"
#include "ringside/mocap/ingest.hpp"
#include "ringside/pack/pack.hpp"
#include "ringside/motion/segment.hpp"
#include "ringside/mocap/take_gltf.hpp"
#include "test_support.hpp"

using namespace ringside;
using namespace ringside::pipeline;

namespace {

const double kCm = 0.01;  // Boxing_Toes.bvh is in centimetres

std::vector<int> kids_of(const ref::Bvh& b, int i) {
  std::vector<int> out;
  for (size_t k = 0; k < b.joints.size(); ++k)
    if (b.joints[k].parent == i) out.push_back(static_cast<int>(k));
  return out;
}

std::string rotation_order(const ref::Joint& j) {
  std::string order;
  for (const auto& c : j.channels)
    if (c.find("rotation") != std::string::npos) order += c[0];
  return order;
}

// Re-expresses every frame of `src` through per-joint channel lists: `positions` (file position
// values per joint, or empty for none) and local rotations (matrices), in the order of `out.joints`.
void write_frames(ref::Bvh& out, const std::vector<std::vector<ref::V3>>& positions,
                  const std::vector<std::vector<ref::M3>>& rotations) {
  out.channels = 0;
  for (auto& j : out.joints) {
    j.first = out.channels;
    out.channels += static_cast<int>(j.channels.size());
  }
  out.motion.assign(out.frames, std::vector<double>(out.channels, 0.0));
  for (size_t i = 0; i < out.joints.size(); ++i) {
    const auto& j = out.joints[i];
    if (j.end_site || j.channels.empty()) continue;
    const std::string order = rotation_order(j);
    for (int f = 0; f < out.frames; ++f) {
      ref::V3 e{0, 0, 0};
      if (!order.empty()) e = ref::to_euler(rotations[i][f], order);
      int r = 0;
      for (size_t k = 0; k < j.channels.size(); ++k) {
        const std::string& c = j.channels[k];
        const int axis = c[0] - 'X';
        out.motion[f][j.first + k] = c.find("position") != std::string::npos ? positions[i][f][axis] : e[r++];
      }
    }
  }
}

// (a) A static Root (at the origin, `root_channels` channels of zeros) above the take's root; every
// joint gets six channels, the non-root joints' positions repeating their OFFSETs.
ref::Bvh reroot(const ref::Bvh& src, int root_channels) {
  ref::Bvh out;
  out.frames = src.frames;
  out.frame_time = src.frame_time;
  ref::Joint root;
  root.name = "Root";
  if (root_channels == 6) root.channels = {"Xposition", "Yposition", "Zposition", "Zrotation", "Xrotation", "Yrotation"};
  out.joints.push_back(root);
  for (auto j : src.joints) {
    j.parent += 1;
    if (!j.end_site && j.channels.size() == 3) {
      std::vector<std::string> six = {"Xposition", "Yposition", "Zposition"};
      six.insert(six.end(), j.channels.begin(), j.channels.end());
      j.channels = six;
    }
    out.joints.push_back(j);
  }
  std::vector<std::vector<ref::V3>> pos(out.joints.size(), std::vector<ref::V3>(src.frames, ref::V3{0, 0, 0}));
  std::vector<std::vector<ref::M3>> rot(out.joints.size(), std::vector<ref::M3>(src.frames, ref::identity()));
  for (size_t i = 0; i < src.joints.size(); ++i) {
    if (src.joints[i].end_site) continue;
    for (int f = 0; f < src.frames; ++f) {
      pos[i + 1][f] = ref::local_translation(src, src.joints[i], f);
      rot[i + 1][f] = ref::local_rotation(src, src.joints[i], f);
    }
  }
  write_frames(out, pos, rot);
  return out;
}

// The rotation taking +X to the unit vector d (shortest arc).
ref::M3 x_to(const ref::V3& d) {
  const ref::V3 x{1, 0, 0};
  const ref::V3 axis{0, -d[2], d[1]};  // x cross d
  const double s = std::sqrt(axis[1] * axis[1] + axis[2] * axis[2]), c = d[0];
  if (s < 1e-12) return c > 0 ? ref::identity() : ref::axis_rotation('Z', 180);
  const double angle = std::atan2(s, c);
  const ref::V3 u{0, axis[1] / s, axis[2] / s};
  // Rodrigues.
  ref::M3 k{{{0, -u[2], u[1]}, {u[2], 0, -u[0]}, {-u[1], u[0], 0}}};
  ref::M3 r = ref::identity();
  const ref::M3 k2 = ref::mul(k, k);
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) r[a][b] += std::sin(angle) * k[a][b] + (1 - std::cos(angle)) * k2[a][b];
  (void)x;
  return r;
}

// (b) Every OFFSET along +X with the bone's length. A joint with one child turns +X onto that child's
// true direction (A), so its rotation becomes A_parent^T * R * A; a branching joint keeps A = I and its
// children carry their true offsets in position channels. The rest pose is a line along X.
ref::Bvh along_x(const ref::Bvh& src) {
  ref::Bvh out = src;
  const size_t n = src.joints.size();
  std::vector<ref::M3> a(n, ref::identity());
  std::vector<bool> channel_offset(n, false);
  for (size_t i = 0; i < n; ++i) {
    if (src.joints[i].end_site) continue;
    const auto kids = kids_of(src, static_cast<int>(i));
    if (kids.size() == 1) {
      const auto& o = src.joints[kids[0]].offset;
      const double len = std::sqrt(o[0] * o[0] + o[1] * o[1] + o[2] * o[2]);
      if (len > 0) a[i] = x_to({o[0] / len, o[1] / len, o[2] / len});
    } else {
      for (int k : kids) channel_offset[k] = !src.joints[k].end_site;
    }
  }
  for (size_t i = 0; i < n; ++i) {
    const auto& o = src.joints[i].offset;
    out.joints[i].offset = {std::sqrt(o[0] * o[0] + o[1] * o[1] + o[2] * o[2]), 0, 0};
    if (channel_offset[i] && src.joints[i].channels.size() == 3) {
      std::vector<std::string> six = {"Xposition", "Yposition", "Zposition"};
      six.insert(six.end(), src.joints[i].channels.begin(), src.joints[i].channels.end());
      out.joints[i].channels = six;
    }
  }
  std::vector<std::vector<ref::V3>> pos(n, std::vector<ref::V3>(src.frames, ref::V3{0, 0, 0}));
  std::vector<std::vector<ref::M3>> rot(n, std::vector<ref::M3>(src.frames, ref::identity()));
  for (size_t i = 0; i < n; ++i) {
    const auto& j = src.joints[i];
    if (j.end_site) continue;
    const ref::M3 ap = j.parent < 0 ? ref::identity() : a[j.parent];
    for (int f = 0; f < src.frames; ++f) {
      // The root's positions are absolute; a branching parent has A = I, so the true offset as is.
      pos[i][f] = j.parent < 0 ? ref::local_translation(src, j, f) : ref::mul(ref::transpose(ap), j.offset);
      rot[i][f] = ref::mul(ref::mul(ref::transpose(ap), ref::local_rotation(src, j, f)), a[i]);
    }
  }
  write_frames(out, pos, rot);
  return out;
}

struct Ingested {
  Take take;
  IngestReport report;
  std::string glb;
};

Ingested ingest_text(const std::string& text, const std::string& name) {
  const std::string bvh_path = test_out(name + ".bvh");
  std::ofstream(bvh_path) << text;
  auto bvh = parse_bvh(text, bvh_path);
  EXPECT_TRUE(bvh.ok()) << bvh.error().format();
  Ingested out;
  auto take = ingest_bvh(bvh.value(), {}, &out.report);
  EXPECT_TRUE(take.ok()) << take.error().format();
  out.take = std::move(take).value();
  out.glb = test_out(name + ".glb");
  EXPECT_TRUE(write_take_glb(out.take, out.glb).ok());
  return out;
}

// Largest distance (metres) between the glb's nodes and the original's joints and bone tips, over
// every frame, matched by name ("<joint>_End" for a tip).
double worst_distance(const ref::Bvh& original, const std::string& glb_path) {
  ref::GltfPoser glb(glb_path);
  EXPECT_EQ(glb.key_count(), original.frames);
  std::map<std::string, int> node;
  for (int i = 0; i < glb.node_count(); ++i) node[glb.node_name(i)] = i;
  std::vector<int> match(original.joints.size(), -1);
  for (size_t i = 0; i < original.joints.size(); ++i) {
    const auto& j = original.joints[i];
    const std::string name = j.end_site ? original.joints[j.parent].name + "_End" : j.name;
    auto it = node.find(name);
    EXPECT_NE(it, node.end()) << name;
    if (it != node.end()) match[i] = it->second;
  }
  double worst = 0;
  for (int f = 0; f < original.frames; ++f) {
    const auto want = ref::world_positions(original, f);
    const auto got = glb.world_at_key(f);
    for (size_t i = 0; i < want.size(); ++i) {
      if (match[i] < 0) continue;
      double d2 = 0;
      for (int k = 0; k < 3; ++k) d2 += std::pow(got[match[i]][k] - want[i][k] * kCm, 2);
      worst = std::max(worst, std::sqrt(d2));
    }
  }
  return worst;
}

class IngestVariants : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const std::string path = take_path("Boxing_Toes.bvh");
    ASSERT_TRUE(std::filesystem::exists(path)) << path << " is missing: run scripts/setup";
    original_ = new ref::Bvh(ref::load(path));
  }
  static void TearDownTestSuite() { delete original_; }
  static ref::Bvh* original_;
};
ref::Bvh* IngestVariants::original_ = nullptr;

TEST_F(IngestVariants, StaticRootAboveTheHipsKeepsTheTravelOnTheHips) {
  for (int root_channels : {0, 6}) {
    SCOPED_TRACE("Root with " + std::to_string(root_channels) + " channels");
    const ref::Bvh variant = reroot(*original_, root_channels);
    Ingested in = ingest_text(ref::write(variant), "rerooted_" + std::to_string(root_channels));
    const IngestReport& rep = in.report;
    EXPECT_EQ(rep.unit_name, "cm");
    EXPECT_EQ(rep.up, Axis::PosY);
    EXPECT_EQ(rep.facing_quarter_turns, 0);
    ASSERT_EQ(in.take.nodes[0].name, "Root");
    EXPECT_EQ(in.take.nodes[in.take.root()].name, "Hips") << rep.motion_root_evidence;
    EXPECT_NE(rep.motion_root_evidence.find("'Root' is static"), std::string::npos) << rep.motion_root_evidence;
    // Positions that only repeat OFFSETs are not kept; nothing else is dropped.
    EXPECT_TRUE(rep.kept_translations.empty());
    const Track* travel = in.take.animations[0].find(in.take.root(), TrackPath::Translation);
    ASSERT_NE(travel, nullptr);
    EXPECT_EQ(in.take.animations[0].find(0, TrackPath::Translation), nullptr);

    EXPECT_LT(worst_distance(*original_, in.glb), 1e-4);

    // The motion root survives the file and drives segment's root motion: a clip's travel and turn
    // are the original's.
    auto back = read_take_gltf(in.glb);
    ASSERT_TRUE(back.ok()) << back.error().format();
    EXPECT_EQ(back->nodes[back->root()].name, "Hips");
    auto plain_bvh = parse_bvh(ref::write(*original_), "original");
    ASSERT_TRUE(plain_bvh.ok());
    auto plain = ingest_bvh(plain_bvh.value(), {});
    ASSERT_TRUE(plain.ok());
    auto a = cut_clip(plain.value(), plain->animations[0], 2.68, 3.17, "step");
    auto b = cut_clip(back.value(), back->animations[0], 2.68, 3.17, "step");
    ASSERT_TRUE(a.ok() && b.ok());
    const RootMotion ma = root_motion(plain.value(), a.value()), mb = root_motion(back.value(), b.value());
    EXPECT_GT(std::hypot(ma.dx, ma.dz), 0.05);
    EXPECT_NEAR(mb.dx, ma.dx, 1e-5);
    EXPECT_NEAR(mb.dz, ma.dz, 1e-5);
    EXPECT_NEAR(mb.turn, ma.turn, 1e-3);
  }
}

TEST_F(IngestVariants, StretchyJointKeepsItsTranslationAndIsReported) {
  ref::Bvh variant = reroot(*original_, 0);
  // Make the chest's position channels breathe by up to 2 cm.
  int chest = -1;
  for (size_t i = 0; i < variant.joints.size(); ++i)
    if (variant.joints[i].name == "Chest") chest = static_cast<int>(i);
  ASSERT_GE(chest, 0);
  const int y = variant.joints[chest].first + 1;
  for (int f = 0; f < variant.frames; ++f) variant.motion[f][y] += 2.0 * std::sin(f * 0.05);
  Ingested in = ingest_text(ref::write(variant), "stretchy");
  ASSERT_EQ(in.report.kept_translations.size(), 1u);
  EXPECT_EQ(in.report.kept_translations[0].joint, "Chest");
  EXPECT_NEAR(in.report.kept_translations[0].range_m, 0.02, 0.001);  // from the first frame (sin 0 = 0)
  bool warned = false;
  for (const auto& w : in.report.warnings) warned = warned || w.message.find("'Chest' has position channels that move") != std::string::npos;
  EXPECT_TRUE(warned);
  const int node = in.take.find_node("Chest");
  const Track* t = in.take.animations[0].find(node, TrackPath::Translation);
  ASSERT_NE(t, nullptr);
  // The kept track is the channel's values in metres (Y up, no turn): offset y + the added wave.
  const double offset_y = variant.joints[chest].offset[1];
  EXPECT_NEAR(t->values[100 * 3 + 1], (offset_y + 2.0 * std::sin(100 * 0.05)) * kCm, 1e-6);
}

TEST_F(IngestVariants, RestPoseAlongOneAxisIsMeasuredFromPosedFrames) {
  const ref::Bvh variant = along_x(*original_);
  // The variant's rest pose really is a line: the rest pose would give no human height.
  Ingested in = ingest_text(ref::write(variant), "along_x");
  const IngestReport& rep = in.report;
  EXPECT_EQ(rep.height_source, "posed frames");
  EXPECT_NE(rep.rest_pose_problem.find("along one line"), std::string::npos) << rep.rest_pose_problem;
  EXPECT_NE(rep.units_evidence.find("posed figure"), std::string::npos) << rep.units_evidence;
  EXPECT_EQ(rep.unit_name, "cm");
  EXPECT_EQ(rep.up, Axis::PosY);
  EXPECT_EQ(rep.facing_quarter_turns, 0) << rep.facing_evidence;
  EXPECT_NE(rep.facing_evidence.find("posed frames"), std::string::npos);
  EXPECT_GT(rep.standing_height_m, 1.2);
  EXPECT_LT(worst_distance(*original_, in.glb), 1e-4);
}

TEST_F(IngestVariants, RestPoseOfZeroOffsetsIsMeasuredFromPosedFrames) {
  // Zero OFFSETs everywhere, the figure formed by six channels on every joint.
  ref::Bvh variant = reroot(*original_, 0);
  variant.joints.erase(variant.joints.begin());
  for (auto& j : variant.joints) j.parent -= 1;
  std::vector<std::vector<ref::V3>> pos(variant.joints.size(), std::vector<ref::V3>(variant.frames));
  std::vector<std::vector<ref::M3>> rot(variant.joints.size(), std::vector<ref::M3>(variant.frames, ref::identity()));
  for (size_t i = 0; i < variant.joints.size(); ++i) {
    if (variant.joints[i].end_site) continue;
    for (int f = 0; f < variant.frames; ++f) {
      pos[i][f] = ref::local_translation(*original_, original_->joints[i], f);
      rot[i][f] = ref::local_rotation(*original_, original_->joints[i], f);
    }
  }
  for (auto& j : variant.joints)
    if (!j.end_site) j.offset = {0, 0, 0};
  write_frames(variant, pos, rot);
  Ingested in = ingest_text(ref::write(variant), "zero_offsets");
  EXPECT_EQ(in.report.height_source, "posed frames");
  EXPECT_NE(in.report.rest_pose_problem.find("OFFSET is zero"), std::string::npos) << in.report.rest_pose_problem;
  EXPECT_EQ(in.report.unit_name, "cm");
  EXPECT_EQ(in.report.facing_quarter_turns, 0) << in.report.facing_evidence;
  EXPECT_LT(worst_distance(*original_, in.glb), 1e-4);
}

TEST_F(IngestVariants, StaticRootTakePacksIntoABoutThatPlaysLikeTheOriginal) {
  // The re-rooted take, listed in a manifest of its own under the default repertoire's clips.
  const std::string dir = test_out("rerooted_bout");
  std::filesystem::create_directories(dir);
  const std::string bvh_path = dir + "/boxing_toes_rerooted.bvh";
  const std::string text = ref::write(reroot(*original_, 0));
  std::ofstream(bvh_path) << text;
  std::string manifest = read_file(source_path("assets_raw/takes.xml")).value();
  std::string repertoire = read_file(source_path("annotations/repertoire.xml")).value();
  const auto replace = [](std::string& s, const std::string& from, const std::string& to) {
    const size_t at = s.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    s.replace(at, from.size(), to);
  };
  replace(manifest, take_path("Boxing_Toes.bvh"), std::filesystem::absolute(bvh_path).string());
  replace(manifest, "ad81c1e3bb2349cb8ea5ac5d753b8a199fce9182bf9015bcc45c2f0414bc99af", sha256_hex(text));
  replace(manifest, "bytes=\"2655671\"", "bytes=\"" + std::to_string(text.size()) + "\"");
  replace(repertoire, "manifest=\"../assets_raw/takes.xml\"", "manifest=\"takes.xml\"");
  // Boxing_Toes' clips only: the comparison is of his performer, and a one-performer pack is a
  // fraction of the two-performer one under the sanitizers.
  for (size_t at = repertoire.find("  <clip id="); at != std::string::npos; at = repertoire.find("  <clip id=", at)) {
    const size_t end = repertoire.find("</clip>\n", at);
    ASSERT_NE(end, std::string::npos);
    const size_t tag_end = repertoire.find('>', at);
    if (repertoire.substr(at, tag_end - at).find("take=\"cmu_13_") != std::string::npos)
      repertoire.erase(at, end + 8 - at);
    else
      at = end;
  }
  // The committed CMU takes by absolute path from the copy (their folder allowed as a take root).
  const std::string cmu = source_path("assets_raw/cmu/");
  for (const std::string attr : {"path=\"cmu/", "skeleton=\"cmu/"})
    for (size_t at = manifest.find(attr); at != std::string::npos; at = manifest.find(attr, at + 1))
      manifest.replace(at, attr.size(), attr.substr(0, attr.size() - 4) + cmu);
  ::setenv("RINGSIDE_TAKE_ROOTS", cmu.c_str(), 1);
  std::ofstream(dir + "/takes.xml") << manifest;
  std::ofstream(dir + "/repertoire.xml") << repertoire;
  PackOptions o;
  o.repertoire = dir + "/repertoire.xml";
  auto bytes = pack_bout(o);
  ::unsetenv("RINGSIDE_TAKE_ROOTS");
  ASSERT_TRUE(bytes.ok()) << bytes.error().format();
  auto variant = assets::load_bout_memory({reinterpret_cast<const char*>(bytes->data()), bytes->size()}, "rerooted");
  ASSERT_TRUE(variant.ok()) << variant.error().format();
  // The default bout, packed from the original take by cli.pack_draco.
  auto original = assets::load_bout(RINGSIDE_TEST_OUT "/cli/bout.glb");
  ASSERT_TRUE(original.ok()) << original.error().format();
  const auto& vs = *variant->performers[0].animation;
  EXPECT_EQ(vs.skeleton.names[0], "Root");
  EXPECT_EQ(vs.skeleton.names[vs.root], "Hips");

  // The same actions played by both: every body part and the placement agree within the two
  // simplifications' budgets (0.25 mm each).
  auto a = assets::make_actor(original.value().performers[0]).value(), b = assets::make_actor(variant.value().performers[0]).value();
  double worst = 0, travel = 0;
  using vocabulary::ActionId;
  const ActionId actions[] = {ActionId::StepForward, ActionId::Jab, ActionId::StepBack, ActionId::StepLeft,
                              ActionId::Cross, ActionId::TurnRightSmall, ActionId::StepForward};
  for (const ActionId action : actions) {
    const auto ra = a.perform(action, anim::QueueMode::Replace), rb = b.perform(action, anim::QueueMode::Replace);
    ASSERT_TRUE(ra.ok() && rb.ok()) << vocabulary::action_name(action);
    ASSERT_EQ(ra.value(), rb.value()) << vocabulary::action_name(action);
    for (int k = 0; k < 40; ++k) {
      a.step(1 / 60.0f);
      b.step(1 / 60.0f);
      const auto pa = a.body_parts(), pb = b.body_parts();
      for (int p = 0; p < anim::kBodyPartCount; ++p)
        worst = std::max(worst, static_cast<double>(length(pa[p].translation - pb[p].translation)));
      const auto la = a.placement(), lb = b.placement();
      worst = std::max(worst, static_cast<double>(std::hypot(la.x - lb.x, la.z - lb.z)));
      travel = std::max(travel, static_cast<double>(std::hypot(la.x, la.z)));
    }
  }
  std::printf("static-root bout vs the original: largest body-part / placement gap %.3f mm over %.2f m of travel\n", worst * 1000, travel);
  EXPECT_GT(travel, 0.1) << "the actions should carry the boxer around";
  EXPECT_LT(worst, 0.0006) << worst * 1000 << " mm";
}

}  // namespace
