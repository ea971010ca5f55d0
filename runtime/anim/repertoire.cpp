#include "ringside/anim/repertoire.hpp"

namespace ringside::anim {

Repertoire Repertoire::from_clips(std::span<const Clip> clips) {
  Repertoire r;
  const int na = attribute_count();
  for (size_t c = 0; c < clips.size(); ++c) {
    Actionset* set = nullptr;
    for (auto& s : r.sets_)
      if (s.action == clips[c].action) set = &s;
    if (!set) {
      r.add({clips[c].action, {}, {}, {}});
      set = &r.sets_.back();
    }
    set->clips.push_back(static_cast<int>(c));
    for (int k = 0; k < na; ++k)
      set->weights.push_back(k < static_cast<int>(clips[c].attributes.size()) ? clips[c].attributes[k] : 0.0f);
  }
  return r;
}

void Repertoire::add(Actionset set) {
  set.id = vocabulary::action_id(set.action);
  if (set.id && by_id_[static_cast<int>(*set.id)] < 0) by_id_[static_cast<int>(*set.id)] = static_cast<int>(sets_.size());
  sets_.push_back(std::move(set));
}

const Actionset* Repertoire::find(ActionId action) const {
  const int i = find_index(action);
  return i < 0 ? nullptr : &sets_[i];
}

int Repertoire::find_index(ActionId action) const { return by_id_[static_cast<int>(action)]; }

Status Repertoire::validate(size_t clip_count) const {
  const size_t na = static_cast<size_t>(attribute_count());
  for (const auto& s : sets_) {
    if (s.clips.empty()) return Error::usage("Repertoire: the Actionset '" + s.action + "' has no clips");
    if (s.weights.size() != s.clips.size() * na)
      return Error::usage("Repertoire: the Actionset '" + s.action + "' has " + std::to_string(s.weights.size()) +
                          " weights for " + std::to_string(s.clips.size()) + " clips x " + std::to_string(na) + " attributes");
    for (int c : s.clips)
      if (c < 0 || static_cast<size_t>(c) >= clip_count)
        return Error::usage("Repertoire: the Actionset '" + s.action + "' names clip " + std::to_string(c) +
                            ", outside the " + std::to_string(clip_count) + " clips");
  }
  return {};
}

int choose_clip(const Actionset& set, std::span<const float> attributes, Rng& rng, float perturbation) {
  const int na = attribute_count();
  if (set.clips.empty() || static_cast<int>(attributes.size()) != na ||
      set.weights.size() != set.clips.size() * static_cast<size_t>(na))
    return -1;
  int best = -1;
  float best_score = 0;
  for (size_t c = 0; c < set.clips.size(); ++c) {
    float score = 0;
    for (int k = 0; k < na; ++k) score += set.weights[c * na + k] * attributes[k];
    score += perturbation * rng.uniform();
    if (best < 0 || score > best_score) best = static_cast<int>(c), best_score = score;
  }
  return set.clips[best];
}

}  // namespace ringside::anim
