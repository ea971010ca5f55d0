// ringside lint FILE.xml... [--json]
#include <algorithm>
#include <cstdio>
#include <string>

#include "cli.hpp"
#include "ringside/annotations/lint.hpp"

namespace ringside::cli {

namespace {

struct LintArgs {
  std::vector<std::string> files;
  bool json = false, no_hashes = false, no_coverage = false;
};

int run_lint(const LintArgs& a) {
  using namespace ringside::pipeline;
  LintOptions opt;
  opt.check_hashes = !a.no_hashes;
  opt.check_coverage = !a.no_coverage;
  std::vector<LintResult> results;
  int errors = 0, warnings = 0;
  int worst = kOk, unread = 0;
  for (const auto& f : a.files) {
    auto r = lint_file(f, opt);
    if (!r) {
      worst = std::max(worst, report(r.error()));
      ++unread;
      continue;
    }
    if (!a.json)
      for (const auto& x : r->findings) report(x.where);
    errors += r->errors();
    warnings += r->warnings();
    results.push_back(std::move(r).value());
  }
  if (a.json) std::printf("%s\n", to_json(results).dump(2, ' ', false, nlohmann::json::error_handler_t::replace).c_str());
  else
    // Counts what was asked, not only what could be read: "2 files, 1 unreadable, 0 errors".
    std::fprintf(stderr, "lint: %zu file%s, %s%d error%s, %d warning%s\n", a.files.size(), a.files.size() == 1 ? "" : "s",
                 unread ? (std::to_string(unread) + " unreadable, ").c_str() : "", errors, errors == 1 ? "" : "s",
                 warnings, warnings == 1 ? "" : "s");
  if (errors > 0) worst = std::max(worst, static_cast<int>(kBadInput));
  return worst;
}

}  // namespace

void add_lint(CLI::App& app, int& exit) {
  auto args = std::make_shared<LintArgs>();
  auto* cmd = app.add_subcommand("lint", "Validate annotation XML (manifest, repertoire, profile, intention tree)");
  cmd->add_option("files", args->files, "XML files to check; the kind is told by the root element")->required();
  cmd->add_flag("--json", args->json, "print the findings as JSON on stdout instead of text on stderr");
  cmd->add_flag("--no-hashes", args->no_hashes, "do not hash the take files the annotations name");
  cmd->add_flag("--no-coverage", args->no_coverage, "do not require a clip for every action the behaviour system needs");
  cmd->footer("Exit codes: 0 no errors (warnings allowed), 1 errors found, 2 bad usage, 3 unreadable file.\n"
              "Example: ringside lint annotations/profiles/*.xml annotations/intention_tree.xml assets_raw/takes.xml");
  cmd->callback([args, &exit] { exit = run_lint(*args); });
}

}  // namespace ringside::cli
