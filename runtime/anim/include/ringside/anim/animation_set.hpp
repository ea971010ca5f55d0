// The resources actors share (paper 2.1: many actors to one skeleton, clip set and repertoire).
#pragma once

#include <string_view>
#include <vector>

#include "ringside/anim/body.hpp"
#include "ringside/anim/clip.hpp"
#include "ringside/anim/repertoire.hpp"

namespace ringside::anim {

struct AnimationSet {
  Skeleton skeleton;
  std::vector<Clip> clips;
  Repertoire repertoire;
  int root = 0;  // the node that carries root motion
  Body body;     // body parts, hit volumes, mirror map (bout assets carry them)

  int find_clip(std::string_view name) const;
};

}  // namespace ringside::anim
