// take.glb round trip and byte-for-byte determinism on the real take.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstring>
#include <filesystem>

#include "ringside/mocap/bvh.hpp"
#include "ringside/infra/file_io.hpp"
#include "ringside/mocap/ingest.hpp"
#include "ringside/mocap/take_gltf.hpp"
#include "ringside/mesh/meshopt.hpp"
#include "real_take.hpp"

using namespace ringside;
using namespace ringside::pipeline;

TEST(TakeGltf, RoundTripsNodesTracksAndExtras) {
  auto bvh = read_bvh(take_path("Boxing_Toes.bvh"));
  ASSERT_TRUE(bvh.ok());
  auto take = ingest_bvh(bvh.value(), {});
  ASSERT_TRUE(take.ok());
  auto bytes = write_take_glb(take.value());
  auto back = read_take_gltf_memory({reinterpret_cast<const char*>(bytes.data()), bytes.size()}, "mem.glb");
  ASSERT_TRUE(back.ok()) << back.error().format();
  ASSERT_EQ(back->nodes.size(), take->nodes.size());
  for (size_t i = 0; i < take->nodes.size(); ++i) {
    EXPECT_EQ(back->nodes[i].name, take->nodes[i].name);
    EXPECT_EQ(back->nodes[i].parent, take->nodes[i].parent);
    EXPECT_EQ(back->nodes[i].translation, take->nodes[i].translation);
    EXPECT_EQ(back->nodes[i].end_site, take->nodes[i].end_site);
  }
  ASSERT_EQ(back->animations.size(), 1u);
  ASSERT_EQ(back->animations[0].tracks.size(), take->animations[0].tracks.size());
  for (size_t t = 0; t < take->animations[0].tracks.size(); ++t) {
    EXPECT_EQ(back->animations[0].tracks[t].times, take->animations[0].tracks[t].times);
    EXPECT_EQ(back->animations[0].tracks[t].values, take->animations[0].tracks[t].values);
  }
  EXPECT_EQ(back->extras, take->extras);
  EXPECT_DOUBLE_EQ(back->frame_rate, 100.0);
}

TEST(TakeGltf, SameInputGivesIdenticalBytes) {
  auto bvh = read_bvh(take_path("01_01.bvh"));
  ASSERT_TRUE(bvh.ok());
  auto a = ingest_bvh(bvh.value(), {});
  auto b = ingest_bvh(bvh.value(), {});
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_EQ(write_take_glb(a.value()), write_take_glb(b.value()));
  // The streamed writer produces the same bytes as the in-memory one.
  const std::string out = test_out("determinism.glb");
  ASSERT_TRUE(write_take_glb(a.value(), out).ok());
  auto file = read_file(out);
  ASSERT_TRUE(file.ok());
  auto mem = write_take_glb(a.value());
  EXPECT_EQ(file.value(), std::string(mem.begin(), mem.end()));
}

// A take in EXT_meshopt_compression whose compressed stream is garbled or cut short is bad input.
TEST(Meshopt, CorruptCompressedDataIsABadInputErrorNotACrash) {
  Take take = ingested_take("Boxing_Toes.bvh");
  const auto plain = write_take_glb(take);
  auto packed = encode_meshopt({reinterpret_cast<const char*>(plain.data()), plain.size()}, "x.glb");
  ASSERT_TRUE(packed);
  ASSERT_TRUE(uses_meshopt(packed.value()));
  ASSERT_TRUE(read_take_gltf_memory(packed.value(), "ok.glb"));
  // Garbage over the compressed stream: the decoder refuses it.
  std::string garbled = packed.value();
  std::uint32_t json_len;
  std::memcpy(&json_len, garbled.data() + 12, 4);
  for (size_t i = 20 + json_len + 8; i < garbled.size(); i += 7) garbled[i] = static_cast<char>(0xA5 ^ i);
  auto r = read_take_gltf_memory(garbled, "garbled.glb");
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().kind, ringside::ErrorKind::BadInput);
  EXPECT_NE(r.error().format().find("garbled.glb"), std::string::npos) << r.error().format();
  // Truncated file: the BIN chunk runs past the end.
  auto t = read_take_gltf_memory(std::string_view(packed.value()).substr(0, packed->size() - 100), "short.glb");
  ASSERT_FALSE(t);
  EXPECT_NE(t.error().format().find("short.glb"), std::string::npos);
}
