// Each performer's repertoire completed from the others': for every action one performer has no
// clip of and another has, the other's clips of it retargeted onto his skeleton (retarget.hpp) and
// flagged as such. Which action a clip performs is read from its extras.ringside.action, so no
// action is named here: what a performer lacks is whatever his takes did not capture.
#pragma once

#include <string>
#include <vector>

#include "ringside/core/error.hpp"
#include "ringside/mocap/take.hpp"
#include "ringside/retarget/retarget.hpp"

namespace ringside::pipeline {

// One performer: his skeleton and clips (Take::animations, as segment cuts them), and the stance
// they were captured in.
struct PerformerClips {
  std::string id;
  Take* take = nullptr;
  bool orthodox = true;
};

struct BorrowedClip {
  std::string performer;      // who plays it now
  std::string from;           // whose capture it is
  std::string clip;           // its name in the performer's clips
  std::string source_clip;    // its name in the source performer's
  std::string action;
  RetargetClipMetrics metrics;
};

struct BorrowReport {
  std::vector<BorrowedClip> clips;
};

// Appends to each performer's take the clips of the actions only others have: from the first
// performer (in order) who has the action, every clip of it. Borrowed clips keep their name unless
// the performer has one of that name already (then "<name>_from_<performer>"); their
// extras.ringside.retargeted = {from: source performer, clip: source clip, legScale, metrics}.
// Only captured and derived clips count as having an action: a borrowed one is never lent on.
// Between performers of opposite stances a clip is mirrored first (mirror_clip; its action becomes
// the vocabulary's mirror, step_left a step_right, its events' joints their partners), so that a
// southpaw's borrowed punch is thrown from his own stance, with his own lead and rear hands.
Status borrow_missing_actions(std::vector<PerformerClips>& performers, const RetargetOptions& options,
                              BorrowReport* report = nullptr);

}  // namespace ringside::pipeline
