#include "ringside/anim/repertoire.hpp"

#include "ringside/behaviour/vocabulary.hpp"

namespace ringside::anim {

int attribute_count() { return static_cast<int>(std::size(behaviour::kAttributes)); }

int attribute_index(std::string_view name) {
  for (int i = 0; i < attribute_count(); ++i)
    if (behaviour::kAttributes[i] == name) return i;
  return -1;
}

std::uint64_t Rng::next() {
  std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

float Rng::uniform() { return static_cast<float>(next() >> 40) * (1.0f / 16777216.0f); }

Repertoire Repertoire::from_clips(std::span<const Clip> clips) {
  Repertoire r;
  const int na = attribute_count();
  for (size_t c = 0; c < clips.size(); ++c) {
    Actionset* set = nullptr;
    for (auto& s : r.sets_)
      if (s.action == clips[c].action) set = &s;
    if (!set) {
      r.sets_.push_back({clips[c].action, {}, {}});
      set = &r.sets_.back();
    }
    set->clips.push_back(static_cast<int>(c));
    for (int k = 0; k < na; ++k)
      set->weights.push_back(k < static_cast<int>(clips[c].attributes.size()) ? clips[c].attributes[k] : 0.0f);
  }
  return r;
}

const Actionset* Repertoire::find(std::string_view action) const {
  for (const auto& s : sets_)
    if (s.action == action) return &s;
  return nullptr;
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
