// Atomic, all-or-none outputs; refused outputs and inputs; SHA-256; escaped diagnostics.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>

#include "ringside/infra/file_io.hpp"
#include "test_support.hpp"

using namespace ringside;
using namespace ringside::pipeline;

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

TEST(FileIo, TwoOutputsOneFileAndOutputsThatAreInputsAreRefused) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(test_out("two_outputs"));
  fs::remove_all(dir);
  fs::create_directories(dir / "sub");
  const std::string a = (dir / "a.json").string(), in = (dir / "in.xml").string();
  ASSERT_TRUE(write_file_atomic(in, std::string_view("<x/>")).ok());
  const auto refused = [](std::vector<std::string> outs, std::vector<std::string> ins) {
    auto st = check_outputs(outs, ins);
    return !st.ok() && st.error().kind == ErrorKind::Usage;
  };
  EXPECT_TRUE(check_outputs(std::vector<std::string>{a, "", (dir / "b.json").string()}, std::vector<std::string>{in, ""}).ok());
  EXPECT_TRUE(refused({a, a}, {}));                                                    // the same path twice
  EXPECT_TRUE(refused({a, (dir / "sub" / ".." / "a.json").string()}, {}));           // another spelling of a new file
  EXPECT_TRUE(refused({(dir / "b.json").string(), in}, {in}));                       // an input as an output
  ASSERT_EQ(::link(in.c_str(), (dir / "hard.xml").c_str()), 0);
  EXPECT_TRUE(refused({(dir / "hard.xml").string()}, {in}));                         // an input through a hard link
  ASSERT_TRUE(write_file_atomic(a, std::string_view("{}")).ok());
  ASSERT_EQ(::link(a.c_str(), (dir / "a2.json").c_str()), 0);
  EXPECT_TRUE(refused({a, (dir / "a2.json").string()}, {}));                         // two names of one existing file
  auto same = check_outputs(std::vector<std::string>{a, a}, {});
  ASSERT_FALSE(same.ok());
  EXPECT_NE(same.error().format().find("name the same file"), std::string::npos) << same.error().format();
}

TEST(FileIo, AReadOnlyFileIsRefusedEvenForRoot) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(test_out("read_only"));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string ro = (dir / "ro.glb").string();
  ASSERT_TRUE(write_file_atomic(ro, std::string_view("keep")).ok());
  fs::permissions(ro, fs::perms::owner_read | fs::perms::group_read | fs::perms::others_read);
  auto st = write_file_atomic(ro, std::string_view("replaced"));  // as root access(2) would allow it
  EXPECT_FALSE(st.ok());
  EXPECT_EQ(read_file(ro).value(), "keep");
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
