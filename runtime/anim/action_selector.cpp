#include "ringside/anim/action_selector.hpp"

#include <cassert>
#include <cmath>
#include <string>

namespace ringside::anim {

namespace {
Error invalid(const std::string& what) { return Error::usage("ActionSelector: " + what); }
}  // namespace

Result<ActionSelector> ActionSelector::create(const Repertoire* repertoire, size_t clip_count, std::uint64_t seed,
                                              float perturbation) {
  if (!repertoire) return invalid("no repertoire");
  if (auto st = repertoire->validate(clip_count); !st) return st.error();
  if (!(perturbation >= 0 && std::isfinite(perturbation))) return invalid("the perturbation must be finite and not negative");
  ActionSelector s;
  s.repertoire_ = repertoire;
  s.rng_.state = seed;
  s.attributes_.assign(attribute_count(), 0.0f);
  s.perturbation_ = perturbation;
  return s;
}

Status ActionSelector::set_attribute(int index, float value) {
  if (index < 0 || index >= attribute_count())
    return invalid("attribute " + std::to_string(index) + " is outside the " + std::to_string(attribute_count()) + " of the vocabulary");
  attributes_[index] = value;
  return {};
}

Result<int> ActionSelector::choose(ActionId action) {
  const int set = find(action);
  if (set < 0) return invalid("the repertoire has no Actionset for the action '" + std::string(vocabulary::action_name(action)) + "'");
  return choose_from(set);
}

int ActionSelector::choose_from(int actionset) {
  const int c = choose_clip(repertoire_->sets()[actionset], attributes_, rng_, perturbation_);
  assert(c >= 0);  // the repertoire was validated in create()
  return c;
}

}  // namespace ringside::anim
