#include "transition_metric.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

using namespace ringside::anim;

TransitionJumps measure_transition_jumps(const std::shared_ptr<const AnimationSet>& shared, const std::vector<std::pair<int, int>>& pairs,
                                         TransitionMode mode, float blend_s) {
  TransitionJumps out;
  const float dt = 0.01f;
  for (const auto& [a, b] : pairs) {
    ActorOptions o;
    o.transition = mode;
    o.transition_s = blend_s;
    Actor actor = Actor::create(shared, o).value();
    if (!actor.play(a) || !actor.queue(b)) {  // a pair outside the clip set: not measurable
      out.per_pair.push_back(std::numeric_limits<double>::infinity());
      continue;
    }
    std::vector<std::vector<Float3>> frames;  // joint positions per frame, from 3 frames before the switch
    int switched_at = -1;
    for (int f = 0; f < 1000 && (switched_at < 0 || f < switched_at + 6); ++f) {
      actor.step(dt);
      const auto world = actor.model();
      std::vector<Float3> p(world.size());
      for (size_t i = 0; i < world.size(); ++i) p[i] = {world[i].m[12], world[i].m[13], world[i].m[14]};
      frames.push_back(std::move(p));
      if (frames.size() > 12) frames.erase(frames.begin());
      if (switched_at < 0 && actor.clip() == b) switched_at = f;
      if (switched_at >= 0 && f >= switched_at + 4) break;
    }
    // Frames ... s-2, s-1, s (first of B), s+1 .. s+4: velocity jumps at s-1 -> s .. s+3 -> s+4.
    double worst = 0;
    const int n = static_cast<int>(frames.size());
    for (int k = std::max(2, n - 7); k < n; ++k)
      for (size_t j = 0; j < frames[k].size(); ++j) {
        const Float3 v1 = (frames[k][j] - frames[k - 1][j]) * (1 / dt), v0 = (frames[k - 1][j] - frames[k - 2][j]) * (1 / dt);
        worst = std::max(worst, double(length(v1 - v0)));
      }
    out.per_pair.push_back(worst);
  }
  if (!out.per_pair.empty()) {
    auto v = out.per_pair;
    std::sort(v.begin(), v.end());
    out.max = v.back();
    out.median = v[v.size() / 2];
    for (double x : v) out.mean += x / v.size();
  }
  return out;
}
