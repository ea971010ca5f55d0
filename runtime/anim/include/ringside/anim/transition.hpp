// Transitions between two poses, as jobs over caller-owned spans (no Actor needed): the paper's
// crossfade (a smoothstep blend from the old pose to the new clip's) and inertialization after
// Bollo 2018 (the old pose's offset from the new clip, and that offset's velocity, decayed to zero
// by a quintic per component, so no velocity jump where the transition begins). Poses are local
// transforms per node, all relative to the same frame. The Actor uses them (actor.hpp).
//
// Threads: the jobs and the functions write only the spans and decays they are given.
#pragma once

#include <span>

#include "ringside/anim/math.hpp"
#include "ringside/core/error.hpp"

namespace ringside::anim {

// Bollo's quintic decay of one offset component over [0, t1]: x(0) = x0, x'(0) = v0 and
// x(t1) = x'(t1) = x''(t1) = 0, with the initial acceleration Bollo chooses. Inertialization applies
// it per component, so the whole offset velocity is carried in.
struct QuinticDecay {
  float x0 = 0, v0 = 0, a0 = 0, A = 0, B = 0, C = 0, t1 = 0;
  void init(float x0, float v0, float blend);
  float at(float t) const;
};

// Three components decaying together (a rotation vector, or a translation).
struct QuinticDecay3 {
  QuinticDecay c[3];
  void init(Float3 x0, Float3 v0, float blend);
  Float3 at(float t) const { return {c[0].at(t), c[1].at(t), c[2].at(t)}; }
};

// One node crossfaded from `from` to `to` at time t of a blend of blend_s seconds (> 0): smoothstep
// weight, so no velocity jump where the blend begins and ends.
Transform crossfade(const Transform& from, const Transform& to, float t, float blend_s);

// A whole pose crossfaded: out[i] = crossfade(from[i], to[i], t, blend_s).
struct CrossfadeJob {
  std::span<const Transform> from, to;
  float t = 0, blend_s = 0;
  std::span<Transform> out;
  // Errors: spans of different lengths, blend_s not positive and finite, t not finite.
  Status run() const;
};

// One node's clip transform `raw` with its inertialization offsets at time t: the rotation offset
// (a rotation vector) applied before the clip's rotation, and, for the root, the translation offset
// added (`translation` null for other nodes).
Transform inertialize(const Transform& raw, const QuinticDecay3& rotation, const QuinticDecay3* translation, float t);

// The offsets of a switch: per node between the old pose at the switch (`from`) and the new clip's
// first frame (`to`), with their velocities (the old pose `dt_old` before the switch, `before`; the
// new clip `h` after its start, `to_next`); the root's translation offset likewise.
struct InertializeJob {
  std::span<const Transform> from, before, to, to_next;
  float dt_old = 0, h = 0, blend_s = 0;
  int root = 0;
  std::span<QuinticDecay3> rotation;  // out: per node
  QuinticDecay3* translation = nullptr;  // out: the root's
  // Errors: spans of different lengths, the root outside them, no translation output, dt_old and h
  // not positive and finite, blend_s negative or not finite.
  Status run() const;
};

}  // namespace ringside::anim
