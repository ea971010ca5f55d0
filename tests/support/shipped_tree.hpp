// The shipped intention tree (annotations/intention_tree.xml) for tests that link only the runtime:
// its nodes come from the XML at build time (shipped_tree_data.cmake), read back here in preorder.
#pragma once

#include <cstddef>
#include <iterator>
#include <string_view>

#include "ringside/behaviour/intention.hpp"
#include "shipped_tree_data.hpp"

namespace ringside_test {

namespace detail {
// Appends the subtree starting at token `next` (then and else follow their condition); -1 when the
// tokens run out or name something the vocabulary lacks (the tree then fails validate()).
inline int read_shipped_node(ringside::behaviour::IntentionTree& t, std::size_t& next) {
  if (next >= std::size(kShippedTreePreorder)) return -1;
  const std::string_view kind = kShippedTreePreorder[next][0], name = kShippedTreePreorder[next][1];
  ++next;
  const int index = static_cast<int>(t.nodes.size());
  t.nodes.push_back({});
  if (kind == "intention") {
    const auto intention = ringside::vocabulary::intention_id(name);
    if (!intention) return -1;
    t.nodes[index].leaf = true;
    t.nodes[index].intention = *intention;
    return index;
  }
  const auto condition = ringside::vocabulary::condition_id(name);
  t.nodes[index].condition = condition ? static_cast<int>(*condition) : -1;
  const int then_child = read_shipped_node(t, next);
  t.nodes[index].then_child = then_child;
  const int else_child = read_shipped_node(t, next);
  t.nodes[index].else_child = else_child;
  return index;
}
}  // namespace detail

inline ringside::behaviour::IntentionTree shipped_tree() {
  ringside::behaviour::IntentionTree t;
  std::size_t next = 0;
  detail::read_shipped_node(t, next);
  return t;
}

}  // namespace ringside_test
