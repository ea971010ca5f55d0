// The front end shared by the two executables, `ringside` (the pipeline and sim) and `ringside-bout`
// (the viewer, which alone links OpenGL, EGL, GLFW, ImGui and OpenEXR): the heap tuning for a short
// process, parsing, and the documented messages and exit codes for usage errors and last resorts.
#pragma once

#include <initializer_list>

#include "cli.hpp"

namespace ringside::cli {

using Registrar = void (*)(CLI::App& app, int& exit);

// One heap for all threads, grown once and advised to use transparent huge pages (docs/ingest.md).
void tune_heap_for_short_process();

// Builds `ringside` with the given subcommands, parses argv and runs the chosen one; returns the
// exit code. Out of memory while building or parsing is one line and exit 1, not std::terminate.
int run_main(int argc, char** argv, std::initializer_list<Registrar> subcommands);

// `ringside bout`'s one-line summary, shown by `ringside --help` and by the viewer's own help.
inline constexpr const char* kBoutSummary =
    "The bout viewer: two reactive boxers in the ring (a window, or headless frames)";

// The viewer executable's file name; it lies beside `ringside`, which runs it for `ringside bout`.
inline constexpr const char* kViewerExecutable = "ringside-bout";

}  // namespace ringside::cli
