// The realism meter (docs/realism.md): does the bout read as boxing? It works from frames (each
// corner's world transform of every node, at 30 Hz) and the bout's events, so the same code
// measures a live Bout (observe() after each step) and a replay (add_event() / add_frame() from the
// recorded poses and events). Measures: the hips distance distribution, legs through the opponent,
// gloves deep inside him, landed punches' distance from the surface, rope excursions, foot sliding,
// pops, facing, and a CompuBox table per round and boxer; each with its target (RealismReport::checks).
// Observing never changes the bout: it samples poses through evaluation only.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "ringside/sim/body_capsules.hpp"
#include "ringside/sim/bout.hpp"

namespace ringside::sim {

// What the meter knows of one corner's body; node indices into his skeleton.
struct RealismBody {
  std::string performer;
  BodyCapsules capsules;
  std::vector<int> parents;       // his skeleton's (frames from local poses)
  int pelvis = -1, head = -1;
  std::vector<int> joints;        // the nodes pops average over: every joint but end sites
  std::vector<int> foot_capsules; // indices into capsules.capsules: the feet's volumes
  float aim_offset = 0;           // radians, + left: the line of punches off the head's gaze (Boxer::aim_offset)
  float pop_threshold = 0;        // m/s^2: the clips' own 99.9th percentile of pose acceleration
  // From his set (capsules, nodes, the pop threshold of its clips at `frame_dt`).
  static RealismBody of(const anim::AnimationSet& set, float aim_offset, float frame_dt = 1.0f / 30, std::string performer = {});
};

// Pose acceleration of one frame (the middle of three, `frame_dt` apart): the mean over `joints`
// of |second difference| of their positions relative to the pelvis, m/s^2.
float pose_acceleration(std::span<const anim::Float3> previous, std::span<const anim::Float3> middle, std::span<const anim::Float3> last,
                        float frame_dt);
// The 99.9th percentile of pose_acceleration over every clip of `set`, sampled at `frame_dt` from
// its start as the boxer plays it (no placement: the pelvis-relative positions do not need one).
float clip_pop_threshold(const anim::AnimationSet& set, int pelvis, std::span<const int> joints, float frame_dt);

// One bout event as the meter reads it: `frame` is the first frame sampled after it.
struct RealismEvent {
  BoutEvent::Type type = BoutEvent::Type::Throw;
  int frame = 0;
  double time = 0;     // bout clock
  int boxer = 0;
  int punch = -1;      // Throw, Punch
  PunchOutcome outcome = PunchOutcome::Missed;
  int striker = -1;    // a landed Punch: the attacker's striking node
  int round = 0;       // Round
};
// The bout's events of the last step as the meter reads them (landed punches with their striker).
std::vector<RealismEvent> realism_events(const Bout& bout, int frame);

// CompuBox for one round and boxer.
struct RoundBox {
  int round = 0, boxer = 0;
  double seconds = 0;  // of the round fought
  std::array<int, 4> thrown{}, landed_head{}, landed_body{};  // jab, cross, hook, uppercut
  int knockdowns = 0;  // of this boxer
  int windows = 0, idle_windows = 0;  // whole 10-second windows, and those without a punch thrown
  int thrown_total() const { return thrown[0] + thrown[1] + thrown[2] + thrown[3]; }
  int landed_total() const;
};

// The meter's accumulators: plain sums, so bouts add (merge) into a batch's.
struct RealismData {
  long frames = 0;
  double frame_dt = 1.0 / 30;
  std::vector<std::uint32_t> hips_mm;  // histogram of the hips distance, 1 mm bins
  long legs_frames = 0, legs_episodes = 0, glove_deep_episodes = 0;
  std::vector<float> landed_m;         // each landed punch's deepest signed glove distance, metres
  long rope_frames = 0;
  double rope_worst_m = -1e9;
  long planted = 0, sliding = 0;       // foot frames
  long pose_frames = 0, pops = 0;      // per boxer
  long close_frames = 0, facing = 0;   // per boxer, within 1.6 m
  long throws = 0, throws_off = 0;
  std::vector<RoundBox> rounds;
  std::array<double, 2> recover_s{}, intention_s{};
  int bouts = 1;
  void merge(const RealismData& other);  // rounds of the same number and boxer add
};

// A measure, its value and target. `measured` false: nothing to measure (no landed punch, ...).
struct RealismCheck {
  std::string key, label, unit, target;
  double value = 0;
  bool measured = true, pass = true, has_target = true;
};

struct RealismReport {
  double minutes = 0;
  std::array<double, 9> hips_deciles{};  // metres: 10th .. 90th percentile
  std::array<double, 9> landed_deciles_cm{};
  long landed = 0;
  double rope_worst_cm = 0;
  std::vector<RoundBox> rounds;
  std::vector<RealismCheck> checks;
  const RealismCheck* find(const std::string& key) const;
  bool pass() const;  // every measured check with a target passes
};
RealismReport realism_report(const RealismData& data);

class RealismMeter {
 public:
  RealismMeter(std::array<RealismBody, 2> bodies, float ring_half_size, float frame_dt = 1.0f / 30);
  // The bodies of a bout's two boxers (their sets, aim offsets).
  static RealismMeter for_bout(const Bout& bout, std::array<std::string, 2> performers = {});

