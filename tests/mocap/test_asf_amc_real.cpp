// CMU's ASF/AMC takes against references: (1) subject 13's two boxing trials against a forward
// kinematics computed here from the files' own numbers (read with a parser of this test's own),
// within 0.1 mm at every joint and frame; (2) the same motion through BVH and through ASF/AMC:
// 01_01.bvh is written out here as an ASF skeleton (with tilted bone axes, shuffled dof orders and
// bonedata out of order) and an AMC motion, and both takes agree within 0.1 mm.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "acclaim_reference.hpp"
#include "ringside/mocap/bvh.hpp"
#include "ringside/mocap/ingest.hpp"
#include "ringside/mocap/pose.hpp"
#include "ringside/mocap/take_files.hpp"
#include "test_support.hpp"

using namespace ringside;
using namespace ringside::pipeline;

namespace {

std::string slurp(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

// What the reference reads of an ASF: per bone its direction, length, axis and dof names, and the
// hierarchy. CMU's files use XYZ axes and `order TX TY TZ RX RY RZ` throughout (asserted).
struct RefBone {
  std::string name, parent = "root";
  std::array<double, 3> dir{}, axis{};
  double length = 0;
  std::vector<std::string> dofs;
};

std::vector<RefBone> read_reference_asf(const std::string& text, double& length_unit) {
  std::istringstream in(text);
  std::string line, section;
  std::vector<RefBone> bones;
  std::map<std::string, std::string> parent;
  std::vector<std::string> order;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream ls(line);
    std::string key;
    if (!(ls >> key) || key[0] == '#') continue;
    if (key[0] == ':') { section = key; continue; }
    if (section == ":units" && key == "length") ls >> length_unit;
    if (section == ":units" && key == "angle") { std::string a; ls >> a; EXPECT_EQ(a, "deg"); }
    if (section == ":root" && key == "order") {
      std::string rest, w;
      while (ls >> w) rest += w + " ";
      EXPECT_EQ(rest, "TX TY TZ RX RY RZ ");
    }
    if (section == ":bonedata") {
      if (key == "begin") bones.emplace_back();
      else if (key == "name") ls >> bones.back().name;
      else if (key == "direction") ls >> bones.back().dir[0] >> bones.back().dir[1] >> bones.back().dir[2];
      else if (key == "length") ls >> bones.back().length;
      else if (key == "axis") {
        std::string o;
        ls >> bones.back().axis[0] >> bones.back().axis[1] >> bones.back().axis[2] >> o;
        EXPECT_EQ(o, "XYZ");
      } else if (key == "dof") {
        std::string d;
        while (ls >> d) bones.back().dofs.push_back(d);
      }
    }
    if (section == ":hierarchy" && key != "begin" && key != "end") {
      std::string child;
      while (ls >> child) parent[child] = key;
    }
  }
  for (auto& b : bones) b.parent = parent[b.name];
  // Parents first (CMU's bonedata is already in that order; the reference does not rely on it).
  std::vector<RefBone> sorted;
  std::map<std::string, bool> done{{"root", true}};
  while (sorted.size() < bones.size()) {
    size_t before = sorted.size();
    for (const auto& b : bones)
      if (!done[b.name] && done[b.parent]) { sorted.push_back(b); done[b.name] = true; }
    if (sorted.size() == before) { ADD_FAILURE() << "hierarchy does not reach every bone"; break; }
  }
  return sorted;
}

using Frame = std::map<std::string, std::vector<double>>;

std::vector<Frame> read_reference_amc(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  std::vector<Frame> frames;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#' || line[0] == ':') continue;
    std::istringstream ls(line);
    std::string key;
    ls >> key;
    if (std::isdigit(static_cast<unsigned char>(key[0]))) { frames.emplace_back(); continue; }
    double v;
    while (ls >> v) frames.back()[key].push_back(v);
  }
  return frames;
}

