// A file that is not glTF is refused as bad input.
#include <gtest/gtest.h>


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
