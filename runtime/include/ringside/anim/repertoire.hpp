// Repertoire and Actionset (paper 2.1.3). An Actionset holds, for one action, a matrix of weights
// indexed by clip and attribute (a clip's missing attributes weigh zero). Choosing a clip multiplies
// the matrix by the actor's attribute vector, adds a small seeded perturbation to break ties, and
// takes the best.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "ringside/anim/clip.hpp"

namespace ringside::anim {

// Attributes in the behaviour vocabulary's order (ringside/behaviour/vocabulary.hpp).
int attribute_count();
int attribute_index(std::string_view name);  // -1 when unknown

struct Actionset {
  std::string action;
  std::vector<int> clips;        // indices into the clip set
  std::vector<float> weights;    // clips.size() x attribute_count(), row per clip
};

// A small deterministic generator (splitmix64), one per actor.
struct Rng {
  std::uint64_t state = 1;
  std::uint64_t next();
  float uniform();  // [0, 1)
};

class Repertoire {
 public:
  // One Actionset per action named by the clips, clips in clip-set order.
  static Repertoire from_clips(std::span<const Clip> clips);
  const Actionset* find(std::string_view action) const;
  const std::vector<Actionset>& sets() const { return sets_; }
  void add(Actionset set) { sets_.push_back(std::move(set)); }

 private:
  std::vector<Actionset> sets_;
};

// The clip (an entry of set.clips) with the largest weights . attributes + perturbation * u,
// u uniform in [0, 1) from `rng`; ties between equal scores go to the earlier clip. -1 when the set
// is empty or `attributes` is not attribute_count() long.
int choose_clip(const Actionset& set, std::span<const float> attributes, Rng& rng, float perturbation);

}  // namespace ringside::anim
