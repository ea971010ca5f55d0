#include "ringside/behaviour/intention.hpp"

#include <algorithm>
#include <cmath>

namespace ringside::behaviour {

float adjust_confidence(float c, float alpha) {
  c = std::clamp(c, 0.0f, 1.0f);
  if (c >= 1.0f || c <= 0.0f || alpha == 1.0f) return c;  // designer's certainties are never moved
  if (alpha < 1.0f) return alpha * c;
  return 1.0f - (1.0f - c) / alpha;
}

Status IntentionTree::validate() const {
  if (nodes.empty()) return Error::usage("intention tree: no nodes");
  std::vector<int> seen(nodes.size(), 0);
  // Depth-first from the root with an explicit stack: each node reached once (a tree, no cycles).
  std::vector<std::pair<int, int>> stack{{0, 1}};
  while (!stack.empty()) {
    const auto [i, depth] = stack.back();
    stack.pop_back();
    if (i < 0 || static_cast<size_t>(i) >= nodes.size()) return Error::usage("intention tree: a child is outside the tree");
    if (seen[i]++) return Error::usage("intention tree: node " + std::to_string(i) + " is reached twice");
    const Node& n = nodes[i];
    if (n.leaf) continue;
    // decide() records one step per condition on its path (an intention takes none).
    if (depth > IntentionGenerator::kMaxDepth) return Error::usage("intention tree: deeper than 16 conditions");
    if (n.condition < 0 || n.condition >= kConditionCount) return Error::usage("intention tree: unknown condition");
    stack.push_back({n.then_child, depth + 1});
    stack.push_back({n.else_child, depth + 1});
  }
  for (size_t i = 0; i < nodes.size(); ++i)
    if (!seen[i]) return Error::usage("intention tree: node " + std::to_string(i) + " is unreachable");
  return {};
}

Result<IntentionGenerator> IntentionGenerator::create(IntentionTree tree, LearningParams learning) {
  if (auto st = tree.validate(); !st) return st.error();
  if (!(learning.min_alpha > 0 && learning.max_alpha >= 1 && learning.min_alpha <= 1 && std::isfinite(learning.max_alpha) &&
        learning.reward_step >= 0 && learning.punish_step >= 0 && std::isfinite(learning.reward_step) &&
        std::isfinite(learning.punish_step)))
    return Error::usage("learning: steps must be finite and not negative, 0 < min_alpha <= 1 <= max_alpha");
  IntentionGenerator g;
  g.tree_ = std::move(tree);
  g.learning_ = learning;
  return g;
}

Intention IntentionGenerator::decide(std::span<const float, kConditionCount> confidence, Rng& rng) {
  depth_ = 0;
  int i = 0;
  while (!tree_.nodes[i].leaf) {
    const auto& n = tree_.nodes[i];
    PathStep s;
    s.node = i;
    s.condition = n.condition;
    s.confidence = confidence[n.condition];
    s.adjusted = adjust_confidence(s.confidence, alpha_[n.condition]);
    s.outcome = rng.uniform() < s.adjusted;
    path_[depth_++] = s;
    i = s.outcome ? n.then_child : n.else_child;
  }
  current_ = tree_.nodes[i].intention;
  return current_;
}

int IntentionGenerator::learn(bool reward, float scale) {
  float step = (reward ? learning_.reward_step : learning_.punish_step) * scale;
  int changed = 0;
  for (int k = depth_ - 1; k >= 0 && step > 1e-6f; --k, step *= 0.5f) {
    const auto& s = path_[k];
    // True conditions rise on a reward and fall on a punishment; false ones the other way.
    const float sign = (s.outcome == reward) ? 1.0f : -1.0f;
    float& a = alpha_[s.condition];
    const float before = a;
    a = std::clamp(a * std::exp(sign * step), learning_.min_alpha, learning_.max_alpha);
    changed += a != before;
  }
  return changed;
}

}  // namespace ringside::behaviour
