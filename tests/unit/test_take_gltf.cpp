// take.glb round trip and byte-for-byte determinism; atomic writes.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>

#include "ringside/mocap/bvh.hpp"
#include "ringside/infra/file_io.hpp"
#include "ringside/mocap/ingest.hpp"
#include "ringside/mocap/take_gltf.hpp"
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

TEST(FileIo, OutputsThatWouldDestroyDataAreRefused) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(test_out("outputs"));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string source = (dir / "source.bvh").string();
  ASSERT_TRUE(write_file_atomic(source, std::string_view("original")).ok());
  const auto refused = [&](const std::string& out, std::initializer_list<std::string_view> inputs, ErrorKind kind,
                           const char* words) {
    auto st = check_output(out, inputs);
    ASSERT_FALSE(st.ok()) << out;
    EXPECT_EQ(st.error().kind, kind) << st.error().format();
    EXPECT_NE(st.error().format().find(words), std::string::npos) << st.error().format();
  };
  refused("", {}, ErrorKind::Usage, "output path is empty");
  refused(source, {source}, ErrorKind::Usage, "would destroy the source");
  // The same file by another name (a hard link) is the same inode.
  fs::create_hard_link(source, dir / "alias.bvh");
  refused((dir / "alias.bvh").string(), {source}, ErrorKind::Usage, "would destroy the source");
  fs::create_symlink(source, dir / "link.out");
  refused((dir / "link.out").string(), {}, ErrorKind::Usage, "symbolic link");
  refused("/dev/null", {}, ErrorKind::Usage, "not a regular file");
  refused(dir.string(), {}, ErrorKind::Usage, "directory");
  // write_file_atomic applies the same checks: nothing replaced, nothing left behind.
  EXPECT_FALSE(write_file_atomic((dir / "link.out").string(), std::string_view("x")).ok());
  EXPECT_TRUE(fs::is_symlink(dir / "link.out"));
  EXPECT_EQ(read_file(source).value(), "original");
  // A new file and a regular file of another name are fine.
  EXPECT_TRUE(check_output((dir / "new.out").string(), {source}).ok());
  // A name near NAME_MAX still writes (the temporary's name is cut to fit).
  const std::string long_name = (dir / (std::string(249, 'a') + ".bin")).string();
  ASSERT_TRUE(write_file_atomic(long_name, std::string_view("long")).ok());
  EXPECT_EQ(read_file(long_name).value(), "long");
  int temporaries = 0;
  for (const auto& e : fs::directory_iterator(dir)) temporaries += e.path().extension() == ".tmp";
  EXPECT_EQ(temporaries, 0);
}

TEST(FileIo, OutputSetWritesAllOrNone) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(test_out("output_set"));
  fs::remove_all(dir);
  fs::create_directories(dir / "taken");  // a directory where the second output should go
  ASSERT_TRUE(pipeline::write_file_atomic((dir / "a.json").string(), std::string_view("old a")).ok());
  {
    OutputSet out;
    ASSERT_TRUE(out.add((dir / "a.json").string(), "new a").ok());
    EXPECT_FALSE(out.add((dir / "taken").string(), "new b").ok());  // refused: nothing may be renamed
  }
  EXPECT_EQ(read_file((dir / "a.json").string()).value(), "old a");
  {
    OutputSet out;  // destroyed before commit: nothing replaced
    ASSERT_TRUE(out.add((dir / "a.json").string(), "new a").ok());
  }
  EXPECT_EQ(read_file((dir / "a.json").string()).value(), "old a");
  OutputSet out;
  ASSERT_TRUE(out.add((dir / "a.json").string(), "new a").ok());
  ASSERT_TRUE(out.add((dir / "b.json").string(), "new b").ok());
  ASSERT_TRUE(out.commit().ok());
  EXPECT_EQ(read_file((dir / "a.json").string()).value(), "new a");
  EXPECT_EQ(read_file((dir / "b.json").string()).value(), "new b");
  int temporaries = 0;
  for (const auto& e : fs::directory_iterator(dir)) temporaries += e.path().extension() == ".tmp";
  EXPECT_EQ(temporaries, 0);
}

TEST(FileIo, StaleTemporariesOfDeadRunsAreRemovedWhenTheNextRunStarts) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(test_out("stale"));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string out = (dir / "out.glb").string();
  // A run that died (no such PID), one still running (ours: the parent of this test), and a file
  // that only looks similar.
  const std::string dead = (dir / ".out.glb.999999999.abcdef.tmp").string();
  const std::string alive = (dir / (".out.glb." + std::to_string(getppid()) + ".abcdef.tmp")).string();
  const std::string other = (dir / ".out.glb.notes.tmp").string();
  for (const auto& p : {dead, alive, other}) ASSERT_TRUE(write_file_atomic(p, std::string_view("x")).ok());
  ASSERT_TRUE(check_output(out).ok());
  EXPECT_FALSE(fs::exists(dead));
  EXPECT_TRUE(fs::exists(alive));
  EXPECT_TRUE(fs::exists(other));
}

TEST(FileIo, InputsMustBeRegularFiles) {
  for (const char* p : {"/dev/zero", "/dev/null", "/tmp"}) {
    auto r = read_file(p);
    ASSERT_FALSE(r.ok()) << p;
    EXPECT_EQ(r.error().kind, ErrorKind::Io) << p;
    EXPECT_EQ(r.error().format().rfind(std::string(p) + ": error: cannot read: ", 0), 0u) << r.error().format();
  }
}

TEST(Diagnostics, HostileBytesArePrintedEscaped) {
  EXPECT_EQ(printable("ok \xc3\xa9"), "ok \xc3\xa9");  // valid UTF-8 kept
  EXPECT_EQ(printable("\x1b[31mred\x01"), "\\x1b[31mred\\x01");
  EXPECT_EQ(printable("bad \xff\xc3"), "bad \\xff\\xc3");  // a lone byte, a cut sequence
  EXPECT_EQ(printable("\xed\xa0\x80"), "\\xed\\xa0\\x80");  // a UTF-16 surrogate is not UTF-8
  EXPECT_TRUE(valid_utf8("Hips \xe2\x80\x94 left"));
  EXPECT_FALSE(valid_utf8("Sp\xffine"));
  EXPECT_FALSE(valid_utf8("\xc0\xaf"));  // overlong '/'
  Diagnostic d{"in\xff.bvh", 3, 1, Severity::Error, "joint '\x1b[2J'"};
  EXPECT_EQ(d.format(), "in\\xff.bvh:3:1: error: joint '\\x1b[2J'");
}

TEST(FileIo, Sha256OfKnownVectors) {
  EXPECT_EQ(sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
}
