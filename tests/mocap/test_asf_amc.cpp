// ASF/AMC on small hand-written files: what is read, every refusal with its line and column, format
// detection, and the take against a forward kinematics written here from the Acclaim conventions
// with plain 3x3 matrices (a second computation path: ingest goes through quaternions and Euler
// channels).
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>

#include "ringside/mocap/asf_amc.hpp"
#include "ringside/mocap/ingest.hpp"
#include "ringside/mocap/pose.hpp"
#include "ringside/mocap/take_files.hpp"
#include "acclaim_reference.hpp"

using namespace ringside;
using namespace ringside::pipeline;

namespace {

// A little figure: root, a spine bone, and a two-bone left leg with a tilted axis; CRLF line ends;
// the bonedata out of hierarchy order (the leg's lower bone first).
std::string asf(const std::string& units = "  mass 1.0\r\n  length 0.5\r\n  angle deg\r\n") {
  return "# written by hand\r\n:version 1.10\r\n:name TEST\r\n:units\r\n" + units +
         ":documentation\r\n  free text : with a colon\r\n"
         ":root\r\n   order TX TY TZ RX RY RZ\r\n   axis XYZ\r\n   position 0 0 0\r\n   orientation 0 0 0\r\n"
         ":bonedata\r\n"
         "  begin\r\n     id 3\r\n     name lshin\r\n     direction 0 -1 0\r\n     length 8\r\n"
         "     axis 10 -20 30 XYZ\r\n    dof rx\r\n    limits (-10.0 170.0)\r\n  end\r\n"
         "  begin\r\n     id 1\r\n     name spine\r\n     direction 0 1 0\r\n     length 6\r\n"
         "     axis 0 0 0 XYZ\r\n    dof rz ry rx\r\n    limits (-10 10)\r\n           (-10 10)\r\n           (-10 10)\r\n  end\r\n"
         "  begin\r\n     id 2\r\n     name lthigh\r\n     direction 0.6 -0.8 0\r\n     length 9\r\n"
         "     axis 0 0 20 XYZ\r\n    dof rx ry rz\r\n  end\r\n"
         ":hierarchy\r\n  begin\r\n    root spine lthigh\r\n    lthigh lshin\r\n  end\r\n";
}

std::string amc() {
  return "#!OML:ASF test.asf\r\n:FULLY-SPECIFIED\r\n:DEGREES\r\n"
         "1\r\nroot 1 15 2 10 20 30\r\nspine 5 -3 2\r\nlthigh -20 10 5\r\nlshin 40\r\n"
         "2\r\nroot 1.5 15.2 2.5 -15 35 80\r\nlshin 60\r\nlthigh -30 -10 15\r\nspine 9 -8 7\r\n";
}

void expect_asf_error(const std::string& text, int line, int col, const std::string& needle) {
  auto r = parse_asf(text, "t.asf");
  ASSERT_FALSE(r.ok()) << needle;
  EXPECT_EQ(r.error().kind, ErrorKind::BadInput);
  EXPECT_NE(r.error().where.message.find(needle), std::string::npos) << r.error().format();
  EXPECT_EQ(r.error().where.line, line) << r.error().format();
  if (col > 0) {
    EXPECT_EQ(r.error().where.column, col) << r.error().format();
  }
}

void expect_amc_error(const std::string& text, int line, int col, const std::string& needle) {
  auto s = parse_asf(asf(), "t.asf");
  ASSERT_TRUE(s.ok()) << s.error().format();
  auto r = parse_amc(text, "t.amc", s.value());
  ASSERT_FALSE(r.ok()) << needle;
  EXPECT_EQ(r.error().kind, ErrorKind::BadInput);
  EXPECT_NE(r.error().where.message.find(needle), std::string::npos) << r.error().format();
  EXPECT_EQ(r.error().where.line, line) << r.error().format();
  if (col > 0) {
    EXPECT_EQ(r.error().where.column, col) << r.error().format();
  }
  EXPECT_EQ(r.error().where.path, "t.amc");
}

std::string replace(std::string s, const std::string& from, const std::string& to) {
  auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) s.replace(at, from.size(), to);
  return s;
}

}  // namespace

