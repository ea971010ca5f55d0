#include "ringside/pipeline/file_io.hpp"

#include <openssl/evp.h>
#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <sys/uio.h>
#include <climits>
#include <algorithm>
#include <vector>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <new>
#include <utility>

namespace ringside::pipeline {

Result<MappedFile> MappedFile::open(const std::string& path) {
  int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return Error::io(path, std::string("cannot read: ") + std::strerror(errno));
  struct stat st;
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    int err = S_ISDIR(st.st_mode) ? EISDIR : errno;
    ::close(fd);
    return Error::io(path, std::string("cannot read: ") + std::strerror(err ? err : EINVAL));
  }
  MappedFile f;
  f.size_ = static_cast<size_t>(st.st_size);
  if (f.size_ > 0) {
    void* p = ::mmap(nullptr, f.size_, PROT_READ, MAP_PRIVATE | MAP_POPULATE, fd, 0);
    if (p == MAP_FAILED) {
      int err = errno;
      ::close(fd);
      return Error::io(path, std::string("cannot read: ") + std::strerror(err));
    }
    f.data_ = static_cast<const char*>(p);
    f.mapped_ = true;
  }
  ::close(fd);
  return f;
}

MappedFile::MappedFile(MappedFile&& o) noexcept : data_(o.data_), size_(o.size_), mapped_(o.mapped_) {
  o.data_ = nullptr;
  o.size_ = 0;
  o.mapped_ = false;
}

MappedFile& MappedFile::operator=(MappedFile&& o) noexcept {
  if (this != &o) {
    this->~MappedFile();
    new (this) MappedFile(std::move(o));
  }
  return *this;
}

MappedFile::~MappedFile() {
  if (mapped_) ::munmap(const_cast<char*>(data_), size_);
}

Result<std::string> read_file(const std::string& path) {
  int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return Error::io(path, std::string("cannot read: ") + std::strerror(errno));
  struct stat st;
  if (::fstat(fd, &st) != 0 || S_ISDIR(st.st_mode)) {
    int err = S_ISDIR(st.st_mode) ? EISDIR : errno;
    ::close(fd);
    return Error::io(path, std::string("cannot read: ") + std::strerror(err));
  }
  std::string data;
  // Regular files are read in one go into a buffer of their size; pipes and the like grow as read.
  size_t cap = S_ISREG(st.st_mode) ? static_cast<size_t>(st.st_size) + 1 : (1 << 16);
  data.resize(cap);
  size_t used = 0;
  for (;;) {
    if (used == data.size()) data.resize(data.size() * 2);
    ssize_t n = ::read(fd, data.data() + used, data.size() - used);
    if (n < 0) {
      if (errno == EINTR) continue;
      int err = errno;
      ::close(fd);
      return Error::io(path, std::string("cannot read: ") + std::strerror(err));
    }
    if (n == 0) break;
    used += static_cast<size_t>(n);
  }
  ::close(fd);
  data.resize(used);
  return data;
}

Status check_output(const std::string& output, std::initializer_list<std::string_view> inputs) {
  if (output.empty()) return Error::usage("no output path given (-o is empty)");
  struct stat out {};
  if (::lstat(output.c_str(), &out) != 0) {
    if (errno == ENOENT) return {};  // a new file
    return Error::io(output, std::string("cannot write: ") + std::strerror(errno));
  }
  if (S_ISLNK(out.st_mode)) return Error::usage(output + " is a symbolic link; name the file it points to");
  if (S_ISDIR(out.st_mode)) return Error::usage(output + " is a directory; name a file to write");
  if (!S_ISREG(out.st_mode)) return Error::usage(output + " is not a regular file (a device or FIFO); refusing to replace it");
  if (::access(output.c_str(), W_OK) != 0) return Error::io(output, "cannot write: the file is read-only; refusing to replace it");
  for (auto in : inputs) {
    struct stat st {};
    if (::stat(std::string(in).c_str(), &st) == 0 && st.st_dev == out.st_dev && st.st_ino == out.st_ino)
      return Error::usage(output + " is the input " + std::string(in) + "; writing it would destroy the source: name another output");
  }
  return {};
}

