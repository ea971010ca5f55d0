// Atomic, all-or-none outputs; refused outputs and inputs; SHA-256; escaped diagnostics.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <vector>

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
  const std::string ro = (dir / "ro.bin").string();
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

// ---- OutputSet: outputs written by name, and folders of files (issue 24) ------------------------
namespace {
int hidden_temporaries(const std::filesystem::path& dir) {
  int n = 0;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir))
    n += e.path().filename().string().rfind('.', 0) == 0 && e.path().extension() == ".tmp";
  return n;
}
}  // namespace

TEST(FileIo, OutputSetStagesAFileWrittenByName) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(test_out("by_name"));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string target = (dir / "v.mp4").string();
  ASSERT_TRUE(write_file_atomic(target, std::string_view("old video")).ok());
  {
    OutputSet set;  // discarded: the staged file goes, the old one stays
    auto tmp = set.add_by_name(target);
    ASSERT_TRUE(tmp.ok());
    EXPECT_NE(tmp.value(), target);
    EXPECT_EQ(read_file(tmp.value()).value(), "");  // created empty, for the writer to replace
    ASSERT_TRUE(write_file_atomic(tmp.value(), std::string_view("new video")).ok());
  }
  EXPECT_EQ(read_file(target).value(), "old video");
  EXPECT_EQ(hidden_temporaries(dir), 0);
  OutputSet set;
  auto tmp = set.add_by_name(target);
  ASSERT_TRUE(tmp.ok());
  ASSERT_TRUE(write_file_atomic(tmp.value(), std::string_view("new video")).ok());
  ASSERT_TRUE(set.commit().ok());
  EXPECT_EQ(read_file(target).value(), "new video");
  EXPECT_EQ(hidden_temporaries(dir), 0);
  // Refused as add() refuses: a link, a folder, a device, an empty name.
  fs::create_symlink("v.mp4", dir / "link.mp4");
  fs::create_directories(dir / "folder.mp4");
  for (const std::string& bad : {(dir / "link.mp4").string(), (dir / "folder.mp4").string(), std::string("/dev/null"), std::string()}) {
    OutputSet refused;
    EXPECT_FALSE(refused.add_by_name(bad).ok()) << bad;
  }
  EXPECT_EQ(hidden_temporaries(dir), 0);
}

TEST(FileIo, OutputFolderIsCheckedBeforeAnyWork) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(test_out("folder_check"));
  fs::remove_all(dir);
  fs::create_directories(dir / "fr");
  const std::vector<std::string> names = {"frame_00000.png", "frame_00001.png"};
  EXPECT_TRUE(check_output_folder((dir / "new").string(), names).ok());  // made at commit
  EXPECT_TRUE(check_output_folder((dir / "fr").string(), names).ok());
  auto empty = check_output_folder("", names);
  ASSERT_FALSE(empty.ok());
  EXPECT_EQ(empty.error().kind, ErrorKind::Usage);
  ASSERT_TRUE(write_file_atomic((dir / "file").string(), std::string_view("x")).ok());
  EXPECT_FALSE(check_output_folder((dir / "file").string(), names).ok());
  fs::create_symlink("fr", dir / "link");
  EXPECT_FALSE(check_output_folder((dir / "link").string(), names).ok());
  EXPECT_FALSE(check_output_folder("/dev/null", names).ok());
  EXPECT_TRUE(check_output_folder((dir / "missing" / "fr").string(), names).ok());  // parents are made at staging
  // Where a file will go: a link, a folder, a read-only file are refused; a plain file is replaced.
  ASSERT_TRUE(write_file_atomic((dir / "fr" / "frame_00000.png").string(), std::string_view("earlier")).ok());
  EXPECT_TRUE(check_output_folder((dir / "fr").string(), names).ok());
  fs::create_symlink("../file", dir / "fr" / "frame_00001.png");
  auto link = check_output_folder((dir / "fr").string(), names);
  ASSERT_FALSE(link.ok());
  EXPECT_NE(link.error().format().find("frame_00001.png: error: is a symbolic link"), std::string::npos) << link.error().format();
  fs::remove(dir / "fr" / "frame_00001.png");
  fs::create_directories(dir / "fr" / "frame_00001.png");
  EXPECT_FALSE(check_output_folder((dir / "fr").string(), names).ok());
  fs::remove(dir / "fr" / "frame_00001.png");
  ASSERT_TRUE(write_file_atomic((dir / "fr" / "frame_00001.png").string(), std::string_view("ro")).ok());
  fs::permissions(dir / "fr" / "frame_00001.png", fs::perms::owner_read);
  auto ro = check_output_folder((dir / "fr").string(), names);
  ASSERT_FALSE(ro.ok());
  EXPECT_EQ(ro.error().kind, ErrorKind::Io);
}

