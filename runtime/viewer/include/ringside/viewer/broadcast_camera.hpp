// The broadcast camera (issue 23): a stateful camera that sits outside the ring, raised so its sight
// lines to both boxers pass above the top rope (and the corner posts): always to their heads and
// chests, and to the whole of them (feet included, so no rope crosses them) wherever a pitch up to
// max_pitch_deg allows. It keeps both boxers inside a frame region (the part of the picture the HUD
// leaves free) and looks at them side-on: it aims at the heading, within 80 degrees of the
// perpendicular to the line between them, that best trades being side-on against the pitch the
// ropes need, and keeps its side of that line unless the other is clearly better (hysteresis). Its
// azimuth (the view's heading) is critically damped and rate-limited (55 deg/s by default); pitch,
// distance and the look-at point are critically damped, raised or pulled back at once only as far as
// a rule needs. It cuts (jumps) only when told (reset) or when a boxer jumps (a round start puts
// them in their corners). Deterministic: the same inputs and dts give the same cameras.
// docs/viewer.md, "The broadcast camera".
#pragma once

#include <array>
#include <optional>

#include "ringside/viewer/renderer.hpp"

namespace ringside::viewer {

// What the camera frames of one boxer: his root (x, z: where he stands) and, when known, his seven
// body parts in world space (anim::BodyPart order), which it frames too and aims its sight lines at.
struct CameraSubject {
  anim::Float3 root;
  std::optional<std::array<anim::Float3, anim::kBodyPartCount>> parts;
};

struct BroadcastCameraOptions {
  float ring_half_size = 3.05f;   // behaviour::RingGeometry::half_size
  float top_rope = 1.27f;         // top of the top rope (sim/ring_mesh.hpp: 1.25 m, 2 cm thick)
  float post_top = 1.45f;         // corner posts (sim/ring_mesh.hpp)
  float sight_clearance = 0.10f;  // sight lines pass at least this far above rope or post
  float standoff = 1.0f;          // the eye outside the square this far beyond the ropes
  float look_height = 1.0f;       // the look-at point's height
  float boxer_height = 1.95f;     // each boxer framed as a cylinder this tall (head and raised gloves) ...
  float boxer_radius = 0.45f;     // ... of this radius around his root
  float fov_y_deg = 40, min_fov_y_deg = 14;  // it zooms between these ...
  float fill = 0.8f;                          // ... so that the boxers fill this much of the frame region
  float preferred_pitch_deg = 16, max_pitch_deg = 40;  // looking down at the look-at point
  float max_turn_deg_s = 55;      // the azimuth's rate limit (the issue asks no more than ~60)
  float turn_response = 2.2f;     // rad/s: the azimuth's critically damped response
  float dolly_response = 2.5f;    // rad/s: distance, pitch and look-at point
  float zoom_response = 4.0f;     // rad/s: the lens
  float stay_cost = 0.6f;         // an aim far from the last must be this much cheaper (1: looking along the line)
  float side_cost = 0.3f;         // the other side of the boxers' line must be this much cheaper
  float steep_cost = 1.5f;        // the cost of the ropes needing max_pitch_deg (0 at the preferred pitch)
  float cut_jump_m = 1.0f;        // a boxer farther than this from where he was at the last update: a cut
  // The region of the frame both boxers stay inside, in normalised device coordinates (-1..1, y up).
  float left = -0.9f, right = 0.9f, bottom = -0.88f, top = 0.88f;
};

class BroadcastCamera {
 public:
  explicit BroadcastCamera(const BroadcastCameraOptions& options = {}) : options_(options) {}

  // The next camera after `dt` seconds (the first update, and one after reset(), cuts).
  Camera update(const CameraSubject& red, const CameraSubject& blue, float dt, float aspect);
  Camera update(anim::Float3 red_root, anim::Float3 blue_root, float dt, float aspect);
  // From the bout's evaluated poses (Bout::evaluate_for_drawing()).
  Camera update(const sim::Bout& bout, float dt, float aspect);
  void reset() { have_state_ = false; }

  bool cut() const { return cut_; }             // the last update cut instead of moving smoothly
  int cuts() const { return cuts_; }            // cuts since construction
  float azimuth() const { return heading_; }    // radians: the view's heading, atan2(dx, dz)
  float pitch() const { return pitch_; }        // radians down to the look-at point
  float distance() const { return distance_; }  // metres from the look-at point
  float fov_y_deg() const { return fov_deg_; }
  const BroadcastCameraOptions& options() const { return options_; }
  // The frame region the boxers stay inside (NDC), e.g. what the HUD leaves free.
  void set_frame_region(float left, float right, float bottom, float top);

 private:
  struct Pose {
    float heading, pitch, distance;
    anim::Float3 target;
    float fov_deg;
  };
  Camera camera_of(const Pose& p) const;
  bool sees_over_ropes(const Pose& p, const CameraSubject (&s)[2], bool whole_body) const;
  std::optional<float> min_pitch_for_sight(const Pose& p, const CameraSubject (&s)[2], bool whole_body) const;
  float min_distance(const Pose& p, const CameraSubject (&s)[2], float aspect) const;
  bool frames(const Pose& p, const CameraSubject (&s)[2], float aspect) const;
  float tightest_fov(const Pose& p, const CameraSubject (&s)[2], float aspect) const;
  float aim(const CameraSubject (&s)[2], anim::Float3 look, float aspect, bool cut);

  BroadcastCameraOptions options_;
  bool have_state_ = false, cut_ = false;
  int cuts_ = 0;
  anim::Float3 line_{1, 0, 0};   // red to blue on the canvas (kept while they stand on each other)
  int side_ = 1;                 // the side of that line the camera looks from
  float aim_ = 0;                // the heading the azimuth turns toward
  std::array<anim::Float3, 2> last_roots_{};
  float heading_ = 0, heading_rate_ = 0;
  float pitch_ = 0, pitch_rate_ = 0;
  float distance_ = 0, distance_rate_ = 0;
  float fov_deg_ = 0, fov_rate_ = 0;
  anim::Float3 target_{}, target_rate_{};
};

}  // namespace ringside::viewer
