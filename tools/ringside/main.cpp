// ringside: the command-line front end. Argument parsing only; the work is in the libraries.
#include <malloc.h>

#include "cli.hpp"

#ifndef RINGSIDE_VERSION
#define RINGSIDE_VERSION "0.0.0"
#endif

int main(int argc, char** argv) {
  // Keep freed memory in the heap for reuse instead of returning it to the kernel: stages free and
  // allocate megabyte buffers in turn, and fresh pages cost more than the work on small VMs.
  mallopt(M_MMAP_THRESHOLD, 256 << 20);
  mallopt(M_TRIM_THRESHOLD, 512 << 20);
  CLI::App app{"Ringside: motion-capture asset pipeline and reactive boxer runtime", "ringside"};
  app.set_version_flag("--version", std::string("ringside ") + RINGSIDE_VERSION);
  app.require_subcommand(1);
  app.fallthrough(false);
  int exit = ringside::cli::kOk;
  ringside::cli::add_ingest(app, exit);
  ringside::cli::add_inspect(app, exit);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int code = app.exit(e);
    return code == 0 ? 0 : ringside::cli::kUsage;
  }
  return exit;
}