TEST(AsfReader, ReadsUnitsRootBonesAndHierarchyInParentOrder) {
  auto s = parse_asf(asf(), "t.asf");
  ASSERT_TRUE(s.ok()) << s.error().format();
  EXPECT_DOUBLE_EQ(s->length, 0.5);
  EXPECT_DOUBLE_EQ(s->metres_per_unit(), 0.0254 / 0.5);
  EXPECT_TRUE(s->degrees);
  EXPECT_EQ(s->name, "TEST");
  ASSERT_EQ(s->root_order.size(), 6u);
  EXPECT_EQ(s->root_order[0], AsfDof::Tx);
  EXPECT_EQ(s->root_order[5], AsfDof::Rz);
  ASSERT_EQ(s->bones.size(), 3u);
  // Depth first from the root, in the hierarchy's order: spine, lthigh, lshin.
  EXPECT_EQ(s->bones[0].name, "spine");
  EXPECT_EQ(s->bones[1].name, "lthigh");
  EXPECT_EQ(s->bones[2].name, "lshin");
  EXPECT_EQ(s->bones[0].parent, -1);
  EXPECT_EQ(s->bones[2].parent, 1);
  EXPECT_EQ(s->bones[2].line, 16);
  EXPECT_DOUBLE_EQ(s->bones[1].direction[0], 0.6);
  EXPECT_DOUBLE_EQ(s->bones[2].axis[1], -20);
  ASSERT_EQ(s->bones[0].dofs.size(), 3u);
  EXPECT_EQ(s->bones[0].dofs[0], AsfDof::Rz);  // the dof line's order
  EXPECT_EQ(s->channel_count(), 6 + 3 + 3 + 1);
  EXPECT_EQ(s->find_bone("lshin"), 2);
  EXPECT_EQ(s->find_bone("nope"), -1);
}

TEST(AsfReader, RadiansAndLengthOne) {
  auto s = parse_asf(asf("  length 1\r\n  angle rad\r\n"), "t.asf");
  ASSERT_TRUE(s.ok()) << s.error().format();
  EXPECT_FALSE(s->degrees);
  EXPECT_DOUBLE_EQ(s->metres_per_unit(), 0.0254);
}