// Start and (for leaves) end of every bone in file units: the Acclaim forward kinematics.
void reference_pose(const std::vector<RefBone>& bones, const Frame& f, std::map<std::string, std::array<double, 3>>& start,
                    std::map<std::string, std::array<double, 3>>& end) {
  std::map<std::string, M3> W;
  const auto& r = f.at("root");
  W["root"] = xyz(r[3], r[4], r[5]);
  end["root"] = {r[0], r[1], r[2]};
  for (const auto& b : bones) {
    // The bone's rotations applied in its dof line's order, about fixed axes.
    M3 M = rot(0, 0);
    auto it = f.find(b.name);
    for (size_t i = 0; i < b.dofs.size(); ++i) M = mul(rot(b.dofs[i][1] - 'x', it->second.at(i)), M);
    const M3 C = xyz(b.axis[0], b.axis[1], b.axis[2]);
    W[b.name] = mul(W[b.parent], mul(C, mul(M, transpose(C))));
    start[b.name] = end[b.parent];
    const auto d = apply(W[b.name], {b.dir[0] * b.length, b.dir[1] * b.length, b.dir[2] * b.length});
    for (int i = 0; i < 3; ++i) end[b.name][i] = start[b.name][i] + d[i];
  }
}

struct Deviation {
  double worst = 0;
  std::string where;
  long compared = 0;
  void add(double d, const std::string& what) {
    ++compared;
    if (d > worst) { worst = d; where = what; }
  }
};

double distance(const glm::dvec3& a, const std::array<double, 3>& b) {
  return std::sqrt((a.x - b[0]) * (a.x - b[0]) + (a.y - b[1]) * (a.y - b[1]) + (a.z - b[2]) * (a.z - b[2]));
}

void check_against_reference(const std::string& trial, int frames_expected) {
  const std::string asf = source_path("assets_raw/cmu/13.asf"), amc = source_path("assets_raw/cmu/13_" + trial + ".amc");
  double length_unit = 1;
  const auto bones = read_reference_asf(slurp(asf), length_unit);
  const auto frames = read_reference_amc(slurp(amc));
  ASSERT_EQ(bones.size(), 30u);
  ASSERT_EQ(static_cast<int>(frames.size()), frames_expected);
  IngestReport rep;
  auto take = ingest_take_files({asf, amc}, {}, &rep);
  ASSERT_TRUE(take.ok()) << take.error().format();
  // Detected as the files are: Y up, facing +Z already, ASF units.
  ASSERT_EQ(rep.up, Axis::PosY);
  ASSERT_EQ(rep.facing_quarter_turns, 0);
  const double k = 0.0254 / length_unit;
  EXPECT_DOUBLE_EQ(rep.metres_per_unit, k);
  EXPECT_EQ(take->joint_count(), 31);
  std::map<std::string, int> leaf_tip;
  for (const auto& b : bones) {
    const auto kids = take->children(take->find_node(b.name));
    if (kids.size() == 1 && take->nodes[kids[0]].end_site) leaf_tip[b.name] = kids[0];
  }
  EXPECT_EQ(leaf_tip.size(), 7u);
  std::vector<LocalTransform> local, world;
  std::map<std::string, std::array<double, 3>> start, end;
  Deviation dev;
  for (size_t f = 0; f < frames.size(); ++f) {
    reference_pose(bones, frames[f], start, end);
    sample_local_pose(*take, take->animations[0], f / 120.0, local);
    local_to_world(*take, local, world);
    auto scaled = [&](std::array<double, 3> v) { return std::array<double, 3>{v[0] * k, v[1] * k, v[2] * k}; };
    dev.add(distance(world[take->find_node("root")].translation, scaled(end["root"])), "root");
    for (const auto& b : bones) {
      dev.add(distance(world[take->find_node(b.name)].translation, scaled(start[b.name])), b.name + " frame " + std::to_string(f));
      if (leaf_tip.count(b.name)) dev.add(distance(world[leaf_tip[b.name]].translation, scaled(end[b.name])), b.name + " tip");
    }
  }
  EXPECT_EQ(dev.compared, static_cast<long>(frames.size()) * (1 + 30 + 7));
  EXPECT_LT(dev.worst, 1e-4) << "worst at " << dev.where;
  std::printf("13_%s: %ld joint positions, worst %.2g m (%s)\n", trial.c_str(), dev.compared, dev.worst, dev.where.c_str());
}

}  // namespace

TEST(AsfAmcReal, Subject13Trial17MatchesTheReferenceWithinATenthOfAMillimetre) { check_against_reference("17", 4840); }
TEST(AsfAmcReal, Subject13Trial18MatchesTheReferenceWithinATenthOfAMillimetre) { check_against_reference("18", 3000); }

