// Choosing a clip for an action (paper 2.1.3), apart from playing it: the repertoire's Actionsets,
// the attribute state, the seeded generator and the tie-breaking perturbation. An Actor owns one;
// a tool or test may use one alone (which clip would this style pick?).
//
// Threads: a selector is used by one thread at a time (choosing draws from its generator); the
// repertoire it reads is never written and may be shared.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "ringside/anim/repertoire.hpp"
#include "ringside/core/error.hpp"
#include "ringside/core/rng.hpp"
#include "ringside/core/vocabulary.hpp"

namespace ringside::anim {

class ActionSelector {
 public:
  // Over `repertoire` (not owned: it must outlive the selector), which must pass
  // Repertoire::validate(clip_count); `perturbation` finite and not negative. Attributes start at 0.
  static Result<ActionSelector> create(const Repertoire* repertoire, size_t clip_count, std::uint64_t seed,
                                       float perturbation);

  // Attribute state, by vocabulary id, or by index (an error outside the vocabulary).
  void set_attribute(vocabulary::Attribute a, float value) { attributes_[static_cast<size_t>(a)] = value; }
  Status set_attribute(int index, float value);
  std::span<const float> attributes() const { return attributes_; }

  // The Actionset of `action` (an index into the repertoire's sets), or -1 when it has none.
  int find(ActionId action) const { return repertoire_->find_index(action); }
  // The clip chosen for `action` (one draw per clip of its Actionset); an error, drawing nothing,
  // when the repertoire has no Actionset for it.
  Result<int> choose(ActionId action);
  // The clip chosen from Actionset `actionset`, an index find() gave (asserted, not checked).
  int choose_from(int actionset);

  const Repertoire& repertoire() const { return *repertoire_; }

 // A placeholder (an Actor's before create() assigns it): only create() gives a usable selector.
  ActionSelector() = default;

 private:
  const Repertoire* repertoire_ = nullptr;
  Rng rng_;
  std::vector<float> attributes_;
  float perturbation_ = 0;
};

}  // namespace ringside::anim