TEST(AsfReader, RefusesBrokenSkeletonsWithLineAndColumn) {
  expect_asf_error(asf("  angle grad\r\n"), 5, 9, "angle unit must be deg or rad");
  expect_asf_error(asf("  length -2\r\n"), 5, 10, "the length unit must be positive");
  expect_asf_error(asf("  volume 3\r\n"), 5, 3, "unknown unit 'volume'");
  expect_asf_error(replace(asf(), "direction 0 -1 0", "direction 0 -2 0"), 16, 1, "direction is not a unit vector");
  expect_asf_error(replace(asf(), "direction 0 -1 0", "direction 0 0 0"), 16, 1, "zero direction but a length");
  expect_asf_error(replace(asf(), "length 8", "length -8"), 20, 13, "bone length is negative");
  expect_asf_error(replace(asf(), "dof rx\r\n", "dof rw\r\n"), 22, 9, "unknown dof 'rw'");
  expect_asf_error(replace(asf(), "dof rx\r\n", "dof rx l\r\n"), 22, 12, "dof l (bone stretch) is not supported");
  expect_asf_error(replace(asf(), "dof rx\r\n", "dof tx\r\n"), 22, 9, "translation dofs below the root");
  expect_asf_error(replace(asf(), "dof rx\r\n", "dof rx rx\r\n"), 22, 12, "dof rx repeated");
  expect_asf_error(replace(asf(), "axis 10 -20 30 XYZ", "axis 10 -20 30 XXZ"), 21, 21, "rotation order of X, Y and Z");
  expect_asf_error(replace(asf(), "axis 10 -20 30 XYZ", "axis 10 -20 XYZ"), 21, 6, "axis: expected 4 values");
  expect_asf_error(replace(asf(), "length 8", "length eight"), 20, 13, "expected a bone length, found 'eight'");
  expect_asf_error(replace(asf(), "length 8", "length 1e999"), 20, 13, "not finite");
  expect_asf_error(replace(asf(), "name spine", "name lshin"), 27, 11, "bone 'lshin' defined twice");
  expect_asf_error(replace(asf(), "name spine", "name root"), 27, 11, "may not be called 'root'");
  expect_asf_error(replace(asf(), "     name spine\r\n", ""), 25, 1, "bone without a name");
  expect_asf_error(replace(asf(), "     length 6\r\n", ""), 25, 1, "has no length");
  expect_asf_error(replace(asf(), "    dof rx\r\n", "    wobble 3\r\n"), 22, 5, "unknown bone field 'wobble'");
  expect_asf_error(replace(asf(), "root spine lthigh", "root spine lthigh knee"), 46, 23, "unknown bone 'knee'");
  expect_asf_error(replace(asf(), "lthigh lshin", "lthigh lshin spine"), 47, 18, "bone 'spine' placed twice");
  expect_asf_error(replace(asf(), "    lthigh lshin\r\n", ""), 16, 1, "'lshin' is not reached from the root");
  expect_asf_error(replace(asf(), "    lthigh lshin\r\n", "    lshin lthigh\r\n    lthigh lshin\r\n"), 47, 11, "placed twice");
  expect_asf_error(replace(asf(), ":root\r\n", ":rooty\r\n"), 10, 1, "unknown section ':rooty'");
  expect_asf_error(replace(asf(), "   order TX TY TZ RX RY RZ", "   order TX TY TZ RX RY RQ"), 11, 25, "unknown root channel 'RQ'");
  expect_asf_error(replace(asf(), "  end\r\n  begin\r\n     id 1", "  begin\r\n     id 1"), 16, 1, "has no 'end'");
  expect_asf_error(asf().substr(0, asf().find(":hierarchy")), 43, 1, "no :hierarchy section");
  expect_asf_error(replace(asf(), "  end\r\n", "  end\r\n  oops\r\n"), 25, 3, "expected 'begin' of a bone");
  expect_asf_error("", 1, 1, "no :root section");
  expect_asf_error(asf() + ":bonedata\r\n", 49, 1, ":bonedata after :hierarchy");
  expect_asf_error(replace(asf(), "id 3", "id 1e300"), 17, 9, "a bone id must be a whole number");
}

// A skeleton whose root has no values: a "root" line would stand in for a missing bone.
TEST(AmcReader, ARootLineIsRefusedWhenTheRootHasNoValues) {
  auto s = parse_asf(replace(asf(), "   order TX TY TZ RX RY RZ\r\n", ""), "t.asf");
  ASSERT_TRUE(s.ok()) << s.error().format();
  auto m = parse_amc("1\nroot\nspine 1 2 3\nlthigh 1 2 3\n", "t.amc", s.value());
  ASSERT_FALSE(m.ok());
  EXPECT_NE(m.error().format().find("t.amc:2:1: error: the root has no values"), std::string::npos) << m.error().format();
}

TEST(AmcReader, ReadsFramesWhateverTheBoneOrder) {
  auto s = parse_asf(asf(), "t.asf");
  ASSERT_TRUE(s.ok());
  auto m = parse_amc(amc(), "t.amc", s.value());
  ASSERT_TRUE(m.ok()) << m.error().format();
  EXPECT_EQ(m->frame_count, 2);
  EXPECT_EQ(m->first_frame_number, 1);
  EXPECT_EQ(m->first_frame_line, 4);
  ASSERT_EQ(m->channel_count, 13);
  // Layout: root (6), spine (rz ry rx), lthigh (rx ry rz), lshin (rx).
  const float* f1 = m->frame(1);
  EXPECT_FLOAT_EQ(f1[1], 15.2f);
  EXPECT_FLOAT_EQ(f1[5], 80.0f);
  EXPECT_FLOAT_EQ(f1[6], 9.0f);   // spine rz, though spine came last
  EXPECT_FLOAT_EQ(f1[9], -30.0f);
  EXPECT_FLOAT_EQ(f1[12], 60.0f);
}

