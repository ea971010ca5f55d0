// The project's mini bout asset (tests/data/bout, RINGSIDE_MINI_BOUT) for the actor's tests: loaded
// once per test binary, its first performer's set, and actors over it.
#pragma once

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>

#include "ringside/anim/actor.hpp"
#include "ringside/assets/bout_asset.hpp"

namespace ringside_test {

inline const ringside::assets::BoutAsset& mini_asset() {
  static const ringside::assets::BoutAsset a = [] {
    auto r = ringside::assets::load_bout(RINGSIDE_MINI_BOUT);
    if (!r) {
      std::fprintf(stderr, "%s\n", r.error().format().c_str());
      std::abort();
    }
    return std::move(r).value();
  }();
  return a;
}
inline const ringside::anim::AnimationSet& mini_set() { return *mini_asset().performers[0].animation; }

inline ringside::anim::Actor mini_actor(ringside::anim::ActorOptions o = {}) {
  auto a = ringside::anim::Actor::create(mini_asset().performers[0].animation, o);
  EXPECT_TRUE(a.ok()) << (a.ok() ? "" : a.error().format());
  return std::move(a).value();
}

// A clip of the mini set by name (a test failure when it has none).
inline int mini_clip(const char* name) {
  const int c = mini_set().find_clip(name);
  EXPECT_GE(c, 0) << name;
  return c;
}
// A model matrix's translation.
inline ringside::anim::Float3 translation_of(const ringside::anim::Float4x4& m) { return {m.m[12], m.m[13], m.m[14]}; }

}  // namespace ringside_test
