// ringside: the command-line front end. Registers the subcommands (one cmd_*.cpp each) and hands
// `ringside bout` to the viewer executable beside it, so that no other command loads OpenGL, EGL,
// GLFW, ImGui or OpenEXR at start (docs/ingest.md, "Start-up"); the work is in the libraries.
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "cli_main.hpp"

namespace {

using namespace ringside::cli;

#ifdef RINGSIDE_HAVE_VIEWER
// Replaces this process with `ringside-bout` from this executable's folder, with the arguments after
// `bout`; the viewer parses them as `ringside bout` does, so messages and exit codes are the same.
int run_viewer(int argc, char** argv) {
  char self[PATH_MAX];
  const ssize_t n = readlink("/proc/self/exe", self, sizeof self - 1);
  std::string path = n > 0 ? std::string(self, static_cast<size_t>(n)) : std::string(argv[0]);
  const size_t slash = path.rfind('/');
  path = (slash == std::string::npos ? std::string(".") : path.substr(0, slash)) + "/" + kViewerExecutable;
  std::vector<char*> args{path.data()};
  for (int i = 2; i < argc; ++i) args.push_back(argv[i]);
  args.push_back(nullptr);
  std::fflush(nullptr);
  execv(path.c_str(), args.data());
  const int err = errno;
  std::fprintf(stderr,
               "ringside bout: error: cannot run the viewer %s: %s (it is built beside ringside: "
               "cmake --build build --target %s)\n",
               ringside::printable(path).c_str(), std::strerror(err), kViewerExecutable);
  return kIo;
}

// `bout` in `ringside --help`; its options are the viewer's (`ringside bout --help`).
void add_bout_entry(CLI::App& app, int&) { app.add_subcommand("bout", kBoutSummary); }
#endif

}  // namespace

int main(int argc, char** argv) {
#ifdef RINGSIDE_HAVE_VIEWER
  if (argc > 1 && std::strcmp(argv[1], "bout") == 0) return run_viewer(argc, argv);
#endif
  tune_heap_for_short_process();
  return run_main(argc, argv, {
      add_ingest, add_clean, add_inspect, add_lint, add_sheet, add_plot, add_segment, add_simplify,
      add_error, add_retarget, add_pack, add_render, add_sim,
#ifdef RINGSIDE_HAVE_VIEWER
      add_bout_entry,
#endif
  });
}
