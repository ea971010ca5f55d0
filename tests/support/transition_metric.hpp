// The transition measurement of docs/runtime.md: play clip A to its end, switch to clip B, and take
// the largest frame-to-frame change of any joint's world velocity over the first frames of the
// transition (100 Hz). Shared by the unit test and build/bin/ringside_measure_transitions.
#pragma once

#include <utility>
#include <memory>
#include <vector>

#include "ringside/anim/actor.hpp"

struct TransitionJumps {
  std::vector<double> per_pair;  // m/s, largest velocity change per pair
  double max = 0, mean = 0, median = 0;
};

TransitionJumps measure_transition_jumps(const std::shared_ptr<const ringside::anim::AnimationSet>& set,
                                         const std::vector<std::pair<int, int>>& pairs,
                                         ringside::anim::TransitionMode mode, float blend_s);
