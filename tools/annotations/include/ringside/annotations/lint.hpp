// `ringside lint`: XSD validation (libxml2) then semantic checks of annotation files: the take
// manifest, repertoires, boxer profiles, the intention tree and the tuning (rules: docs/annotations.md).
#pragma once

#include <optional>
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

struct RuntimeForms;  // runtime_forms.hpp

// Lints one file. An unreadable file is an Io error; everything else is a finding. A profile, tree
// or tuning without errors is also built into `forms` when given: the loaders use what lint checked.
Result<LintResult> lint_file(const std::string& path, const LintOptions& options = {}, RuntimeForms* forms = nullptr);

// Why a command cannot load a file linted as `result` as a `kind` ("profile", ...; `what`: "a
// profile"), or nothing: a file that did not parse or has no known root gives that error at its
// line:col; one of another kind says so; else the first error finding.
std::optional<Diagnostic> load_refusal(const LintResult& result, const std::string& kind, const std::string& what);
nlohmann::json to_json(const std::vector<LintResult>& results);

}  // namespace ringside::pipeline
