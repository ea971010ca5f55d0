#include "ringside/infra/file_io.hpp"

#include <openssl/crypto.h>
#include <openssl/evp.h>
#include <dirent.h>
#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <sys/uio.h>
#include <climits>
#include <algorithm>
#include <vector>
#include <unistd.h>
#include <signal.h>
#include <cstdlib>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <new>
#include <utility>

namespace ringside::pipeline {

Result<MappedFile> MappedFile::open(const std::string& path) {
  size_t size = 0;
  auto fd = open_input_file(path, size);
  if (!fd) return fd.error();
  MappedFile f;
  f.size_ = size;
  if (f.size_ > 0) {
    void* p = ::mmap(nullptr, f.size_, PROT_READ, MAP_PRIVATE | MAP_POPULATE, *fd, 0);
    if (p == MAP_FAILED) {
      int err = errno;
      ::close(*fd);
      return Error::io(path, std::string("cannot read: ") + std::strerror(err));
    }
    f.data_ = static_cast<const char*>(p);
    f.mapped_ = true;
  }
  ::close(*fd);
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

Result<std::string> read_file(const std::string& path) { return read_input_file(path); }

namespace {

// Removes ".BASE.PID[.XXXXXX].tmp" files in `dir` whose writer (PID) is no longer running: what a
// run killed between creating its temporary and renaming it left behind. Every write lists the
// output's folder, so the names are compared as readdir gives them (a folder of 400 files took
// 0.9 ms through std::filesystem's per-entry paths, most of a small write).
void remove_stale_temporaries(const std::filesystem::path& dir, const std::string& base) {
  const std::string prefix = "." + base + ".";
  DIR* d = ::opendir(dir.c_str());
  if (!d) return;
  std::vector<std::string> stale;
  while (const dirent* e = ::readdir(d)) {
    const size_t len = std::strlen(e->d_name);
    if (len <= prefix.size() + 4 || std::memcmp(e->d_name, prefix.data(), prefix.size()) != 0 ||
        std::memcmp(e->d_name + len - 4, ".tmp", 4) != 0)
      continue;
    const std::string rest(e->d_name + prefix.size(), len - prefix.size() - 4);
    const size_t digits = rest.find_first_not_of("0123456789");
    if (digits == 0 || (digits != std::string::npos && rest[digits] != '.')) continue;
    const long pid = std::strtol(rest.substr(0, digits).c_str(), nullptr, 10);
    if (pid > 0 && pid != ::getpid() && ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH)
      stale.emplace_back(e->d_name, len);
  }
  ::closedir(d);
  std::error_code ec;
  for (const auto& name : stale)
    std::filesystem::remove_all(dir / name, ec);  // (a staging folder of add_folder too; a link is removed, not followed)
}

// The name part of `target`'s temporaries: its file name, cut so that ".BASE.PID.XXXXXX.tmp" fits
// within NAME_MAX.
std::string temporary_base(const std::filesystem::path& target, const std::string& pid) {
  std::string base = target.filename().string();
  const size_t extra = 1 + 1 + pid.size() + 7 + 4;  // ".", ".PID", ".XXXXXX", ".tmp"
  if (base.size() + extra > NAME_MAX) base.resize(NAME_MAX - extra);
  return base;
}

std::filesystem::path folder_of(const std::filesystem::path& target) {
  return target.parent_path().empty() ? std::filesystem::path(".") : target.parent_path();
}

// An existing output must be a writable regular file: anything else is refused, never replaced.
Status refuse_existing(const std::string& output, const struct stat& out) {
  if (S_ISLNK(out.st_mode)) return Error::usage(output, "is a symbolic link; name the file it points to");
  if (S_ISDIR(out.st_mode)) return Error::usage(output, "is a directory; name a file to write");
  if (!S_ISREG(out.st_mode)) return Error::usage(output, "is not a regular file (a device or FIFO); refusing to replace it");
  // The mode bits, not access(2) alone: as root access() grants writing a 0444 file.
  if ((out.st_mode & 0222) == 0 || ::access(output.c_str(), W_OK) != 0)
    return Error::io(output, "cannot write: the file is read-only; refusing to replace it");
  return {};
}

}  // namespace

Status check_output(const std::string& output, std::initializer_list<std::string_view> inputs) {
  if (output.empty()) return Error::usage("the output path is empty (-o \"\"); name a file to write");
  struct stat out {};
  if (::lstat(output.c_str(), &out) != 0) {
    if (errno == ENOENT) {  // a new file (a killed run may still have left its temporary)
      remove_stale_temporaries(folder_of(output), temporary_base(output, std::to_string(::getpid())));
      return {};
    }
    return Error::io(output, std::string("cannot write: ") + std::strerror(errno));
  }
  if (auto st = refuse_existing(output, out); !st) return st;
  for (auto in : inputs) {
    struct stat st {};
    if (::stat(std::string(in).c_str(), &st) == 0 && st.st_dev == out.st_dev && st.st_ino == out.st_ino)
      return Error::usage(output, "is the same file as the input " + std::string(in) + "; writing it would destroy the source: name another output");
  }
  // What a killed run left behind goes as soon as the next run starts (docs/reliability.md).
  remove_stale_temporaries(folder_of(output), temporary_base(output, std::to_string(::getpid())));
  return {};
}

Status check_outputs(std::span<const std::string> outputs, std::span<const std::string> inputs) {
  namespace fs = std::filesystem;
  struct Seen {
    const std::string* path;
    fs::path normal;
    struct stat st {};
    bool exists = false;
  };
  std::vector<Seen> seen;
  for (const auto& out : outputs) {
    if (out.empty()) continue;
    for (const auto& in : inputs) {
      if (in.empty()) continue;
      if (auto st = check_output(out, {in}); !st) return st;
    }
    if (auto st = check_output(out); !st) return st;
    std::error_code ec;
    Seen s{&out, fs::absolute(out, ec).lexically_normal()};
    s.exists = ::stat(out.c_str(), &s.st) == 0;
    for (const auto& other : seen)
      if (other.normal == s.normal || (s.exists && other.exists && other.st.st_dev == s.st.st_dev && other.st.st_ino == s.st.st_ino))
        return Error::usage(out, "and " + *other.path + " name the same file: one output would be lost; name two files");
    seen.push_back(std::move(s));
  }
  return {};
}

// Writes `pieces` to a new temporary beside `path` and returns its name; nothing is left behind on
// failure.
Result<std::string> stage_temporary(const std::string& path, std::span<const std::span<const std::uint8_t>> pieces) {
  namespace fs = std::filesystem;
  if (auto st = check_output(path); !st) return st.error();
  fs::path target(path);
  fs::path dir = folder_of(target);
  // ".NAME.PID.XXXXXX.tmp" within NAME_MAX: a long name is cut (the temporary is renamed away
  // anyway). The PID lets a later run remove what a killed one left behind.
  const std::string pid = std::to_string(::getpid());
  const std::string base = temporary_base(target, pid);
  std::string tmpl = (dir / ("." + base + "." + pid + ".XXXXXX.tmp")).string();
  int fd = mkstemps(tmpl.data(), 4);
  if (fd < 0) return Error::io(path, std::string("cannot write: ") + std::strerror(errno));
  auto fail = [&](int err) -> Error {
    ::close(fd);
    std::remove(tmpl.c_str());
    return Error::io(path, std::string("cannot write: ") + std::strerror(err));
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
  return tmpl;
}

Status write_file_atomic(const std::string& path, std::span<const std::span<const std::uint8_t>> pieces) {
  auto tmp = stage_temporary(path, pieces);
  if (!tmp) return tmp.error();
  if (std::rename(tmp->c_str(), path.c_str()) != 0) {
    int err = errno;
    std::remove(tmp->c_str());
    return Error::io(path, std::string("cannot write: ") + std::strerror(err));
  }
  return {};
}

Status OutputSet::add(const std::string& path, std::string_view bytes) {
  std::span<const std::uint8_t> one[1] = {
      std::span<const std::uint8_t>(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size())};
  auto tmp = stage_temporary(path, std::span<const std::span<const std::uint8_t>>(one));
  if (!tmp) {
    discard();
    return tmp.error();
  }
  staged_.push_back({path, std::move(tmp).value()});
  return {};
}

Status OutputSet::commit() {
  if (auto st = close_streams(); !st) return st;
  namespace fs = std::filesystem;
  // Folders first: their many renames are the likelier to fail, and then no other output is replaced.
  while (!folders_.empty()) {
    const auto [dir, staging] = folders_.back();
    struct stat st {};
    if (::lstat(dir.c_str(), &st) != 0 && errno == ENOENT) {
      if (::rename(staging.c_str(), dir.c_str()) != 0) {
        const int err = errno;
        discard();
        return Error::io(dir, std::string("cannot write: ") + std::strerror(err));
      }
    } else {
      if (auto ok = check_output_folder(dir, {}); !ok) {  // changed since the check: still never through a link
        discard();
        return ok;
      }
      std::error_code ec;
      std::vector<std::string> names;
      for (const auto& e : fs::directory_iterator(staging, ec)) names.push_back(e.path().filename().string());
      std::sort(names.begin(), names.end());
      for (const auto& n : names) {
        const std::string to = (fs::path(dir) / n).string();
        // rename(2) replaces a link or a file at `to` itself; it never writes through it.
        if (::rename((staging + "/" + n).c_str(), to.c_str()) != 0) {
          const int err = errno;
          discard();
          return Error::io(to, std::string("cannot write: ") + std::strerror(err));
        }
      }
      ::rmdir(staging.c_str());
    }
    folders_.pop_back();
  }
  for (size_t i = 0; i < staged_.size(); ++i)
    if (std::rename(staged_[i].second.c_str(), staged_[i].first.c_str()) != 0) {
      const int err = errno;
      const std::string failed = staged_[i].first;
      staged_.erase(staged_.begin(), staged_.begin() + static_cast<long>(i));  // those are in place now
      discard();
      return Error::io(failed, std::string("cannot write: ") + std::strerror(err));
    }
  staged_.clear();
  return {};
}

Result<std::string> OutputSet::add_by_name(const std::string& path) {
  auto tmp = stage_temporary(path, {});
  if (!tmp) {
    discard();
    return tmp.error();
  }
  staged_.push_back({path, tmp.value()});
  return tmp;
}

Status check_output_folder(const std::string& dir, std::span<const std::string> names) {
  if (dir.empty()) return Error::usage("the output folder is empty (--out \"\"); name a folder to write");
  struct stat st {};
  if (::lstat(dir.c_str(), &st) != 0) {
    if (errno == ENOENT) return {};  // made by commit()
    return Error::io(dir, std::string("cannot write: ") + std::strerror(errno));
  }
  if (S_ISLNK(st.st_mode)) return Error::usage(dir, "is a symbolic link; name the folder it points to");
  if (!S_ISDIR(st.st_mode)) return Error::usage(dir, "is not a folder; name a folder for the files");
  if (::access(dir.c_str(), W_OK | X_OK) != 0) return Error::io(dir, std::string("cannot write: ") + std::strerror(errno));
  for (const auto& name : names) {
    const std::string path = (std::filesystem::path(dir) / name).string();
    struct stat f {};
    if (::lstat(path.c_str(), &f) != 0) {
      if (errno == ENOENT) continue;
      return Error::io(path, std::string("cannot write: ") + std::strerror(errno));
    }
    if (auto refused = refuse_existing(path, f); !refused) return refused;
  }
  return {};
}

Result<std::string> OutputSet::add_folder(const std::string& dir) {
  namespace fs = std::filesystem;
  auto fail = [&](Error e) -> Result<std::string> {
    discard();
    return e;
  };
  if (auto st = check_output_folder(dir, {}); !st) return fail(st.error());
  const fs::path target = fs::path(dir).lexically_normal();
  const fs::path name = target.has_filename() ? target.filename() : target.parent_path().filename();
  fs::path parent = folder_of(target.has_filename() ? target : target.parent_path());
  std::error_code ec;
  fs::create_directories(parent, ec);
  if (ec) return fail(Error::io(dir, "cannot create its parent folder: " + ec.message()));
  const std::string pid = std::to_string(::getpid());
  const std::string base = temporary_base(name.empty() ? fs::path("frames") : name, pid);
  remove_stale_temporaries(parent, base);
  std::string tmpl = (parent / ("." + base + "." + pid + ".XXXXXX")).string();
  if (::mkdtemp(tmpl.data()) == nullptr) return fail(Error::io(dir, std::string("cannot write: ") + std::strerror(errno)));
  // The ".tmp" ending (after mkdtemp's six characters) marks it as ours for remove_stale_temporaries.
  const std::string staging = tmpl + ".tmp";
  if (::rename(tmpl.c_str(), staging.c_str()) != 0) {
    const int err = errno;
    ::rmdir(tmpl.c_str());
    return fail(Error::io(dir, std::string("cannot write: ") + std::strerror(err)));
  }
  folders_.push_back({dir, staging});
  return staging;
}

Status OutputSet::add_file(const std::string& staging, const std::string& name, std::string_view bytes) {
  const bool ours = std::any_of(folders_.begin(), folders_.end(), [&](const auto& f) { return f.second == staging; });
  if (!ours || name.empty() || name.find('/') != std::string::npos || name == "." || name == "..")
    return Error::usage(staging + "/" + name, "is not a file name in a staging folder of this output set");
  const std::string path = staging + "/" + name;
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
  auto fail = [&](int err) -> Status {
    if (fd >= 0) ::close(fd);
    if (err != EEXIST) std::remove(path.c_str());
    discard();
    return Error::io(path, std::string("cannot write: ") + std::strerror(err));
  };
  if (fd < 0) return fail(errno);
  for (size_t at = 0; at < bytes.size();) {
    const ssize_t w = ::write(fd, bytes.data() + at, bytes.size() - at);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) return fail(w < 0 ? errno : EIO);
    at += static_cast<size_t>(w);
  }
  if (::close(fd) != 0) {
    const int err = errno;
    std::remove(path.c_str());
    discard();
    return Error::io(path, std::string("cannot write: ") + std::strerror(err));
  }
  return {};
}

void OutputSet::discard() {
  for (const auto& [index, fd] : streams_) ::close(fd);
  streams_.clear();
  for (const auto& [target, tmp] : staged_) std::remove(tmp.c_str());
  staged_.clear();
  std::error_code ec;
  for (const auto& [target, staging] : folders_) std::filesystem::remove_all(staging, ec);
  folders_.clear();
}

// ---- OutputSet's streamed outputs ----
Result<size_t> OutputSet::open(const std::string& path) {
  auto tmp = stage_temporary(path, {});
  if (!tmp) {
    discard();
    return tmp.error();
  }
  const int fd = ::open(tmp->c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
  staged_.push_back({path, std::move(tmp).value()});
  if (fd < 0) {
    const int err = errno;
    discard();
    return Error::io(path, std::string("cannot write: ") + std::strerror(err));
  }
  streams_.push_back({staged_.size() - 1, fd});
  return staged_.size() - 1;
}

Status OutputSet::append(size_t output, std::string_view bytes) {
  auto it = std::find_if(streams_.begin(), streams_.end(), [&](const auto& s) { return s.first == output; });
  if (it == streams_.end()) return Error::io(std::to_string(output), "cannot write: not an output that OutputSet::open returned");
  const int fd = it->second;
  while (!bytes.empty()) {
    const ssize_t w = ::write(fd, bytes.data(), bytes.size());
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) {
      const int err = w < 0 ? errno : ENOSPC;
      const std::string target = staged_[output].first;
      discard();
      return Error::io(target, std::string("cannot write: ") + std::strerror(err));
    }
    bytes.remove_prefix(static_cast<size_t>(w));
  }
  return {};
}

Status OutputSet::close_streams() {
  for (size_t k = 0; k < streams_.size(); ++k)
    if (::close(streams_[k].second) != 0) {
      const int err = errno;
      const std::string target = staged_[streams_[k].first].first;
      streams_.erase(streams_.begin(), streams_.begin() + static_cast<std::ptrdiff_t>(k) + 1);  // closed already
      discard();
      return Error::io(target, std::string("cannot write: ") + std::strerror(err));
    }
  streams_.clear();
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
  // OpenSSL 3 reads and parses its configuration file on first use (about 1 ms, here on the hash
  // thread that ingest waits for); a digest needs none of it.
  static const bool initialised = OPENSSL_init_crypto(OPENSSL_INIT_NO_LOAD_CONFIG, nullptr) == 1;
  (void)initialised;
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
