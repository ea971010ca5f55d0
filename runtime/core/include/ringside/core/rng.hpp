// The seeded generator every stochastic choice draws from (Actionset tie-breaking, the intention
// generator's conditions, the routines' choices). splitmix64: tiny state, so each actor or boxer owns
// one and a bout is reproducible from its seed alone.
#pragma once

#include <cstdint>

namespace ringside {

struct Rng {
  std::uint64_t state = 1;
  std::uint64_t next() {
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  float uniform() { return static_cast<float>(next() >> 40) * (1.0f / 16777216.0f); }  // [0, 1)
};

}  // namespace ringside
