// Shared plumbing for the ringside subcommands: exit codes and diagnostics (docs/index.md).
#pragma once

#include <CLI/CLI.hpp>

#include <cstdio>
#include <string>

#include "ringside/core/error.hpp"

namespace ringside::cli {

enum Exit : int { kOk = 0, kBadInput = 1, kUsage = 2, kIo = 3 };

inline int exit_code(const Error& e) { return static_cast<int>(e.kind); }

// The subcommand being run ("ingest", ...), set by main before parsing: errors that name no file
// are prefixed "ringside ingest: error: ..." (docs/index.md, "Diagnostics").
inline std::string& command_name() {
  static std::string name;
  return name;
}

inline void report(const Diagnostic& d) {
  const std::string text = d.format();
  if (d.path.empty() && !command_name().empty())
    std::fprintf(stderr, "ringside %s: %s\n", command_name().c_str(), text.c_str());
  else
    std::fprintf(stderr, "%s\n", text.c_str());
}

// Prints an error as "path:line:col: error: message" (or "ringside CMD: error: message" when it
// names no file) to stderr and returns its exit code.
inline int report(const Error& e) {
  report(e.where);
  return exit_code(e);
}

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
void add_retarget(CLI::App& app, int& exit);
void add_pack(CLI::App& app, int& exit);
void add_render(CLI::App& app, int& exit);
void add_sim(CLI::App& app, int& exit);
void add_bout(CLI::App& app, int& exit);  // with the viewer (RINGSIDE_BUILD_VIEWER)

}  // namespace ringside::cli
