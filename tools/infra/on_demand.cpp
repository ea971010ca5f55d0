#include "ringside/infra/on_demand.hpp"

#include <dlfcn.h>
#include <unistd.h>

#include <climits>

namespace ringside::pipeline {

void* OnDemandLibrary::symbol(const char* name) {
  void* p = handle ? dlsym(handle, name) : nullptr;
  if (!p && error.empty()) error = file_ + " has no symbol " + name + " (a different version?)";
  return p;
}

OnDemandLibrary open_on_demand(const std::string& file, const std::string& purpose) {
  OnDemandLibrary lib;
  lib.file_ = file;
  lib.handle = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!lib.handle) {
    const char* why = dlerror();
    lib.error = "cannot load " + file + ", " + purpose + ": " + (why ? why : "not found");
  }
  return lib;
}

std::string beside_executable(const std::string& file) {
  char self[PATH_MAX];
  const ssize_t n = readlink("/proc/self/exe", self, sizeof self - 1);
  if (n <= 0) return file;
  std::string path(self, static_cast<size_t>(n));
  const size_t slash = path.rfind('/');
  return (slash == std::string::npos ? std::string(".") : path.substr(0, slash)) + "/" + file;
}

}  // namespace ringside::pipeline
