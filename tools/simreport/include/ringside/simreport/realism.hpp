// The realism meter's reports (docs/realism.md): its JSON form and text table for `ringside sim
// --realism` and `ringside inspect REPLAY.glb`, and what a replay carries for it in
// extras.ringside.realism (each corner's body, the bout's events), written and read back.
#pragma once
#include <array>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "ringside/core/error.hpp"
#include "ringside/sim/realism.hpp"

namespace ringside::simreport {

// Every measure with value, unit, target and pass (null value: nothing to measure), the
// distributions and the CompuBox rows per round and boxer.
nlohmann::json realism_json(const sim::RealismReport& report);
// The meter's sums of one bout (sim::RealismData) as JSON, which a --realism shard's records carry
// so that `sim merge` adds them in bout order into exactly the unsharded run's summary.realism; and
// back, each field checked ("" when good, else what is wrong, after `name`).
nlohmann::json realism_data_json(const sim::RealismData& data);
std::string parse_realism_data(const nlohmann::json& j, sim::RealismData& data, const std::string& name);
// The same as a text table (`title` heads it).
std::string realism_table(const sim::RealismReport& report, const std::string& title);

// What a replay needs for the meter: each corner's body, his skeleton's node names (the replay's
// nodes are "<corner>_<name>"), the bout's events with their frames, each boxer's recover and
// total intention time, the bout clock at the last frame.
struct ReplayRealism {
  std::array<sim::RealismBody, 2> bodies;
  std::array<std::vector<std::string>, 2> nodes;
  float ring_half_size = 3.05f, frame_dt = 1.0f / 30;
  std::vector<sim::RealismEvent> events;
  std::array<double, 2> recover_s{}, intention_s{};
  double clock = 0;
};
nlohmann::json realism_extras(const ReplayRealism& r);
Result<ReplayRealism> parse_realism_extras(const nlohmann::json& j);

}  // namespace ringside::simreport