TEST(AmcReader, RefusesBrokenMotionWithLineAndColumn) {
  const std::string a = amc();
  expect_amc_error(replace(a, "2\r\nroot", "3\r\nroot"), 9, 1, "frame 3 follows frame 1");
  expect_amc_error(replace(a, "lshin 60", "lshank 60"), 11, 1, "unknown bone 'lshank'");
  expect_amc_error(replace(a, "lshin 60", "lshin 60 3"), 11, 10, "'lshin' has 1 dofs, found 2 values");
  expect_amc_error(replace(a, "lshin 60", "lshin"), 11, 1, "'lshin' has 1 dofs, found 0 values");
  expect_amc_error(replace(a, "lshin 60", "lshin sixty"), 11, 7, "expected a value, found 'sixty'");
  expect_amc_error(replace(a, "lshin 60", "lshin nan"), 11, 7, "not finite");
  expect_amc_error(replace(a, "lshin 60", "lshin 1e300"), 11, 7, "value out of range");
  expect_amc_error(replace(a, "lshin 40\r\n", "lshin 40\r\nspine 1 2 3\r\n"), 9, 1, "'spine' given twice in frame 1");
  expect_amc_error(replace(a, "lshin 40\r\n", ""), 4, 1, "frame 1 does not give bone 'lshin'");
  expect_amc_error(replace(a, "lthigh -30 -10 15\r\n", ""), 9, 1, "frame 2 does not give bone 'lthigh'");
  expect_amc_error(replace(a, "1\r\nroot", "root"), 4, 1, "expected a frame number before 'root'");
  expect_amc_error(replace(a, "2\r\nroot", ":DEGREES\r\n2\r\nroot"), 9, 1, "header line ':DEGREES' after the first frame");
  expect_amc_error(replace(a, ":DEGREES", ":GRADIANS"), 3, 1, "unknown AMC header");
  expect_amc_error(":FULLY-SPECIFIED\r\n:DEGREES\r\n", 2, 1, "the motion has no frames");
  expect_amc_error(replace(a, "1\r\nroot", "2147483647\r\nroot"), 4, 1, "frame number out of range");
}

TEST(MocapFormat, ToldApartByContent) {
  EXPECT_EQ(detect_mocap_format(asf()), MocapFormat::Asf);
  EXPECT_EQ(detect_mocap_format(amc()), MocapFormat::Amc);
  EXPECT_EQ(detect_mocap_format("\xEF\xBB\xBF\n  HIERARCHY\nROOT x"), MocapFormat::Bvh);
  EXPECT_EQ(detect_mocap_format("# comment\n1\nroot 0 0 0 0 0 0\n"), MocapFormat::Amc);
  EXPECT_EQ(detect_mocap_format(":bonedata\n"), MocapFormat::Asf);
  EXPECT_EQ(detect_mocap_format("solid cube\n"), MocapFormat::Unknown);
  EXPECT_EQ(detect_mocap_format(""), MocapFormat::Unknown);
}

