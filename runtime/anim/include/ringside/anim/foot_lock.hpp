// Keeping planted feet planted: an analytic two-bone IK (hip-knee-ankle) and the measurements of
// foot sliding, jitter and transition pops that docs/clean.md defines. The same code serves the
// offline cleaner (`ringside clean --lock-feet`, in double-checked float) and the Actor's runtime
// foot locking while clips are chained or blended.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "ringside/anim/math.hpp"

namespace ringside::anim {

// Two-bone IK in world space. a, b, c: hip, knee and ankle positions; target: where the ankle should
// be; pole: the direction the knee points (from the hip-ankle line towards the knee), taken from the
// knee's original direction so that the knee never flips. Out: world-space rotations to apply at the
// hip (to the whole leg) and then at the knee (to the shin), so that
//   b' = a + hip * (b - a),  c' = b' + knee * hip * (c - b).
// A target out of reach is approached along the hip-target line with the leg straight but for
// `min_bend` (radians) at the knee. Returns false (and identity rotations) on degenerate input
// (zero-length bones, non-finite numbers).
struct TwoBoneSolution {
  Quat hip, knee;
  bool reached = false;  // the target was within reach
};
bool solve_two_bone(Float3 a, Float3 b, Float3 c, Float3 target, Float3 pole, TwoBoneSolution& out,
                    float min_bend = 0.01f);

// The knee's bend direction: the knee's offset from the hip-ankle line, unit (or {} when straight).
Float3 knee_direction(Float3 a, Float3 b, Float3 c);

// A pole for solve_two_bone that stays put when the leg straightens: the knee's offset from the
// hip-ankle line, plus 3 cm towards where the foot points (ankle to ball, on the floor), so that a
// nearly straight knee bends forwards instead of following the noise of its tiny offset.
Float3 knee_pole(Float3 a, Float3 b, Float3 c, Float3 ball);

// Rotation taking unit vector u to unit vector v (shortest arc).
Quat rotation_between(Float3 u, Float3 v);

// Foot sliding: the horizontal path length of a foot's contact point while it is in contact, per
// contact and per second of contact (docs/clean.md, "Metrics"). Fed one sample at a time.
class SlidingMeter {
 public:
  // in_contact: whether the foot is planted at this sample; x, z: its contact point; dt: seconds
  // since the previous sample.
  void add(int foot, bool in_contact, float x, float z, float dt);
  int contacts() const { return contacts_; }
  double contact_seconds() const { return seconds_; }
  double travel_m() const { return travel_; }
  double cm_per_contact() const { return contacts_ ? travel_ * 100 / contacts_ : 0; }
  double cm_per_second() const { return seconds_ > 0 ? travel_ * 100 / seconds_ : 0; }
  double worst_contact_cm() const { return worst_ * 100; }
  void merge(const SlidingMeter& other);
  // A cut: contacts in progress end here without counting the jump.
  void restart() { feet_[0].in = feet_[1].in = false; }

 private:
  struct Foot {
    bool in = false;
    float x = 0, z = 0;
    double travel = 0;
  } feet_[2];
  int contacts_ = 0;
  double seconds_ = 0, travel_ = 0, worst_ = 0;
};

// Jitter (RMS over joints and samples of the third derivative of joint positions, m/s^3) and
// transition pops (the largest per-sample jump in joint acceleration across a marked clip boundary,
// m/s^2), over a stream of poses at a fixed sample interval.
class MotionMeter {
 public:
  MotionMeter(std::size_t joints, float dt);
  void add(std::span<const Float3> positions);
  // The next sample is the first after a clip boundary.
  void mark_boundary() { boundary_ = true; }
  // The next sample starts afresh (a cut: the boxers back in their corners); nothing spans it.
  void restart() { filled_ = 0, boundary_ = false, pending_ = -1; }
  double jitter_rms() const { return count_ ? std::sqrt(sum_sq_ / count_) : 0; }
  double worst_pop() const { return worst_pop_; }
  double mean_pop() const { return pops_ ? pop_sum_ / pops_ : 0; }
  int boundaries() const { return pops_; }
  void merge(const MotionMeter& other);

 private:
  std::size_t joints_;
  double dt_;
  std::vector<Float3> hist_[4];
  int filled_ = 0;
  bool boundary_ = false;
  int pending_ = -1;  // samples until the pop across the last boundary can be measured
  double sum_sq_ = 0, worst_pop_ = 0, pop_sum_ = 0;
  long count_ = 0;
  int pops_ = 0;
};

}  // namespace ringside::anim
