// Profiles, intention trees and tunings in the runtime's structs, built by the one code path that
// `ringside lint` and the loaders of `sim` and `bout` share (lint_file's `forms`): every rule the
// runtime's validate() applies is checked here at the line:col it concerns, and validate() itself has
// the last word, so a file lint passes is one the runtime accepts (docs/reliability.md).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "ringside/annotations/annotations.hpp"
#include "ringside/annotations/lint.hpp"
#include "ringside/behaviour/boxer.hpp"
#include "ringside/behaviour/intention.hpp"
#include "ringside/behaviour/tuning.hpp"
#include "ringside/sim/bout.hpp"

namespace ringside::pipeline {

struct ProfileForm {
  Profile source;  // the file's own form (colours, for --save-adjustments)
  behaviour::BoxerProfile boxer;
};

// What a tuning file sets: BoutConfig::tuning and ::rules.
struct TuningForm {
  behaviour::BehaviourTuning behaviour;
  sim::BoutRules rules;
};
// Every number of both structs by its name in the tuning file (TuningValue::name); one of `f` and
// `i` is set.
struct TuningField {
  const char* name;
  float* f = nullptr;
  int* i = nullptr;
};
std::vector<TuningField> tuning_fields(TuningForm& t);

// The forms lint_file built; the one of the file's kind is set when the file had no error.
struct RuntimeForms {
  std::optional<ProfileForm> profile;
  std::optional<behaviour::IntentionTree> tree;
  std::optional<TuningForm> tuning;
};

// Each builds from a schema-valid document and appends a finding per broken rule.
ProfileForm build_profile(const XmlDocument& doc, std::vector<LintFinding>& findings);
behaviour::IntentionTree build_intention_tree(const XmlDocument& doc, std::vector<LintFinding>& findings);
TuningForm build_tuning(const XmlDocument& doc, std::vector<LintFinding>& findings);

}  // namespace ringside::pipeline
