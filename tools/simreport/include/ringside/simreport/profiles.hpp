// The annotation files `ringside sim` and `ringside bout` read, in the runtime's plain structs: a
// profile XML as a BoxerProfile, an intention tree XML as an IntentionTree, a tuning XML as the
// BehaviourTuning and BoutRules, and back again: a profile with the adjustments a learning run
// ended with (--save-adjustments).
#pragma once
#include <string>
#include <vector>

#include "ringside/annotations/annotations.hpp"
#include "ringside/behaviour/boxer.hpp"
#include "ringside/core/error.hpp"
#include "ringside/sim/bout.hpp"

namespace ringside::simreport {

// Lints the profile (an error stops, with its line), then converts it; `source` receives the file's
// own form when given (the profile's colours, for --save-adjustments).
Result<behaviour::BoxerProfile> load_profile(const std::string& path, pipeline::Profile* source = nullptr);

// The intention tree of `path` (linted first), e.g. the shipped annotations/intention_tree.xml.
Result<behaviour::IntentionTree> load_tree(const std::string& path);

// What a tuning file (annotations/tuning.xml, schema tuning.xsd) sets: BoutConfig::tuning and ::rules.
struct Tuning {
  behaviour::BehaviourTuning behaviour;
  sim::BoutRules rules;
};
// Every number of both structs by its name in the tuning file (pipeline::TuningValue::name); one of
// `f` and `i` is set.
struct TuningField {
  const char* name;
  float* f = nullptr;
  int* i = nullptr;
};
std::vector<TuningField> tuning_fields(Tuning& t);
// Lints the tuning file (an error stops, with its line), then reads every field; the structs'
// validate() has the last word.
Result<Tuning> load_tuning(const std::string& path);

// `source` with `learned`'s adjustments (and learning steps, where the file had none), rounded to
// six decimals as the JSON reports are.
pipeline::Profile with_learned_adjustments(const pipeline::Profile& source, const behaviour::BoxerProfile& learned);

}  // namespace ringside::simreport