namespace {

// 01_01.bvh as an ASF/AMC pair. A BVH joint becomes a bone starting where the joint is; its vector
// to its children (or its End Site) becomes its direction and length. Where children start at
// different offsets, each gets a dof-less bone of its own from the joint. Every bone gets a random
// axis (C) and a shuffled dof order; its AMC values are the angles of C^-1 * L * C in that order.
struct Written {
  std::string asf, amc;
};

Written write_as_asf_amc(const BvhFile& bvh, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> angle(-60, 60);
  const int n = static_cast<int>(bvh.joints.size());
  std::vector<std::vector<int>> kids(n);
  for (int j = 1; j < n; ++j) kids[bvh.joints[j].parent].push_back(j);
  std::vector<std::vector<std::array<double, 3>>> tips(n);
  for (const auto& e : bvh.end_sites) tips[e.parent].push_back(e.offset);
  struct Bone {
    std::string name, parent;
    std::array<double, 3> vec{};
    std::array<double, 3> axis{};
    bool dofs = true;
    int joint = -1;
    std::vector<int> dof_order{0, 1, 2};
  };
  std::vector<Bone> bones;
  std::vector<std::string> bone_of(n);  // the bone a child joint's bone hangs from
  bone_of[0] = "root";
  // Children of the root start at the root: an offset there needs a connecting bone.
  for (int j = 0; j < n; ++j) {
    const auto& J = bvh.joints[j];
    std::string owner = j == 0 ? "root" : J.name;
    std::vector<std::array<double, 3>> offsets;
    for (int c : kids[j]) offsets.push_back(bvh.joints[c].offset);
    for (const auto& t : tips[j]) offsets.push_back(t);
    bool shared = !offsets.empty();
    for (const auto& o : offsets) shared = shared && o == offsets[0];
    if (j > 0) {
      Bone b;
      b.name = J.name;
      b.parent = bone_of[j];
      b.joint = j;
      b.axis = {angle(rng), angle(rng), angle(rng)};
      std::shuffle(b.dof_order.begin(), b.dof_order.end(), rng);
      if (shared) b.vec = offsets[0];
      bones.push_back(b);
    }
    for (int c : kids[j]) {
      const auto& o = bvh.joints[c].offset;
      if ((j > 0 && shared) || (j == 0 && o == std::array<double, 3>{0, 0, 0})) { bone_of[c] = owner; continue; }
      Bone link;
      link.name = owner + "_to_" + bvh.joints[c].name;
      link.parent = owner;
      link.vec = o;
      link.dofs = false;
      bones.push_back(link);
      bone_of[c] = link.name;
    }
  }
  Written w;
  char buf[256];
  std::string bonedata, hierarchy;
  // Bonedata in reverse: the reader must order bones from the hierarchy, not from their blocks.
  for (auto it = bones.rbegin(); it != bones.rend(); ++it) {
    const auto& b = *it;
    const double len = std::sqrt(b.vec[0] * b.vec[0] + b.vec[1] * b.vec[1] + b.vec[2] * b.vec[2]);
    const std::array<double, 3> d = len > 0 ? std::array<double, 3>{b.vec[0] / len, b.vec[1] / len, b.vec[2] / len}
                                            : std::array<double, 3>{0, 1, 0};
    std::snprintf(buf, sizeof buf, "  begin\r\n     name %s\r\n     direction %.12g %.12g %.12g\r\n     length %.12g\r\n",
                  b.name.c_str(), d[0], d[1], d[2], len);
    bonedata += buf;
    std::snprintf(buf, sizeof buf, "     axis %.12g %.12g %.12g XYZ\r\n", b.axis[0], b.axis[1], b.axis[2]);
    bonedata += buf;
    if (b.dofs) {
      bonedata += "    dof";
      for (int a : b.dof_order) bonedata += std::string(" r") + static_cast<char>('x' + a);
      bonedata += "\r\n";
    }
    bonedata += "  end\r\n";
  }
  std::map<std::string, std::vector<std::string>> children;
  std::vector<std::string> parents;
  for (const auto& b : bones) {
    if (!children.count(b.parent)) parents.push_back(b.parent);
    children[b.parent].push_back(b.name);
  }
  for (const auto& p : parents) {
    hierarchy += "    " + p;
    for (const auto& c : children[p]) hierarchy += " " + c;
    hierarchy += "\r\n";
  }
  w.asf = ":version 1.10\r\n:name BVH\r\n:units\r\n  mass 1.0\r\n  length 0.45\r\n  angle deg\r\n:root\r\n"
          "   order TX TY TZ RX RY RZ\r\n   axis XYZ\r\n   position 0 0 0\r\n   orientation 0 0 0\r\n:bonedata\r\n" +
          bonedata + ":hierarchy\r\n  begin\r\n" + hierarchy + "  end\r\n";

  // BVH channels: root Xposition Yposition Zposition Zrotation Yrotation Xrotation, joints Z Y X.
  std::string amc = "# 01_01.bvh as AMC\r\n:FULLY-SPECIFIED\r\n:DEGREES\r\n";
  for (int f = 0; f < bvh.frame_count; ++f) {
    const float* v = bvh.frame(f);
    amc += std::to_string(f + 1) + "\r\n";
    std::snprintf(buf, sizeof buf, "root %.9g %.9g %.9g %.9g %.9g %.9g\r\n", v[0], v[1], v[2], v[5], v[4], v[3]);
    amc += buf;
    for (const auto& b : bones) {
      if (!b.dofs) continue;
      const float* c = v + bvh.joints[b.joint].first_channel;
      const M3 C = xyz(b.axis[0], b.axis[1], b.axis[2]);
      const M3 M = mul(transpose(C), mul(xyz(c[2], c[1], c[0]), C));
      // The dof line's order is the order the rotations are applied in: decompose M in it.
      const auto a = angles_in_order(M, {b.dof_order[0], b.dof_order[1], b.dof_order[2]});
      std::snprintf(buf, sizeof buf, "%s %.12g %.12g %.12g\r\n", b.name.c_str(), a[0], a[1], a[2]);
      amc += buf;
    }
  }
  w.amc = std::move(amc);
  return w;
}

}  // namespace