// The take of the little figure against the Acclaim forward kinematics: a bone's world rotation is
// its parent's times C * M * C^-1, and it ends its length along its direction from where it starts.
namespace {
// Per frame, the logical root values (tx, ty, tz, rx, ry, rz) give the root's world rotation and
// position; the bones' values follow (spine rz ry rx, lthigh rx ry rz, lshin rx).
using RootRotation = M3 (*)(const double* v);
using RootPosition = std::array<double, 3> (*)(const double* v);

void expect_reference(const std::string& asf_text, const std::string& amc_text, RootRotation root_rotation, RootPosition root_position) {
  auto s = parse_asf(asf_text, "t.asf");
  ASSERT_TRUE(s.ok()) << s.error().format();
  auto m = parse_amc(amc_text, "t.amc", s.value());
  ASSERT_TRUE(m.ok()) << m.error().format();
  IngestOptions o;
  o.up = Axis::PosY;
  o.auto_facing = false;
  auto take = ingest_asf_amc(s.value(), m.value(), 50, o);
  ASSERT_TRUE(take.ok()) << take.error().format();
  EXPECT_EQ(take->animations[0].name, "t");
  EXPECT_DOUBLE_EQ(take->frame_rate, 50);
  EXPECT_EQ(take->extras["ringside"]["source"]["format"], "asf/amc");
  const double k = 0.0254 / 0.5;

  struct Bone { const char* name; const char* parent; std::array<double, 3> dir; double len; std::array<double, 3> axis; };
  const Bone bones[] = {{"spine", nullptr, {0, 1, 0}, 6, {0, 0, 0}},
                        {"lthigh", nullptr, {0.6, -0.8, 0}, 9, {0, 0, 20}},
                        {"lshin", "lthigh", {0, -1, 0}, 8, {10, -20, 30}}};
  const double values[2][13] = {{1, 15, 2, 10, 20, 30, 5, -3, 2, -20, 10, 5, 40},
                                {1.5, 15.2, 2.5, -15, 35, 80, 9, -8, 7, -30, -10, 15, 60}};
  std::vector<LocalTransform> local, world;
  for (int f = 0; f < 2; ++f) {
    const double* v = values[f];
    std::map<std::string, M3> W;
    std::map<std::string, std::array<double, 3>> start, end;
    const M3 root = root_rotation(v);
    const std::array<double, 3> root_pos = root_position(v);
    // Each bone's rotations in its dof line's order: spine rz ry rx, lthigh rx ry rz, lshin rx.
    const std::map<std::string, M3> motion{{"spine", applied_in_order({2, 1, 0}, {v[6], v[7], v[8]})},
                                           {"lthigh", applied_in_order({0, 1, 2}, {v[9], v[10], v[11]})},
                                           {"lshin", rot(0, v[12])}};
    for (const auto& b : bones) {
      const M3 parent = b.parent ? W[b.parent] : root;
      const M3 C = xyz(b.axis[0], b.axis[1], b.axis[2]);
      W[b.name] = mul(parent, mul(C, mul(motion.at(b.name), transpose(C))));
      start[b.name] = b.parent ? end[b.parent] : root_pos;
      auto d = apply(W[b.name], {b.dir[0] * b.len, b.dir[1] * b.len, b.dir[2] * b.len});
      for (int i = 0; i < 3; ++i) end[b.name][i] = start[b.name][i] + d[i];
    }
    sample_local_pose(*take, take->animations[0], f / 50.0, local);
    local_to_world(*take, local, world);
    for (const auto& b : bones) {
      const int node = take->find_node(b.name);
      ASSERT_GE(node, 0) << b.name;
      for (int i = 0; i < 3; ++i) EXPECT_NEAR(world[node].translation[i], start[b.name][i] * k, 1e-6) << b.name << " frame " << f;
    }
    // The leaves' tips: the end sites below spine and lshin.
    for (const char* leaf : {"spine", "lshin"}) {
      const auto kids = take->children(take->find_node(leaf));
      ASSERT_EQ(kids.size(), 1u);
      for (int i = 0; i < 3; ++i) EXPECT_NEAR(world[kids[0]].translation[i], end[leaf][i] * k, 1e-6) << leaf << " tip";
    }
  }
}
}  // namespace

TEST(AsfIngest, MatchesAReferenceForwardKinematicsAtEveryJointAndFrame) {
  expect_reference(asf(), amc(), [](const double* v) { return applied_in_order({0, 1, 2}, {v[3], v[4], v[5]}); },
                   [](const double* v) { return std::array<double, 3>{v[0], v[1], v[2]}; });
}

