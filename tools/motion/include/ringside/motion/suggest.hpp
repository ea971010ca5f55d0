// `ringside segment --suggest`: proposes a draft repertoire from a take's motion features: cut points,
// the likely kind of each move, punch impacts and foot contacts, and attribute weights measured by
// the formulas of docs/annotations.md ("Attribute weights").
#pragma once

#include <string>
#include <vector>

#include "ringside/annotations/annotations.hpp"
#include "ringside/motion/features.hpp"

namespace ringside::pipeline {

struct MoveContext {
  int striking_hand = -1;  // 0 left, 1 right for punches
};

// Attribute weights for the move over [start, end] seconds, measured on the features.
std::vector<ClipAttribute> measure_attributes(const Features& f, const BodyMap& body, double start, double end,
                                              const std::string& action, const MoveContext& ctx);
// The striking hand of a punch clip: the hand whose arm extends most.
int striking_hand(const Features& f, double start, double end);

struct SuggestReport {
  int lead_hand = 0;            // 0 left (orthodox), 1 right
  double standing_height = 0;   // median root height, metres
  double calibration_end = 0;   // seconds skipped at the start (T-pose), 0 if none
  // Where the boxer faces: the mean direction of the punches (root to fist at impact) relative to the
  // hips' forward, degrees (positive towards the hips' left). A side-on stance makes it large; steps
  // are classified in this frame, so "forward" is towards the opponent.
  double stance_offset = 0;
};

// Proposes clips (captured only) for take `take_id`; their times are in seconds of the take.
std::vector<ClipSpec> suggest_clips(const Take& take, const BodyMap& body, const Features& f, const std::string& take_id,
                                    SuggestReport* report = nullptr);

// Writes a repertoire document (draft="true" when `draft`), atomically.
std::string repertoire_xml(const std::vector<ClipSpec>& clips, const std::string& manifest, bool draft,
                           const std::string& description);

}  // namespace ringside::pipeline
