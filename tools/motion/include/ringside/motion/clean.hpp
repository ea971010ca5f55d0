// `ringside clean`: the stages between a raw take and a good bout (docs/clean.md), each measured and
// each switchable: trimming of leading/trailing calibration and idle frames, quaternion continuity,
// a zero-phase low-pass filter in the rotations' tangent space, foot-contact detection, and foot
// locking by two-bone IK. Works on a take as ingest writes it (every track keyed at the frames).
#pragma once

#include <string>
#include <vector>

#include "ringside/core/error.hpp"
#include "ringside/annotations/annotations.hpp"
#include "ringside/pictures/raster.hpp"
#include "ringside/mocap/take.hpp"

namespace ringside::pipeline {

struct CleanOptions {
  bool trim = true;
  bool continuity = true;
  bool filter = true;
  double filter_hz = 0;          // 0: chosen from the take's measured noise (residual analysis)
  bool contacts = true;
  bool lock_feet = false;
  // Trimming: a frame is idle when the body's mean joint speed (relative to the hips, smoothed over
  // 0.25 s) is under idle_speed; a calibration frame holds both arms straight out along the
  // shoulder line (T- or A-pose). margin_s of motion before the first and after the last active
  // frame is kept.
  double idle_speed = 0.08;      // m/s
  double margin_s = 0.1;
  // Punch peaks may change by at most this fraction (the filter's cutoff is raised until they do).
  double punch_bound = 0.04;
  // Contact detection on each foot's ball (the joint after the ankle), hysteresis in height above
  // the floor and horizontal speed; contacts shorter than min_contact_s are dropped.
  double contact_on_height = 0.05, contact_off_height = 0.07;  // metres above the floor
  double contact_on_speed = 0.35, contact_off_speed = 0.6;      // m/s
  double min_contact_s = 0.06;
  double lock_blend_s = 0.15;    // foot locks blend out over this long after a contact
  // Clips that trimming must keep and punches to report (repertoire clips of this take), if given.
  const Repertoire* repertoire = nullptr;
  std::string take_id;
};

// The options a take manifest's <clean> element asks for (pack and the main job use them).
CleanOptions clean_options(const CleanSpec& spec);

struct FootContact {
  int foot = 0;                  // 0 left, 1 right
  int node = -1;                 // the contact point (the ball of the foot)
  double start = 0, end = 0;     // seconds, the cleaned take's own time
};

struct PunchPeak {
  std::string clip;
  double before = 0, after = 0;  // peak fist speed relative to the hips, m/s
  double change() const { return before > 0 ? after / before - 1 : 0; }
};

struct SlidingStats {
  int contacts = 0;
  double seconds = 0, travel_m = 0, worst_cm = 0;
  double cm_per_contact() const { return contacts ? travel_m * 100 / contacts : 0; }
  double cm_per_second() const { return seconds > 0 ? travel_m * 100 / seconds : 0; }
};

struct CleanReport {
  struct Trim {
    bool applied = false;
    double start = 0, end = 0;           // kept range, seconds of the input take
    double input_duration = 0;
    std::string start_reason, end_reason;
  } trim;
  int flips_fixed = 0;
  struct Filter {
    bool applied = false;
    double cutoff_hz = 0;
    bool chosen = false;                 // chosen from the noise (else given)
    std::string evidence;
    double noise_deg = 0;                // residual analysis: estimated noise RMS
    std::vector<std::pair<double, double>> residuals;  // cutoff Hz, residual RMS degrees
  } filter;
  // Jitter, m/s^3 (RMS over joints and frames): the input, after the filter, and at the end (with
  // --lock-feet the locks' pinning and catching up add some back).
  double jitter_before = 0, jitter_filtered = 0, jitter_after = 0;
  std::vector<PunchPeak> punches;
  std::vector<FootContact> contacts;
  SlidingStats sliding_before, sliding_after;          // after: with --lock-feet
  double ik_worst_error_mm = 0;                         // locked ankle vs its target, where reachable
  int ik_unreachable = 0, knee_flips = 0;
  std::vector<Diagnostic> warnings;
};

// Cleans animation 0 of `take`. The result's extras.ringside.clean records what was done (cut times,
// cutoff, contacts); `segment` reads the cut times and contacts from there.
Result<Take> clean_take(const Take& take, const CleanOptions& options, CleanReport* report = nullptr);

// The stages, for tests and for tools that need one alone.
// Calibration and idle frames to trim: the kept [start, end] in seconds.
CleanReport::Trim find_trim(const Take& take, const CleanOptions& options);
// Makes every rotation track's consecutive keys lie in one hemisphere; returns the flips fixed.
int fix_continuity(Animation& anim);
// Zero-phase low-pass of every rotation track (in the tangent space at each key) and translation
// track, windowed-sinc FIR with reflected ends.
void lowpass(Animation& anim, double rate, double cutoff_hz);
std::vector<FootContact> detect_contacts(const Take& take, const CleanOptions& options);
// Metrics (docs/clean.md) of one animation of the take, sampled at the take's frame rate.
SlidingStats measure_sliding(const Take& take, const std::vector<FootContact>& contacts, int animation = 0);
double measure_jitter(const Take& take, int animation = 0);
// Pins each contact's ball of the foot where the contact began (two-bone IK on hip-knee-ankle,
// the foot's world orientation kept), blended out after the contact.
Status lock_feet(Take& take, const std::vector<FootContact>& contacts, const CleanOptions& options, CleanReport& report);

// A clip's foot contacts: its contact events with a duration (what segment writes from clean's).
std::vector<FootContact> clip_contacts(const Take& take, int animation);
// The contacts stored in a cleaned take's extras (empty when there are none).
std::vector<FootContact> stored_contacts(const Take& take);
// Seconds of the source take before the cleaned take's time 0 (0 when it was not trimmed).
double trim_offset(const Take& take);

// Before/after picture over [from, to] s of the cleaned take's time (docs/clean.md): the jitteriest
// joint's height, and one foot's ball height and horizontal speed with its contacts shaded. `before`
// is the input take (its time shifted by the trim), `after` the cleaned one.
Image plot_clean(const Take& before, const Take& after, const std::vector<FootContact>& contacts, double from, double to);

}  // namespace ringside::pipeline
