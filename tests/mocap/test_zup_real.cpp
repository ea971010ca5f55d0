// A take turned to Z-up by the test (in memory, written as BVH) ingests with --up z, and with
// --up auto, to the same tracks as the original.
#include <gtest/gtest.h>

#include <cmath>

#include "../support/reference_bvh.hpp"
#include "ringside/mocap/bvh.hpp"
#include "ringside/mocap/ingest.hpp"
#include "ringside/mocap/take_gltf.hpp"
#include "test_support.hpp"

using namespace ringside;
using namespace ringside::pipeline;

namespace {

// Rotates a BVH by `a` (about the origin): offsets and root positions are rotated, and every
// joint's local rotation R becomes a R a^T, re-expressed in the joint's own channel order.
ref::Bvh rotate(const ref::Bvh& in, const ref::M3& a) {
  ref::Bvh out = in;
  const ref::M3 at = ref::transpose(a);
  for (auto& j : out.joints) j.offset = ref::mul(a, j.offset);
  for (int f = 0; f < in.frames; ++f) {
    for (size_t i = 0; i < in.joints.size(); ++i) {
      const auto& j = in.joints[i];
      if (j.end_site) continue;
      std::string order;
      std::vector<int> rot_idx;
      ref::V3 pos = j.offset;
      std::vector<int> pos_idx(3, -1);
      for (size_t k = 0; k < j.channels.size(); ++k) {
        const auto& c = j.channels[k];
        if (c.find("rotation") != std::string::npos) { order += c[0]; rot_idx.push_back(j.first + static_cast<int>(k)); }
        else { pos_idx[c[0] - 'X'] = j.first + static_cast<int>(k); pos[c[0] - 'X'] = in.motion[f][j.first + k]; }
      }
      if (order.size() == 3) {
        ref::M3 r = ref::mul(ref::mul(a, ref::local_rotation(in, j, f)), at);
        ref::V3 e = ref::to_euler(r, order);
        // Check the decomposition before trusting it.
        ref::M3 back = ref::mul(ref::mul(ref::axis_rotation(order[0], e[0]), ref::axis_rotation(order[1], e[1])),
                                ref::axis_rotation(order[2], e[2]));
        for (int x = 0; x < 3; ++x)
          for (int y = 0; y < 3; ++y) EXPECT_NEAR(back[x][y], r[x][y], 1e-9);
        for (int k = 0; k < 3; ++k) out.motion[f][rot_idx[k]] = e[k];
      }
      if (pos_idx[0] >= 0 && pos_idx[1] >= 0 && pos_idx[2] >= 0) {
        ref::V3 p = ref::mul(a, pos);
        for (int k = 0; k < 3; ++k) out.motion[f][pos_idx[k]] = p[k];
      }
    }
  }
  return out;
}

void expect_same_tracks(const Take& a, const Take& b, double tol) {
  ASSERT_EQ(a.nodes.size(), b.nodes.size());
  for (size_t i = 0; i < a.nodes.size(); ++i)
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(a.nodes[i].translation[c], b.nodes[i].translation[c], tol) << a.nodes[i].name;
  const auto& ta = a.animations.at(0).tracks;
  const auto& tb = b.animations.at(0).tracks;
  ASSERT_EQ(ta.size(), tb.size());
  double worst = 0;
  for (size_t t = 0; t < ta.size(); ++t) {
    ASSERT_EQ(ta[t].node, tb[t].node);
    ASSERT_EQ(ta[t].path, tb[t].path);
    ASSERT_EQ(ta[t].values.size(), tb[t].values.size());
    const int nc = components(ta[t].path);
    for (size_t k = 0; k < ta[t].key_count(); ++k) {
      const float* p = &ta[t].values[k * nc];
      const float* q = &tb[t].values[k * nc];
      for (int c = 0; c < nc; ++c) worst = std::max(worst, static_cast<double>(std::abs(p[c] - q[c])));
    }
  }
  std::printf("largest track difference: %.3g\n", worst);
  EXPECT_LT(worst, tol);
}

TEST(ZUp, RotatedTakeIngestsToTheSameTracks) {
  const std::string path = take_path("Boxing_Toes.bvh");
  ref::Bvh rb = ref::load(path);
  // Y-up -> Z-up: +90 deg about X takes +Y to +Z (and +Z, the facing, to -Y).
  ref::Bvh zb = rotate(rb, ref::axis_rotation('X', 90));
  const std::string zpath = test_out("Boxing_Toes_zup.bvh");
  {
    std::FILE* f = std::fopen(zpath.c_str(), "wb");
    ASSERT_NE(f, nullptr);
    std::string text = ref::write(zb);
    std::fwrite(text.data(), 1, text.size(), f);
    std::fclose(f);
  }
  auto original = read_bvh(path);
  auto rotated = read_bvh(zpath);
  ASSERT_TRUE(original.ok() && rotated.ok());
  auto a = ingest_bvh(original.value(), {});
  ASSERT_TRUE(a.ok());

  IngestOptions z;
  z.up = Axis::PosZ;
  auto b = ingest_bvh(rotated.value(), z);
  ASSERT_TRUE(b.ok()) << b.error().format();
  expect_same_tracks(a.value(), b.value(), 1e-5);

  IngestReport rep;
  auto c = ingest_bvh(rotated.value(), {}, &rep);
  ASSERT_TRUE(c.ok()) << c.error().format();
  EXPECT_EQ(rep.up, Axis::PosZ) << rep.up_evidence;
  EXPECT_EQ(rep.unit_name, "cm");
  EXPECT_EQ(rep.facing_quarter_turns, 0);
  expect_same_tracks(a.value(), c.value(), 1e-5);
  ASSERT_TRUE(write_take_glb(c.value(), test_out("Boxing_Toes_zup.glb")).ok());
}

TEST(ZUp, OtherUpAxesAndFacingsComeBackToYUpFacingZ) {
  // The CMU take turned so that +X is up, and separately turned 90 deg about Y (facing +X).
  const std::string path = take_path("01_01.bvh");
  ref::Bvh rb = ref::load(path);
  rb.frames = 300;  // enough for detection; keeps the test fast
  rb.motion.resize(300);
  auto original = parse_bvh(ref::write(rb), "01_01_first300.bvh");
  ASSERT_TRUE(original.ok());
  auto a = ingest_bvh(original.value(), {});
  ASSERT_TRUE(a.ok());
  struct Case { ref::M3 rot; Axis up; int quarter_turns; const char* name; };
  const Case cases[] = {
      {ref::axis_rotation('Z', -90), Axis::PosX, 0, "x-up"},     // +Y -> +X
      {ref::axis_rotation('X', -90), Axis::NegZ, 0, "-z-up"},    // +Y -> -Z
      {ref::axis_rotation('Y', 90), Axis::PosY, 1, "facing +X"},  // +Z -> +X
      {ref::axis_rotation('Y', 180), Axis::PosY, 2, "facing -Z"},
  };
  for (const auto& cs : cases) {
    SCOPED_TRACE(cs.name);
    auto text = ref::write(rotate(rb, cs.rot));
    auto turned = parse_bvh(text, cs.name);
    ASSERT_TRUE(turned.ok());
    IngestReport rep;
    auto b = ingest_bvh(turned.value(), {}, &rep);
    ASSERT_TRUE(b.ok()) << b.error().format();
    EXPECT_EQ(rep.up, cs.up) << rep.up_evidence;
    EXPECT_EQ(rep.facing_quarter_turns, cs.quarter_turns) << rep.facing_evidence;
    expect_same_tracks(a.value(), b.value(), 1e-5);
  }
}

}  // namespace

