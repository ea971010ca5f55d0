// Whole-file reads, atomic writes and content hashes.
#pragma once

#include <cstdint>
#include <initializer_list>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "ringside/core/error.hpp"
#include "ringside/core/file.hpp"

namespace ringside::pipeline {

// A read-only view of a whole file, memory-mapped (no copy; pages come from the page cache).
class MappedFile {
 public:
  static Result<MappedFile> open(const std::string& path);
  MappedFile() = default;
  MappedFile(MappedFile&& o) noexcept;
  MappedFile& operator=(MappedFile&& o) noexcept;
  MappedFile(const MappedFile&) = delete;
  MappedFile& operator=(const MappedFile&) = delete;
  ~MappedFile();
  std::string_view bytes() const { return {data_, size_}; }

 private:
  const char* data_ = nullptr;
  size_t size_ = 0;
  bool mapped_ = false;
};

// Reads a whole regular file (read_input_file): an unreadable path, a device, FIFO, socket or
// directory is an Io error "path: error: cannot read: <reason>" (nothing is read from it, and a FIFO
// cannot block the open); a file over kMaxInputBytes is a BadInput error.
Result<std::string> read_file(const std::string& path);

// Whether `output` may be written: a path is given, and it is not a symbolic link, a device, a FIFO,
// a directory or a read-only file (each refused rather than replaced by a regular file), nor the
// same file as any of `inputs` (same device and inode: writing would destroy the source).
// write_file_atomic checks all but the inputs; commands call this before any work.
Status check_output(const std::string& output, std::initializer_list<std::string_view> inputs = {});

// check_output for each of a command's outputs (empty ones are options not given: skipped), and no
// two of them the same file: the same path once made absolute and normal, or the same existing
// file through another name. Commands call this once, with every output and every input, before
// any work: "X and Y name the same file" is a usage error, as is an output that is an input.
Status check_outputs(std::span<const std::string> outputs, std::span<const std::string> inputs);

// Writes `bytes` to `path` atomically: a temporary file beside it, flushed, then renamed over the
// target. On any failure the temporary is removed and no file appears at `path`. The temporary's
// name stays within NAME_MAX however long the target's is.
Status write_file_atomic(const std::string& path, std::span<const std::uint8_t> bytes);
// Same, for content given as consecutive pieces (written with writev, never concatenated).
Status write_file_atomic(const std::string& path, std::span<const std::span<const std::uint8_t>> pieces);
Status write_file_atomic(const std::string& path, std::string_view text);

// Several outputs of one command, written all or none (docs/reliability.md): each add() stages a
// temporary beside its target (checked as write_file_atomic does); commit() renames them all into
// place. A failed add, or an OutputSet destroyed before commit, removes every temporary, so no
// output is replaced. (A rename failing part-way through commit, which needs a full disk's worth
// of bad luck after every byte is written, leaves the earlier outputs in place and says which.)
//
// Outputs that a library or a program writes by name (OpenEXR, ffmpeg), and folders of files (bout's
// frames), go through the same set: add_by_name and add_folder stage them, commit() puts them in
// place with the rest, and a failure anywhere leaves none of them.
class OutputSet {
 public:
  OutputSet() = default;
  OutputSet(const OutputSet&) = delete;
  OutputSet& operator=(const OutputSet&) = delete;
  ~OutputSet() { discard(); }
  Status add(const std::string& path, std::string_view bytes);
  // A new, empty temporary beside `path` (checked as add() does; mkstemp: never through a link),
  // for a writer that takes a file name; returns that name. commit() renames it onto `path`.
  Result<std::string> add_by_name(const std::string& path);
  // A folder of outputs: check_output_folder(dir) first, then a fresh private staging folder beside
  // `dir` (mkdtemp, 0700: nobody else can plant a link in it), whose name is returned. Files go in
  // with add_file, or by name (a library that writes by path). commit() moves each into `dir`
  // (creating `dir` when it does not exist; missing parent folders are created here, like mkdir -p),
  // replacing a file of the same name and never following a link; other files in `dir` are kept.
  Result<std::string> add_folder(const std::string& dir);
  // Writes `bytes` as the new file `name` (no '/') in a staging folder that add_folder returned.
  Status add_file(const std::string& staging, const std::string& name, std::string_view bytes);
  Status commit();
  void discard();

  // Streamed outputs (memory independent of their size): open() stages an empty temporary now and
  // returns its number, append() adds bytes to it as the command goes; commit() closes and renames
  // it with the rest. A failed append removes every temporary, as a failed add does.
  Result<size_t> open(const std::string& path);
  Status append(size_t output, std::string_view bytes);

 private:
  std::vector<std::pair<std::string, std::string>> staged_;  // target, temporary
  std::vector<std::pair<std::string, std::string>> folders_;  // target folder, staging folder
  std::vector<std::pair<size_t, int>> streams_;               // open(): index into staged_, descriptor
  Status close_streams();
};

// Whether `dir` may receive the files `names` (an output folder: bout's frames): a path is given;
// `dir` is a directory or does not exist yet (not a link, a file or a device); and each of `names`
// that already exists in it is a writable regular file, not a link, a folder or a device (it will be
// replaced; refused rather than followed).
Status check_output_folder(const std::string& dir, std::span<const std::string> names);

// Lower-case hexadecimal SHA-256 of the bytes.
std::string sha256_hex(std::string_view bytes);

}  // namespace ringside::pipeline
