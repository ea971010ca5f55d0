// ringside-bout: the bout viewer's executable, run by `ringside bout` (or directly, with the same
// options). The only one that links OpenGL, EGL, GLFW, ImGui and OpenEXR (docs/viewer.md).
#include <vector>

#include "cli_main.hpp"

int main(int argc, char** argv) {
  using namespace ringside::cli;
  tune_heap_for_short_process();
  // Parsed as `ringside bout ARGS...`, so help, usage errors and messages read as they always have.
  static char program[] = "ringside", command[] = "bout";
  std::vector<char*> args{program, command};
  for (int i = 1; i < argc; ++i) args.push_back(argv[i]);
  args.push_back(nullptr);
  return run_main(static_cast<int>(args.size()) - 1, args.data(), {add_bout});
}