Status write_file_atomic(const std::string& path, std::span<const std::span<const std::uint8_t>> pieces) {
  namespace fs = std::filesystem;
  if (auto st = check_output(path); !st) return st;
  fs::path target(path);
  fs::path dir = target.parent_path().empty() ? fs::path(".") : target.parent_path();
  // ".NAME.XXXXXX.tmp" within NAME_MAX: a long name is cut (the temporary is renamed away anyway).
  std::string base = target.filename().string();
  constexpr size_t kExtra = 1 + 7 + 4;  // ".", ".XXXXXX", ".tmp"
  if (base.size() + kExtra > NAME_MAX) base.resize(NAME_MAX - kExtra);
  std::string tmpl = (dir / ("." + base + ".XXXXXX.tmp")).string();
  int fd = mkstemps(tmpl.data(), 4);
  if (fd < 0) return Error::io(path, std::string("cannot write: ") + std::strerror(errno));
  auto fail = [&](int err) {
    ::close(fd);
    std::remove(tmpl.c_str());
    return Status(Error::io(path, std::string("cannot write: ") + std::strerror(err)));
  };
  // writev in batches of IOV_MAX, resuming after short writes.
  std::vector<iovec> iov;
  iov.reserve(pieces.size());
  for (auto p : pieces)
    if (!p.empty()) iov.push_back({const_cast<std::uint8_t*>(p.data()), p.size()});
  size_t at = 0;
  while (at < iov.size()) {
    int n = static_cast<int>(std::min<size_t>(iov.size() - at, IOV_MAX));
    ssize_t w = ::writev(fd, iov.data() + at, n);
    if (w < 0) {
      if (errno == EINTR) continue;
      return fail(errno);
    }
    size_t left = static_cast<size_t>(w);
    while (at < iov.size() && left >= iov[at].iov_len) left -= iov[at++].iov_len;
    if (left > 0) {
      iov[at].iov_base = static_cast<std::uint8_t*>(iov[at].iov_base) + left;
      iov[at].iov_len -= left;
    }
  }
  // No fsync: the rename is what makes the output all-or-nothing for readers; durability across a
  // power cut is not worth tens of milliseconds on every pipeline stage.
  // mkstemp creates 0600; give the output the usual permissions (subject to the umask).
  mode_t mask = ::umask(0);
  ::umask(mask);
  if (::fchmod(fd, 0666 & ~mask) != 0) return fail(errno);
  if (::close(fd) != 0) {
    int err = errno;
    std::remove(tmpl.c_str());
    return Error::io(path, std::string("cannot write: ") + std::strerror(err));
  }
  if (std::rename(tmpl.c_str(), path.c_str()) != 0) {
    int err = errno;
    std::remove(tmpl.c_str());
    return Error::io(path, std::string("cannot write: ") + std::strerror(err));
  }
  return {};
}

Status write_file_atomic(const std::string& path, std::span<const std::uint8_t> bytes) {
  std::span<const std::uint8_t> one[1] = {bytes};
  return write_file_atomic(path, std::span<const std::span<const std::uint8_t>>(one));
}

Status write_file_atomic(const std::string& path, std::string_view text) {
  return write_file_atomic(
      path, std::span<const std::uint8_t>(reinterpret_cast<const std::uint8_t*>(text.data()),
                                          text.size()));
}

std::string sha256_hex(std::string_view bytes) {
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int len = 0;
  EVP_Digest(bytes.data(), bytes.size(), digest, &len, EVP_sha256(), nullptr);
  static const char* hex = "0123456789abcdef";
  std::string out;
  out.reserve(len * 2);
  for (unsigned i = 0; i < len; ++i) {
    out += hex[digest[i] >> 4];
    out += hex[digest[i] & 15];
  }
  return out;
}

}  // namespace ringside::pipeline
