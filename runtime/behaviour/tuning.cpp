#include "ringside/behaviour/tuning.hpp"

#include <cmath>
#include <string>

namespace ringside::behaviour {

Status BehaviourTuning::validate() const {
  const auto finite = [](float v) { return std::isfinite(v); };
  for (const Ramp* r : {&facing_deg, &threat_m, &tired_fraction, &ropes_m, &range_beyond_m})
    if (!finite(r->full) || !finite(r->zero) || r->full == r->zero)
      return Error::usage("tuning: a ramp needs two different finite ends");
  const auto& o = openness;
  for (float v : {o.reaction, o.punch_before_impact, o.punch_after_impact, o.recover, o.moving, o.block, o.guard, o.tired_bonus})
    if (!(v >= 0 && v <= 1)) return Error::usage("tuning: openness values lie in [0, 1]");
  const auto& f = footwork;
  for (float v : {f.stand_off_m, f.band_m, f.too_close, f.step_in_m, f.cut_off_m})
    if (!(v >= 0 && v <= 5)) return Error::usage("tuning: footwork distances lie in [0, 5] m");
  if (!(f.circle_share >= 0 && f.circle_share <= 1)) return Error::usage("tuning: circleShare lies in [0, 1]");
  const auto& k = punches;
  for (int t = 0; t < 4; ++t)
    if (!(k.base[t] >= 0 && finite(k.base[t]) && k.power[t] >= 0 && finite(k.power[t])))
      return Error::usage("tuning: punch weights must be finite and not negative");
  if (!(k.light_jab >= 0 && finite(k.light_jab))) return Error::usage("tuning: lightJab must be finite and not negative");
  if (!(k.combination_share >= 0 && k.step_out_share >= 0 && k.combination_share * 1.5f + k.step_out_share <= 1.5f))
    return Error::usage("tuning: combinationShare and stepOutShare are shares (together at most 1 for any style)");
  return {};
}

}  // namespace ringside::behaviour
