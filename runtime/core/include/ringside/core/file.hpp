// Reading input files safely: regular files only, opened without blocking, within a size limit.
// Shared by the runtime's loaders and the pipeline (docs/reliability.md).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "ringside/core/error.hpp"

namespace ringside {

// The largest input file any Ringside reader accepts: far above any real take or asset, low enough
// that a hostile size is refused before memory is committed to it.
inline constexpr std::uint64_t kMaxInputBytes = std::uint64_t(1) << 30;

// Opens `path` read-only when it is a regular file of at most kMaxInputBytes and returns the
// descriptor (the caller closes it) and its size. Non-blocking, so a FIFO cannot hang the open; a
// device, FIFO, socket or directory is refused before a byte is read. Every such refusal is an Io
// error "path: error: cannot read: <reason>" (exit code 3); a file over the limit is BadInput.
Result<int> open_input_file(const std::string& path, size_t& size);

// The whole of a file opened as above (the size fstat gave: a file growing while read is read as
// it was).
Result<std::string> read_input_file(const std::string& path);

}  // namespace ringside
