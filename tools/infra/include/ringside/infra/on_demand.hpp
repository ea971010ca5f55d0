// Shared libraries opened on first use instead of at start: a pipeline stage is a short process,
// and the dynamic loader's work for a library a command never calls (libxml2 with ICU, OpenMesh with
// the shared C++ library) costs more than many a command's work (docs/ingest.md, "Start-up").
#pragma once

#include <string>

namespace ringside::pipeline {

struct OnDemandLibrary {
  void* handle = nullptr;  // never closed: the libraries keep global state for the process
  std::string error;       // why it is unusable (not found, a symbol missing); empty when usable

  bool usable() const { return handle && error.empty(); }

  // Resolves `name` into `fn`; the first missing symbol is recorded in `error`.
  template <typename F>
  void resolve(const char* name, F& fn) {
    fn = reinterpret_cast<F>(symbol(name));
  }

 private:
  void* symbol(const char* name);
  std::string file_;
  friend OnDemandLibrary open_on_demand(const std::string& file, const std::string& purpose);
};

// dlopen(file) with its own symbols kept local; `purpose` says in the error what it is needed for.
OnDemandLibrary open_on_demand(const std::string& file, const std::string& purpose);

// `file` in the folder of the running executable (/proc/self/exe): where our own modules lie.
std::string beside_executable(const std::string& file);

}  // namespace ringside::pipeline
