// take.glb round trip and byte-for-byte determinism; atomic writes.
#include <gtest/gtest.h>

#include <filesystem>

#include "ringside/pipeline/bvh.hpp"
#include "ringside/pipeline/file_io.hpp"
#include "ringside/pipeline/ingest.hpp"
#include "ringside/pipeline/take_gltf.hpp"
#include "test_support.hpp"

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

TEST(TakeGltf, NotAGltfFileIsABadInputError) {
  auto r = read_take_gltf_memory("glTF\x02\0\0\0garbage", "bad.glb");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().kind, ErrorKind::BadInput);
  EXPECT_EQ(r.error().format().rfind("bad.glb: error: not a readable glTF 2.0 file", 0), 0u) << r.error().format();
  auto missing = read_take_gltf("/nonexistent/take.glb");
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().kind, ErrorKind::Io);
}

TEST(FileIo, AtomicWriteLeavesNothingBehindOnFailure) {
  namespace fs = std::filesystem;
  auto st = write_file_atomic("/nonexistent/dir/out.glb", std::string_view("data"));
  ASSERT_FALSE(st.ok());
  EXPECT_EQ(st.error().kind, ErrorKind::Io);
  EXPECT_EQ(st.error().format(), "/nonexistent/dir/out.glb: error: cannot write: No such file or directory");

  // Renaming onto a directory fails after the data is written: the temporary must be removed.
  fs::path dir = fs::path(test_out("atomic"));
  fs::remove_all(dir);
  fs::create_directories(dir / "target.glb");
  auto st2 = write_file_atomic((dir / "target.glb").string(), std::string_view("data"));
  ASSERT_FALSE(st2.ok());
  int entries = 0;
  for (const auto& e : fs::directory_iterator(dir)) (void)e, ++entries;
  EXPECT_EQ(entries, 1) << "a temporary file was left behind";

  auto st3 = write_file_atomic((dir / "ok.bin").string(), std::string_view("data"));
  ASSERT_TRUE(st3.ok());
  EXPECT_EQ(read_file((dir / "ok.bin").string()).value(), "data");
}

TEST(FileIo, Sha256OfKnownVectors) {
  EXPECT_EQ(sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
}
