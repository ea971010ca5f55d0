// A skeleton shared by every actor that uses it: node names, parents (parents precede children),
// rest transforms. End sites (bone tips) are nodes too, so poses cover them.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "ringside/anim/math.hpp"

namespace ringside::anim {

struct Skeleton {
  std::vector<std::string> names;
  std::vector<std::int16_t> parents;  // -1 for a root
  std::vector<Transform> rest;
  std::vector<std::uint8_t> end_site;

  size_t size() const { return names.size(); }
  int find(const std::string& name) const;
};

}  // namespace ringside::anim
