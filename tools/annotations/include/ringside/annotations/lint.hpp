// `ringside lint`: XSD validation (libxml2) then semantic checks of annotation files: the take
// manifest, repertoires, boxer profiles, the intention tree and the tuning (rules: docs/annotations.md).
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "ringside/core/error.hpp"

namespace ringside::pipeline {

struct LintFinding {
  Diagnostic where;
  std::string code;  // stable name of the rule, e.g. "schema", "unknown-take", "missing-action"
};

struct LintResult {
  std::string path;
  std::string kind;  // "takes", "repertoire", "profile", "intentionTree", "tuning" or "" when unknown
  std::vector<LintFinding> findings;
  int errors() const;
  int warnings() const;
};

struct LintOptions {
  bool check_hashes = true;   // hash every take file a manifest or repertoire names
  bool check_coverage = true; // every action the behaviour system needs has a clip
};

// Lints one file. An unreadable file is an Io error; everything else is a finding.
Result<LintResult> lint_file(const std::string& path, const LintOptions& options = {});
nlohmann::json to_json(const std::vector<LintResult>& results);

}  // namespace ringside::pipeline
