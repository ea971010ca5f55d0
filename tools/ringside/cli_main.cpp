#include "cli_main.hpp"

#include <malloc.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <exception>
#include <new>

#include "cli_numbers.hpp"

#ifndef RINGSIDE_VERSION
#define RINGSIDE_VERSION "0.0.0"
#endif

namespace ringside::cli {

// A pipeline stage is a short process that allocates and first-touches megabytes; on small VMs the
// 4 KB page faults cost more than the work (docs/ingest.md, "Performance"). So: one heap for all
// threads, freed memory kept for reuse, and the heap grown once and advised to use transparent huge
// pages (2 MB per fault where the kernel allows it; harmless where it does not).
void tune_heap_for_short_process() {
  mallopt(M_MMAP_THRESHOLD, 256 << 20);
  mallopt(M_TRIM_THRESHOLD, 512 << 20);
  mallopt(M_TOP_PAD, 64 << 20);
  mallopt(M_ARENA_MAX, 1);
  void* grow = malloc(32 << 20);  // virtual only: nothing is touched here
  if (!grow) return;
  const uintptr_t page = 4096;
  uintptr_t lo = reinterpret_cast<uintptr_t>(grow) & ~(page - 1);
  uintptr_t hi = reinterpret_cast<uintptr_t>(sbrk(0));
  if (hi > lo) madvise(reinterpret_cast<void*>(lo), hi - lo, MADV_HUGEPAGE);
  free(grow);
}

namespace {

int parse_and_run(int argc, char** argv, std::initializer_list<Registrar> subcommands) {
  CLI::App app{"Ringside: motion-capture asset pipeline and reactive boxer runtime", "ringside"};
  app.set_version_flag("--version", std::string("ringside ") + RINGSIDE_VERSION);
  app.require_subcommand(1);
  app.fallthrough(false);
  int exit = kOk;
  for (Registrar add : subcommands) add(app, exit);
  require_finite_numbers(app);  // NaN and infinity pass CLI11's range checks
  CLI::App* sub = nullptr;
  if (argc > 1)
    for (CLI::App* s : app.get_subcommands([](CLI::App*) { return true; }))
      if (s->get_name() == argv[1]) sub = s;
  if (sub) command_name() = sub->get_name();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
    // Usage errors in the documented shape: what is wrong, the usage line, where help is.
    const std::string who = sub ? "ringside " + sub->get_name() : std::string("ringside");
    std::fprintf(stderr, "%s: error: %s\n", who.c_str(), printable(e.what()).c_str());
    std::fprintf(stderr, "Usage: %s [OPTIONS]%s\nRun '%s --help' for the options.\n", who.c_str(),
                 sub ? "" : " SUBCOMMAND", who.c_str());
    return kUsage;
  } catch (const std::bad_alloc&) {
    // Last resort: every input class known to exhaust memory is refused at its root (docs/reliability.md).
    std::fprintf(stderr, "ringside %s: error: out of memory\n", command_name().c_str());
    return kBadInput;
  } catch (const std::exception& e) {
    // Last resort for a bug: one line and an exit code rather than std::terminate.
    std::fprintf(stderr, "ringside %s: error: internal error: %s (please report it with the input)\n",
                 command_name().c_str(), printable(e.what()).c_str());
    return kBadInput;
  }
  return exit;
}

}  // namespace

int run_main(int argc, char** argv, std::initializer_list<Registrar> subcommands) {
  // Building the subcommands allocates too: out of memory there (a small address-space limit) is
  // one line and an exit code, not std::terminate.
  try {
    return parse_and_run(argc, argv, subcommands);
  } catch (const std::bad_alloc&) {
    std::fputs("ringside: error: out of memory\n", stderr);
    return kBadInput;
  }
}

}  // namespace ringside::cli
