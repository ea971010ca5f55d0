// The annotation files `ringside sim` and `ringside bout` read, in the runtime's plain structs: a
// profile XML as a BoxerProfile, an intention tree XML as an IntentionTree, a tuning XML as the
// BehaviourTuning and BoutRules, and back again: a profile with the adjustments a learning run
// ended with (--save-adjustments).
#pragma once
#include <string>
#include <vector>

#include "ringside/annotations/annotations.hpp"
#include "ringside/annotations/runtime_forms.hpp"
#include "ringside/behaviour/boxer.hpp"
#include "ringside/core/error.hpp"
#include "ringside/sim/bout.hpp"

namespace ringside::simreport {

// Lints the profile and takes the form lint built (an error stops, at its line:col); `source` receives the file's
// own form when given (the profile's colours, for --save-adjustments).
Result<behaviour::BoxerProfile> load_profile(const std::string& path, pipeline::Profile* source = nullptr);

// The intention tree of `path` (the form lint built), e.g. the shipped annotations/intention_tree.xml.
Result<behaviour::IntentionTree> load_tree(const std::string& path);

// What a tuning file (annotations/tuning.xml, schema tuning.xsd) sets: BoutConfig::tuning and ::rules;
// every number of both structs by its name in the tuning file (runtime_forms.hpp).
using Tuning = pipeline::TuningForm;
using TuningField = pipeline::TuningField;
using pipeline::tuning_fields;
// Lints the tuning file and takes the form lint built (an error stops, at its line:col); the structs
// validate() has the last word.
Result<Tuning> load_tuning(const std::string& path);

// `source` with `learned`'s adjustments (and learning steps, where the file had none), rounded to
// six decimals as the JSON reports are.
pipeline::Profile with_learned_adjustments(const pipeline::Profile& source, const behaviour::BoxerProfile& learned);

}  // namespace ringside::simreport
