// Shared plumbing for the ringside subcommands: exit codes and diagnostics (docs/index.md).
#pragma once

#include <CLI/CLI.hpp>

#include <cstdio>
#include <string>

#include "ringside/core/error.hpp"

namespace ringside::cli {

enum Exit : int { kOk = 0, kBadInput = 1, kUsage = 2, kIo = 3 };

inline int exit_code(const Error& e) { return static_cast<int>(e.kind); }

// Prints an error as "path:line:col: error: message" to stderr and returns its exit code.
inline int report(const Error& e) {
  std::fprintf(stderr, "%s\n", e.format().c_str());
  return exit_code(e);
}

inline void report(const Diagnostic& d) { std::fprintf(stderr, "%s\n", d.format().c_str()); }

// Each subcommand registers itself and stores its exit code in `exit` when it runs.
void add_ingest(CLI::App& app, int& exit);
void add_clean(CLI::App& app, int& exit);
void add_inspect(CLI::App& app, int& exit);
void add_lint(CLI::App& app, int& exit);
void add_sheet(CLI::App& app, int& exit);
void add_plot(CLI::App& app, int& exit);
void add_segment(CLI::App& app, int& exit);
void add_simplify(CLI::App& app, int& exit);
void add_error(CLI::App& app, int& exit);
void add_pack(CLI::App& app, int& exit);
void add_render(CLI::App& app, int& exit);
void add_sim(CLI::App& app, int& exit);
void add_bout(CLI::App& app, int& exit);  // with the viewer (RINGSIDE_BUILD_VIEWER)

}  // namespace ringside::cli