TEST(FileIo, OutputSetFolderIsAllOrNone) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(test_out("folder_set"));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string fr = (dir / "fr").string();
  {
    OutputSet set;  // a new folder, discarded: nothing appears
    auto staging = set.add_folder(fr);
    ASSERT_TRUE(staging.ok());
    EXPECT_EQ(fs::status(staging.value()).permissions() & fs::perms::all, fs::perms::owner_all);
    ASSERT_TRUE(set.add_file(staging.value(), "frame_00000.png", "one").ok());
  }
  EXPECT_FALSE(fs::exists(fr));
  EXPECT_EQ(hidden_temporaries(dir), 0);
  {
    OutputSet set;  // a new folder, committed: renamed into place
    auto staging = set.add_folder(fr);
    ASSERT_TRUE(staging.ok());
    ASSERT_TRUE(set.add_file(staging.value(), "frame_00000.png", "one").ok());
    ASSERT_TRUE(set.add_file(staging.value(), "frame_00001.png", "two").ok());
    ASSERT_TRUE(set.commit().ok());
  }
  EXPECT_EQ(read_file(fr + "/frame_00000.png").value(), "one");
  EXPECT_EQ(read_file(fr + "/frame_00001.png").value(), "two");
  // An existing folder: same-named files replaced, others kept; a failing second output undoes all.
  ASSERT_TRUE(write_file_atomic(fr + "/notes.txt", std::string_view("mine")).ok());
  {
    OutputSet set;
    auto staging = set.add_folder(fr);
    ASSERT_TRUE(staging.ok());
    ASSERT_TRUE(set.add_file(staging.value(), "frame_00000.png", "ONE").ok());
    EXPECT_FALSE(set.add((dir / "nodir" / "r.bin").string(), "replay").ok());  // discards the whole set
  }
  EXPECT_EQ(read_file(fr + "/frame_00000.png").value(), "one");
  EXPECT_EQ(hidden_temporaries(dir), 0);
  {
    OutputSet set;
    auto staging = set.add_folder(fr);
    ASSERT_TRUE(staging.ok());
    ASSERT_TRUE(set.add_file(staging.value(), "frame_00000.png", "ONE").ok());
    ASSERT_TRUE(set.add((dir / "r.bin").string(), "replay").ok());
    ASSERT_TRUE(set.commit().ok());
  }
  EXPECT_EQ(read_file(fr + "/frame_00000.png").value(), "ONE");
  EXPECT_EQ(read_file(fr + "/frame_00001.png").value(), "two");
  EXPECT_EQ(read_file(fr + "/notes.txt").value(), "mine");
  EXPECT_EQ(read_file((dir / "r.bin").string()).value(), "replay");
  EXPECT_EQ(hidden_temporaries(dir), 0);
  // Missing parents are made; a folder that is a link or a file is refused.
  {
    OutputSet set;
    auto staging = set.add_folder((dir / "a" / "b" / "fr").string());
    ASSERT_TRUE(staging.ok());
    ASSERT_TRUE(set.commit().ok());
    EXPECT_TRUE(fs::is_directory(dir / "a" / "b" / "fr"));
  }
  fs::create_symlink("fr", dir / "link");
  for (const std::string& bad : {(dir / "link").string(), (dir / "r.bin").string(), std::string("/dev/null"), std::string()}) {
    OutputSet set;
    EXPECT_FALSE(set.add_folder(bad).ok()) << bad;
  }
  // A killed run's staging folder (no such PID) goes when the next run stages the same folder.
  fs::create_directories(dir / ".fr.999999999.abcdef.tmp");
  ASSERT_TRUE(write_file_atomic((dir / ".fr.999999999.abcdef.tmp" / "frame_00000.png").string(), std::string_view("x")).ok());
  {
    OutputSet set;
    ASSERT_TRUE(set.add_folder(fr).ok());
    EXPECT_FALSE(fs::exists(dir / ".fr.999999999.abcdef.tmp"));
  }
  // add_file: only names in a staging folder of this set, never through a link, never twice.
  OutputSet set;
  auto staging = set.add_folder(fr);
  ASSERT_TRUE(staging.ok());
  EXPECT_FALSE(set.add_file(fr, "frame_00000.png", "x").ok());  // the target itself, not the staging folder
  OutputSet other;
  EXPECT_FALSE(other.add_file(staging.value(), "frame_00000.png", "x").ok());  // another set's folder
  for (const std::string bad : {"", ".", "..", "../escape.png", "sub/frame.png"}) {
    auto again = set.add_folder(fr);  // (each failure discards the set: stage afresh)
    ASSERT_TRUE(again.ok());
    EXPECT_FALSE(set.add_file(again.value(), bad, "x").ok()) << bad;
  }
  auto fresh = set.add_folder(fr);
  ASSERT_TRUE(fresh.ok());
  fs::create_symlink((dir / "victim").string(), fs::path(fresh.value()) / "frame_00005.png");
  EXPECT_FALSE(set.add_file(fresh.value(), "frame_00005.png", "x").ok());
  EXPECT_FALSE(fs::exists(dir / "victim"));
  EXPECT_FALSE(fs::exists(dir / "escape.png"));
  EXPECT_EQ(hidden_temporaries(dir), 0);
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