namespace {

// Re-expresses every joint's rotation in another channel order (and moves the root's position
// channels after its rotations), keeping the motion: a hierarchy that mixes orders.
ref::Bvh reorder(const ref::Bvh& in, const std::vector<std::string>& orders) {
  ref::Bvh out = in;
  int joint = 0, channel = 0;
  for (auto& j : out.joints) {
    if (j.end_site) continue;
    const std::string order = orders[joint++ % orders.size()];
    std::vector<std::string> ch;
    for (char a : order) ch.push_back(std::string(1, a) + "rotation");
    if (j.parent < 0) for (const char* p : {"Xposition", "Yposition", "Zposition"}) ch.push_back(p);
    j.channels = ch;
    j.first = channel;
    channel += static_cast<int>(ch.size());
  }
  out.channels = channel;
  for (int f = 0; f < in.frames; ++f) {
    std::vector<double> row(channel);
    size_t jo = 0;
    for (size_t i = 0; i < in.joints.size(); ++i) {
      const auto& src = in.joints[i];
      if (src.end_site) continue;
      const auto& dst = out.joints[i];
      const std::string order = orders[jo++ % orders.size()];
      ref::V3 e = ref::to_euler(ref::local_rotation(in, src, f), order);
      for (int k = 0; k < 3; ++k) row[dst.first + k] = e[k];
      if (src.parent < 0) {
        ref::V3 p = ref::local_translation(in, src, f);
        for (int k = 0; k < 3; ++k) row[dst.first + 3 + k] = p[k];
      }
    }
    out.motion[f] = row;
  }
  return out;
}

}  // namespace

TEST(ChannelOrders, MixedOrdersWithinOneHierarchyIngestToTheSameTracks) {
  const std::string path = take_path("Boxing_Toes.bvh");
  ref::Bvh rb = ref::load(path);
  ref::Bvh mixed = reorder(rb, {"XYZ", "YZX", "ZXY", "XZY", "YXZ", "ZYX"});
  auto original = read_bvh(path);
  auto remixed = parse_bvh(ref::write(mixed), "mixed.bvh");
  ASSERT_TRUE(original.ok() && remixed.ok()) << (remixed.ok() ? "" : remixed.error().format());
  EXPECT_EQ(remixed->joints[1].rotation_order()[0], BvhChannel::Yrotation);  // really mixed
  EXPECT_EQ(remixed->joints[0].channels.back(), BvhChannel::Zposition);      // positions last
  auto a = ingest_bvh(original.value(), {});
  auto b = ingest_bvh(remixed.value(), {});
  ASSERT_TRUE(a.ok() && b.ok());
  expect_same_tracks(a.value(), b.value(), 1e-5);
}
