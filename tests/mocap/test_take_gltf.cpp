// A file that is not glTF is refused as bad input; a take with a non-finite number is never written.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <limits>

#include "ringside/mocap/take_gltf.hpp"

using namespace ringside;
using namespace ringside::pipeline;

TEST(TakeGltf, NotAGltfFileIsABadInputError) {
  auto r = read_take_gltf_memory("glTF\x02\0\0\0garbage", "bad.glb");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().kind, ErrorKind::BadInput);
  EXPECT_EQ(r.error().format().rfind("bad.glb: error: not a readable glTF 2.0 file", 0), 0u) << r.error().format();
  auto missing = read_take_gltf("/nonexistent/take.glb");
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().kind, ErrorKind::Io);
}

// The last check before a take is written: a non-finite number anywhere is refused, naming the node
// and channel, and no file appears.
TEST(TakeGltf, NonFiniteNumbersAreNeverWritten) {
  Take take;
  take.frame_rate = 30;
  take.nodes.push_back(Node{.name = "Hips"});
  take.nodes.push_back(Node{.name = "Spine", .parent = 0});
  Animation anim;
  anim.name = "walk";
  Track t;
  t.node = 1;
  t.path = TrackPath::Rotation;
  t.times = {0, 1.0f / 30};
  t.values = {0, 0, 0, 1, 0, 0, 0, 1};
  anim.tracks.push_back(t);
  take.animations.push_back(anim);
  EXPECT_TRUE(check_finite(take, "in.bvh").ok());

  Take bad_value = take;
  bad_value.animations[0].tracks[0].values[6] = std::numeric_limits<float>::quiet_NaN();
  auto st = check_finite(bad_value, "in.bvh");
  ASSERT_FALSE(st.ok());
  EXPECT_EQ(st.error().kind, ErrorKind::BadInput);
  EXPECT_EQ(st.error().format(), "in.bvh: error: animation 'walk', node 'Spine' rotation: key 1's value is not a finite number; nothing written");

  Take bad_time = take;
  bad_time.animations[0].tracks[0].times[1] = std::numeric_limits<float>::infinity();
  EXPECT_FALSE(check_finite(bad_time, "in.bvh").ok());
  Take bad_rest = take;
  bad_rest.nodes[0].translation[1] = -std::numeric_limits<float>::infinity();
  auto rest = check_finite(bad_rest, "in.bvh");
  ASSERT_FALSE(rest.ok());
  EXPECT_NE(rest.error().format().find("node 'Hips': its rest translation"), std::string::npos);
  Take bad_rotation = take;
  bad_rotation.nodes[1].rotation[3] = std::numeric_limits<float>::quiet_NaN();
  EXPECT_FALSE(check_finite(bad_rotation, "in.bvh").ok());

  const std::string path = ::testing::TempDir() + "/nan_take.glb";
  std::remove(path.c_str());
  EXPECT_FALSE(write_take_glb(bad_value, path).ok());
  EXPECT_FALSE(write_take_glb(bad_value, path, {.meshopt = true}).ok());
  EXPECT_FALSE(std::ifstream(path).good()) << "a take with a NaN was written";
  EXPECT_TRUE(write_take_glb(take, path).ok());
  std::remove(path.c_str());
}
