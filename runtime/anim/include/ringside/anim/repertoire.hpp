// Repertoire and Actionset (paper 2.1.3). An Actionset holds, for one action, a matrix of weights
// indexed by clip and attribute (a clip's missing attributes weigh zero). Choosing a clip multiplies
// the matrix by the actor's attribute vector, adds a small seeded perturbation to break ties, and
// takes the best. Attribute names and order are the core vocabulary's (ringside/core/vocabulary.hpp).
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "ringside/anim/clip.hpp"
#include "ringside/core/error.hpp"
#include "ringside/core/rng.hpp"
#include "ringside/core/vocabulary.hpp"

namespace ringside::anim {

using ringside::Rng;
using vocabulary::attribute_count;
using vocabulary::ActionId;
using vocabulary::attribute_index;

struct Actionset {
  std::string action;
  std::vector<int> clips;        // indices into the clip set
  std::vector<float> weights;    // clips.size() x attribute_count(), row per clip
  std::optional<ActionId> id = std::nullopt;  // `action` resolved (from_clips, add): none outside the vocabulary
};

class Repertoire {
 public:
  // One Actionset per action named by the clips, clips in clip-set order.
  static Repertoire from_clips(std::span<const Clip> clips);
  // The Actionset of a vocabulary action (an array lookup: ids were resolved when sets were added).
  const Actionset* find(ActionId action) const;
  int find_index(ActionId action) const;  // -1 when there is no such Actionset
  const std::vector<Actionset>& sets() const { return sets_; }
  // Adds a set, resolving its action's id (a second set for the same action is never found by id).
  void add(Actionset set);
  // Every Actionset has clips, each an index below clip_count, and a full weight matrix.
  Status validate(size_t clip_count) const;

 private:
  std::vector<Actionset> sets_;
  std::array<int, vocabulary::kActionCount> by_id_ = filled(-1);
  static constexpr std::array<int, vocabulary::kActionCount> filled(int v) {
    std::array<int, vocabulary::kActionCount> a{};
    a.fill(v);
    return a;
  }
};

// The clip (an entry of set.clips) with the largest weights . attributes + perturbation * u,
// u uniform in [0, 1) from `rng`; ties between equal scores go to the earlier clip. -1 when the set
// is empty or `attributes` is not attribute_count() long (a Repertoire that passed validate() and
// an actor's attribute vector never give -1).
int choose_clip(const Actionset& set, std::span<const float> attributes, Rng& rng, float perturbation);

}  // namespace ringside::anim
