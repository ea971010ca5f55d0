// Whole-file reads, atomic writes and content hashes.
#pragma once

#include <cstdint>
#include <initializer_list>
#include <span>
#include <string>
#include <string_view>

#include "ringside/core/error.hpp"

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

// Reads a whole file; an unreadable path is an Io error "path: error: cannot read: <reason>".
Result<std::string> read_file(const std::string& path);

// Whether `output` may be written: a path is given, and it is not a symbolic link, a device, a FIFO,
// a directory or a read-only file (each refused rather than replaced by a regular file), nor the
// same file as any of `inputs` (same device and inode: writing would destroy the source).
// write_file_atomic checks all but the inputs; commands call this before any work.
Status check_output(const std::string& output, std::initializer_list<std::string_view> inputs = {});

// Writes `bytes` to `path` atomically: a temporary file beside it, flushed, then renamed over the
// target. On any failure the temporary is removed and no file appears at `path`. The temporary's
// name stays within NAME_MAX however long the target's is.
Status write_file_atomic(const std::string& path, std::span<const std::uint8_t> bytes);
// Same, for content given as consecutive pieces (written with writev, never concatenated).
Status write_file_atomic(const std::string& path, std::span<const std::span<const std::uint8_t>> pieces);
Status write_file_atomic(const std::string& path, std::string_view text);

// Lower-case hexadecimal SHA-256 of the bytes.
std::string sha256_hex(std::string_view bytes);

}  // namespace ringside::pipeline
