// The JSON reports of `ringside sim`: a bout's record, the overall summary (computed from the
// records only, so merged shards summarise exactly as one run does), an event log line, and the
// merging of shards (docs/sim.md).
#pragma once
#include <array>
#include <cstdint>
#include <functional>
#include <string_view>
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

// The same summary accumulated record by record, in bout order, so that a run keeps no records:
// `bouts` is how many will be added (the means divide by it). result() is summarize() of them.
class SummaryBuilder {
 public:
  explicit SummaryBuilder(size_t bouts);
  void add(const nlohmann::json& record);
  nlohmann::json result() const;

 private:
  size_t bouts_, added_ = 0;
  nlohmann::json totals_[2], share_[2], wins_, methods_, performers_ = nlohmann::json::object();
  double energy_mean_[2] = {0, 0};
  bool motion_ = false, by_performer_ = false;
  double contacts_ = 0, seconds_ = 0, sliding_ = 0, jitter_ = 0, worst_pop_ = 0, pop_sum_ = 0, starts_ = 0, worst_contact_ = 0;
};

// The report's text written as it goes, in three parts whose concatenation is report_text() of
// {config, perBout, summary} (its keys sort in that order): the head with the config, each record
// as its bout finishes (`first`: the first of them), the tail with the summary (`any`: a record
// was written).
std::string report_head(const nlohmann::json& config);
std::string report_record(const nlohmann::json& record, bool first);
std::string report_tail(const nlohmann::json& summary, bool any);

// Limits of a run (docs/reliability.md "Limits on rounds"): rounds per bout (the historic maximum
// of a title fight), bouts per run and bouts x rounds per run (time is the bound: memory is flat).
constexpr int kMaxRounds = 15;
constexpr long kMaxBouts = 1000000;
constexpr long kMaxBoutRounds = 3000000;
constexpr int kMaxShards = 100000;

// --shard's K/N, strictly: two whole numbers, 1 <= K <= N <= kMaxShards, nothing else.
bool parse_shard(std::string_view text, int& k, int& n);
// How many of `bouts` shard K/N plays (bouts i with i mod N = K-1).
long shard_bouts(long bouts, int k, int n);

// One event of bout `bout` as a --log line's JSON object (clip names from `animation`: the set of
// the event's boxer).
nlohmann::json event_json(const sim::BoutEvent& event, int bout, const anim::AnimationSet& animation);

// The --json outputs of shards merged into exactly what one unsharded run writes: the same config
// (less "shard"), every bout once, 0 .. bouts-1 all present.
Result<nlohmann::json> merge_shards(const std::vector<std::string>& paths);

// The same, streamed: each shard is checked whole first (every field the merge reads: its type,
// its range, counts within limits; the shards' configs agree but for "shard", and they are K/N for
// every K of one N once), then the records are read shard by shard in step (bout i is in shard
// i mod N) and handed to `write` as report text in bout order, with only the summary's accumulator
// kept. Errors name the file (a JSON syntax error at FILE:line:col). Returns the number of bouts.
// Records of --realism shards carry "realismData" (the meter's sums), which recomputes
// summary.realism; the merged records drop it, as the unsharded run never writes it.
Result<long> merge_shards_streamed(const std::vector<std::string>& paths, const std::function<Status(std::string_view)>& write);

// The report as written: two-space indented JSON and a newline.
std::string report_text(const nlohmann::json& report);

}  // namespace ringside::simreport
