// The JSON reports of `ringside sim`: a bout's record, the overall summary (computed from the
// records only, so merged shards summarise exactly as one run does), an event log line, and the
// merging of shards (docs/sim.md).
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "ringside/core/error.hpp"
#include "ringside/sim/bout.hpp"

namespace ringside::simreport {

// Values in the reports are rounded to six decimals, so the JSON is stable across platforms.
double round6(double v);

const char* corner_name(int corner);  // "red" or "blue"

// One bout's record in "perBout"; `motion` adds the motion quality measures.
nlohmann::json bout_json(int index, std::uint64_t seed, const sim::BoutResult& result, bool learn, bool motion);

// Tags a bout record with the performer each corner played ("red"/"blue" . "performer"); the
// summary of tagged records adds "byPerformer" (corners played, wins, totals per performer id).
// `ringside sim` tags them when the asset has more than one performer.
void tag_performers(nlohmann::json& record, const std::array<std::string, 2>& performers);

// The "summary" of a list of bout records.
nlohmann::json summarize(const nlohmann::json& bouts);

// One event of bout `bout` as a --log line's JSON object (clip names from `animation`: the set of
// the event's boxer).
nlohmann::json event_json(const sim::BoutEvent& event, int bout, const anim::AnimationSet& animation);

// The --json outputs of shards merged into exactly what one unsharded run writes: the same config
// (less "shard"), every bout once, 0 .. bouts-1 all present.
Result<nlohmann::json> merge_shards(const std::vector<std::string>& paths);

// The report as written: two-space indented JSON and a newline.
std::string report_text(const nlohmann::json& report);

}  // namespace ringside::simreport