TEST(AsfAmcReal, TheSameTakeThroughBvhAndThroughAsfAmcAgreesWithinATenthOfAMillimetre) {
  auto bvh = read_bvh(take_path("01_01.bvh"));
  ASSERT_TRUE(bvh.ok()) << bvh.error().format();
  for (const auto& j : bvh->joints) {
    auto order = j.rotation_order();
    ASSERT_EQ(order.size(), 3u);
    ASSERT_EQ(order[0], BvhChannel::Zrotation) << j.name;  // what write_as_asf_amc reads
    ASSERT_EQ(order[2], BvhChannel::Xrotation) << j.name;
  }
  const auto w = write_as_asf_amc(bvh.value(), 7);
  const std::string dir = ::testing::TempDir();
  const std::string asf = dir + "/01_01.asf", amc = dir + "/01_01.amc";
  std::ofstream(asf, std::ios::binary) << w.asf;
  std::ofstream(amc, std::ios::binary) << w.amc;

  TakeFileOptions o;
  o.ingest.up = Axis::PosY;
  o.ingest.auto_facing = false;
  o.ingest.units = {0.0254 / 0.45, "cmu"};
  o.amc_rate = 1 / bvh->frame_time;
  auto via_bvh = ingest_take_files({take_path("01_01.bvh")}, o);
  auto via_asf = ingest_take_files({amc, asf}, o);
  ASSERT_TRUE(via_bvh.ok()) << via_bvh.error().format();
  ASSERT_TRUE(via_asf.ok()) << via_asf.error().format();
  EXPECT_GT(via_asf->nodes.size(), via_bvh->nodes.size() - 1);  // connecting bones where needed

  std::vector<LocalTransform> lb, la, wb, wa;
  Deviation dev;
  for (int f = 0; f < bvh->frame_count; ++f) {
    const double t = f * bvh->frame_time;
    sample_local_pose(*via_bvh, via_bvh->animations[0], t, lb);
    local_to_world(*via_bvh, lb, wb);
    sample_local_pose(*via_asf, via_asf->animations[0], t, la);
    local_to_world(*via_asf, la, wa);
    for (size_t j = 0; j < bvh->joints.size(); ++j) {
      const std::string& name = bvh->joints[j].name;
      const int a = j == 0 ? via_asf->find_node("root") : via_asf->find_node(name);
      const int b = via_bvh->find_node(name);
      ASSERT_GE(a, 0) << name;
      const auto& p = wa[a].translation;
      dev.add(glm::length(wb[b].translation - p), name + " frame " + std::to_string(f));
    }
  }
  EXPECT_EQ(dev.compared, static_cast<long>(bvh->frame_count) * static_cast<long>(bvh->joints.size()));
  EXPECT_LT(dev.worst, 1e-4) << "worst at " << dev.where;
  std::printf("01_01 via BVH and via ASF/AMC: %ld joint positions, worst %.2g m (%s)\n", dev.compared, dev.worst,
              dev.where.c_str());
}
