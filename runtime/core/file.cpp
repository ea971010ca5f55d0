#include "ringside/core/file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace ringside {

// Opens `path` for reading when it is a regular file within the size limit. Non-blocking, so a FIFO
// cannot hang the open; devices, FIFOs and directories are refused before a byte is read.
Result<int> open_input_file(const std::string& path, size_t& size) {
  int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK | O_NOCTTY);
  if (fd < 0) return Error::io(path, std::string("cannot read: ") + std::strerror(errno));
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    const int err = errno;
    ::close(fd);
    return Error::io(path, std::string("cannot read: ") + std::strerror(err));
  }
  if (!S_ISREG(st.st_mode)) {
    ::close(fd);
    // Exit code 3, as for any file that cannot be read as a file (docs/index.md, exit codes).
    return Error::io(path, S_ISDIR(st.st_mode) ? "cannot read: is a directory, not a file"
                                               : "cannot read: not a regular file (a device, FIFO or socket); name a file");
  }
  if (static_cast<std::uint64_t>(st.st_size) > kMaxInputBytes) {
    ::close(fd);
    return Error::input(path, 0, 0, "is larger than the limit of " + std::to_string(kMaxInputBytes >> 20) +
                                        " MiB for an input file (docs/reliability.md)");
  }
  size = static_cast<size_t>(st.st_size);
  return fd;
}

Result<std::string> read_input_file(const std::string& path) {
  size_t size = 0;
  auto fd = open_input_file(path, size);
  if (!fd) return fd.error();
  std::string data(size, '\0');
  size_t used = 0;
  while (used < size) {  // the size from fstat: a file that grows while read is read as it was
    ssize_t n = ::read(*fd, data.data() + used, size - used);
    if (n < 0) {
      if (errno == EINTR) continue;
      int err = errno;
      ::close(*fd);
      return Error::io(path, std::string("cannot read: ") + std::strerror(err));
    }
    if (n == 0) break;
    used += static_cast<size_t>(n);
  }
  ::close(*fd);
  data.resize(used);
  return data;
}

}  // namespace ringside
