// The intention generator (paper 2.2.2): a tree of the six conditions over the seven intentions,
// as data (annotations/intention_tree.xml, converted by the tools). Each condition returns a
// confidence c in [0, 1]; its learned adjustment alpha > 0 turns it into c^ (alpha c below 1,
// 1 - (1 - c) / alpha above; c = 1 and c = 0 are never moved); a uniform draw r < c^ makes it true.
// The walk from the root to an intention is remembered, and rewards and punishments change the
// adjustments along it: conditions that were true one way, false the other, the last condition
// before the intention by the full step and each node further up by half the one below.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "ringside/core/error.hpp"
#include "ringside/core/rng.hpp"
#include "ringside/core/vocabulary.hpp"

namespace ringside::behaviour {

using vocabulary::Intention;
inline constexpr int kConditionCount = static_cast<int>(std::size(vocabulary::kConditions));
inline constexpr int kIntentionCount = static_cast<int>(std::size(vocabulary::kIntentions));
using vocabulary::Condition;

// The paper's adjusted confidence.
float adjust_confidence(float c, float alpha);

struct IntentionTree {
  struct Node {
    bool leaf = false;
    int condition = -1;   // Condition index (inner node)
    Intention intention = Intention::FaceOpponent;  // leaf
    int then_child = -1, else_child = -1;
  };
  std::vector<Node> nodes;  // nodes[0] is the root
  // Every inner node has two children inside the tree, no cycles, every leaf is reachable.
  Status validate() const;
};

struct LearningParams {
  float reward_step = 0.002f;      // log-step of the adjustment at the last condition for a reward
  float punish_step = 0.002f;     // and for a punishment
  float min_alpha = 0.1f, max_alpha = 10.0f;
};

struct PathStep {
  int node = -1;
  int condition = -1;
  bool outcome = false;
  float confidence = 0, adjusted = 0;
};

class IntentionGenerator {
 public:
  static constexpr int kMaxDepth = 16;
  static Result<IntentionGenerator> create(IntentionTree tree, LearningParams learning = {});

  // Walks the tree with these confidences (Condition order), drawing from `rng`; remembers the path.
  Intention decide(std::span<const float, kConditionCount> confidence, Rng& rng);
  // A beneficial (`reward` true) or harmful event for the path that produced the current intention.
  // Returns how many adjustments changed.
  int learn(bool reward, float scale = 1.0f);

  std::span<const PathStep> path() const { return {path_.data(), static_cast<size_t>(depth_)}; }
  Intention current() const { return current_; }
  std::array<float, kConditionCount>& adjustments() { return alpha_; }
  const std::array<float, kConditionCount>& adjustments() const { return alpha_; }
  const LearningParams& learning() const { return learning_; }
  const IntentionTree& tree() const { return tree_; }

 private:
  IntentionTree tree_;
  LearningParams learning_;
  std::array<float, kConditionCount> alpha_{1, 1, 1, 1, 1, 1};
  std::array<PathStep, kMaxDepth> path_{};
  int depth_ = 0;
  Intention current_ = Intention::FaceOpponent;
};

}  // namespace ringside::behaviour