// The root's order line orders its values and its rotations; its preset orientation (in the axis
// line's order) and position offset all its motion: W = O * M, p = position + O * T.
TEST(AsfIngest, TheRootsOrderAndPresetsFollowTheSpecification) {
  std::string a = replace(asf(), "   order TX TY TZ RX RY RZ\r\n   axis XYZ\r\n   position 0 0 0\r\n   orientation 0 0 0\r\n",
                          "   order TZ RZ TX RY TY RX\r\n   axis ZYX\r\n   position 1 2 3\r\n   orientation 10 20 30\r\n");
  std::string m = replace(amc(), "root 1 15 2 10 20 30", "root 2 30 1 20 15 10");
  m = replace(m, "root 1.5 15.2 2.5 -15 35 80", "root 2.5 80 1.5 35 15.2 -15");
  expect_reference(
      a, m,
      [](const double* v) { return mul(applied_in_order({2, 1, 0}, {30, 20, 10}), applied_in_order({2, 1, 0}, {v[5], v[4], v[3]})); },
      [](const double* v) {
        const auto t = apply(applied_in_order({2, 1, 0}, {30, 20, 10}), {v[0], v[1], v[2]});
        return std::array<double, 3>{1 + t[0], 2 + t[1], 3 + t[2]};
      });
}

TEST(AsfIngest, RefusesAMotionReadAgainstAnotherSkeletonAndABadRate) {
  auto s = parse_asf(asf(), "t.asf");
  auto m = parse_amc(amc(), "t.amc", s.value());
  ASSERT_TRUE(m.ok());
  auto other = parse_asf(replace(asf(), "    dof rx\r\n", ""), "u.asf");
  ASSERT_TRUE(other.ok()) << other.error().format();
  auto r = asf_amc_to_bvh(other.value(), m.value(), 120);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().format().find("not read against this skeleton"), std::string::npos);
  for (double rate : {0.0, -1.0, 1e9, std::nan("")}) {
    auto bad = asf_amc_to_bvh(s.value(), m.value(), rate);
    ASSERT_FALSE(bad.ok()) << rate;
    EXPECT_EQ(bad.error().kind, ErrorKind::Usage);
  }
}

TEST(TakeFiles, NamesWhatIsMissing) {
  const std::string dir = ::testing::TempDir();
  auto write = [&](const std::string& name, const std::string& text) {
    std::string p = dir + "/" + name;
    FILE* f = std::fopen(p.c_str(), "wb");
    std::fwrite(text.data(), 1, text.size(), f);
    std::fclose(f);
    return p;
  };
  const auto a = write("t.asf", asf()), m = write("t.amc", amc()), x = write("x.txt", "solid\n");
  auto only = ingest_take_files({a}, {});
  ASSERT_FALSE(only.ok());
  EXPECT_EQ(only.error().kind, ErrorKind::Usage);
  EXPECT_NE(only.error().format().find("needs its AMC motion"), std::string::npos);
  auto motion_only = ingest_take_files({m}, {});
  ASSERT_FALSE(motion_only.ok());
  EXPECT_NE(motion_only.error().format().find("needs its ASF skeleton"), std::string::npos);
  auto two_asf = ingest_take_files({a, a}, {});
  ASSERT_FALSE(two_asf.ok());
  EXPECT_NE(two_asf.error().format().find("are asf and asf"), std::string::npos);
  auto unknown = ingest_take_files({x, a}, {});
  ASSERT_FALSE(unknown.ok());
  EXPECT_NE(unknown.error().format().find("not a BVH, ASF or AMC file"), std::string::npos);
  // Either order, the same take.
  TakeFileOptions o;
  o.ingest.up = Axis::PosY;
  auto t1 = ingest_take_files({a, m}, o), t2 = ingest_take_files({m, a}, o);
  ASSERT_TRUE(t1.ok()) << t1.error().format();
  ASSERT_TRUE(t2.ok());
  EXPECT_EQ(t1->extras, t2->extras);
  EXPECT_EQ(t1->extras["ringside"]["source"]["sha256"].get<std::string>().size(), 64u);
  EXPECT_EQ(t1->extras["ringside"]["source"]["skeleton"], a);
  EXPECT_DOUBLE_EQ(t1->frame_rate, kDefaultAmcRate);
}
