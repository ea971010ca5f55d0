// Which performer of the bout asset each corner plays (`ringside sim` and `ringside bout`):
// --red-performer/--blue-performer when given (an id the asset lacks is an error), else the
// profile's <performer> when the asset has him, else the asset's first performer: a profile says
// whom it prefers to be, and plays on whatever body an asset of other performers offers.
#pragma once

#include <array>
#include <string>

#include "ringside/assets/bout_asset.hpp"
#include "ringside/behaviour/boxer.hpp"
#include "ringside/core/error.hpp"

namespace ringside::cli {

using Corners = std::array<const assets::Performer*, 2>;

inline Result<Corners> corner_performers(const assets::BoutAsset& asset, const std::string& asset_path,
                                         const std::array<std::string, 2>& flags,
                                         const std::array<const behaviour::BoxerProfile*, 2>& profiles) {
  Corners out{};
  for (int c = 0; c < 2; ++c) {
    std::string id = !flags[c].empty() ? flags[c] : profiles[c]->performer;
    if (flags[c].empty() && !asset.find(id)) id.clear();
    auto p = asset.performer(id);
    if (!p) {
      const char* from = !flags[c].empty() ? (c == 0 ? "--red-performer" : "--blue-performer") : "the profile's <performer>";
      return Error::input(asset_path, 0, 0, std::string(c == 0 ? "red" : "blue") + " corner (" + from + "): " + p.error().where.message);
    }
    out[c] = p.value();
  }
  return out;
}

// The two corners' animation sets, for sim::Bout::create.
inline std::array<std::shared_ptr<const anim::AnimationSet>, 2> corner_sets(const Corners& c) {
  return {c[0]->animation, c[1]->animation};
}

}  // namespace ringside::cli
