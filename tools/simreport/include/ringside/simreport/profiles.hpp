// The annotation files `ringside sim` and `ringside bout` read, in the runtime's plain structs: a
// profile XML as a BoxerProfile, an intention tree XML as an IntentionTree, and back again: a
// profile with the adjustments a learning run ended with (--save-adjustments).
#pragma once
#include <string>

#include "ringside/annotations/annotations.hpp"
#include "ringside/behaviour/boxer.hpp"
#include "ringside/core/error.hpp"

namespace ringside::simreport {

// Lints the profile (an error stops, with its line), then converts it; `source` receives the file's
// own form when given (the profile's colours, for --save-adjustments).
Result<behaviour::BoxerProfile> load_profile(const std::string& path, pipeline::Profile* source = nullptr);

// The intention tree of `path`; an empty path gives the reconstructed default tree.
Result<behaviour::IntentionTree> load_tree(const std::string& path);

// `source` with `learned`'s adjustments (and learning steps, where the file had none), rounded to
// six decimals as the JSON reports are.
pipeline::Profile with_learned_adjustments(const pipeline::Profile& source, const behaviour::BoxerProfile& learned);

}  // namespace ringside::simreport