  // Live: call once before the first step and once after every step. Reads the step's events,
  // samples a frame whenever the clock reaches the next 1/30 s (as `ringside bout` records them),
  // and follows landed gloves every step.
  void observe(Bout& bout);

  // Frames: a frame's events first (RealismEvent::frame is the frame's index), then the frame.
  void add_event(const RealismEvent& e);
  void add_frame(std::span<const anim::Transform> red_world, std::span<const anim::Transform> blue_world);
  void set_intentions(int corner, double recover_s, double total_s);  // BoxerStats' recover and total time
  void set_end(double clock);  // the bout clock at the last frame (the last round's length)

  const std::array<RealismBody, 2>& bodies() const { return bodies_; }
  float ring_half_size() const { return half_; }
  int frames() const { return static_cast<int>(data_.frames); }
  RealismData data() const;  // landings still followed close; the rounds' windows counted
  RealismReport report() const { return realism_report(data()); }

 private:
  struct Landing {
    bool active = false;
    int striker = -1, target_boxer = 1;
    bool head = true;
    std::uint32_t clip_start = 0;  // live: the attacker's clip_starts() at the landing
    float best = 1e9f, last = 1e9f;
  };
  void finish_landing(int attacker);
  float glove_distance(int attacker, const std::vector<WorldCapsule>& attacker_caps, const std::vector<WorldCapsule>& target_caps,
                       const Landing& l) const;
  void follow(int attacker, float distance);
  void close_round(double end_clock, RealismData& into) const;

  std::array<RealismBody, 2> bodies_;
  float half_ = 3.05f;
  float dt_ = 1.0f / 30;
  RealismData data_;
  // live
  bool live_started_ = false;
  double next_sample_ = 0;
  std::vector<anim::Transform> world_[2];
  // frames
  std::vector<WorldCapsule> caps_[2];
  bool cut_ = true;
  int history_ = 0;  // frames since the last cut (pops, feet)
  std::vector<anim::Float3> rel_[2][3];  // pelvis-relative joint positions: two frames back, one back, now
  std::array<std::array<anim::Float3, 2>, 2> foot_prev_{};
  bool legs_in_ = false, glove_in_ = false;
  std::vector<RealismEvent> pending_throws_;
  std::array<Landing, 2> landing_{};
  bool live_landings_ = false;  // observe() follows landings per step, not per frame
  double round_start_ = 0, end_clock_ = 0;
  std::array<std::vector<double>, 2> round_throws_;  // this round's throw times per boxer
};

// World transforms from a local pose (roots in world space) over `parents`.
void world_from_local(std::span<const int> parents, std::span<const anim::Transform> local, std::vector<anim::Transform>& world);

}  // namespace ringside::sim
