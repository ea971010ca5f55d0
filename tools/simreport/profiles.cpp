#include "ringside/simreport/profiles.hpp"

#include <utility>

#include "ringside/annotations/lint.hpp"
#include "ringside/annotations/xml.hpp"
#include "ringside/infra/file_io.hpp"
#include "ringside/simreport/report.hpp"

namespace ringside::simreport {

using namespace ringside::behaviour;

namespace {

// Lints an annotation file (an error stops, with its line) and parses it.
Result<pipeline::XmlDocument> linted(const std::string& path, const char* kind, const char* what) {
  auto lint = pipeline::lint_file(path);
  if (!lint) return lint.error();
  if (lint->kind != kind) return Error::input(path, 0, 0, std::string("is not ") + what + " (root element <" + lint->kind + ">)");
  for (const auto& f : lint->findings)
    if (f.where.severity == Severity::Error) return Error{ErrorKind::BadInput, f.where};
  auto text = pipeline::read_file(path);
  if (!text) return text.error();
  return pipeline::XmlDocument::parse(std::move(text).value(), path);
}

BoxerProfile::Energy energy_of(const pipeline::Profile::Energy& e) {
  return {static_cast<float>(e.max), static_cast<float>(e.start), static_cast<float>(e.move_drain_per_second),
          static_cast<float>(e.punch_drain), static_cast<float>(e.rest_recovery_per_second),
          static_cast<float>(e.land_boost), static_cast<float>(e.tired)};
}

}  // namespace

Result<BoxerProfile> load_profile(const std::string& path, pipeline::Profile* source) {
  auto doc = linted(path, "profile", "a profile");
  if (!doc) return doc.error();
  const auto p = pipeline::read_profile(doc.value());
  if (source) *source = p;
  BoxerProfile b;
  b.name = p.name;
  b.skill = static_cast<float>(p.skill), b.style = static_cast<float>(p.style), b.strength = static_cast<float>(p.strength);
  b.energy = energy_of(p.energy);
  b.orthodox = p.handedness != "left";
  b.captured_stance = p.handedness == "captured";
  b.performer = p.performer;
  for (const auto& a : p.adjustments)
    if (auto c = vocabulary::condition_id(a.condition)) b.adjustments[static_cast<int>(*c)] = static_cast<float>(a.alpha);
  if (p.learning.present)
    b.learning = {static_cast<float>(p.learning.reward_step), static_cast<float>(p.learning.punish_step),
                  static_cast<float>(p.learning.min_alpha), static_cast<float>(p.learning.max_alpha)};
  if (auto st = b.validate(); !st) return Error::input(path, p.line, 0, st.error().where.message);
  return b;
}

Result<IntentionTree> load_tree(const std::string& path) {
  if (path.empty()) return Error::usage("no intention tree file given (the shipped one is annotations/intention_tree.xml)");
  auto doc = linted(path, "intentionTree", "an intention tree");
  if (!doc) return doc.error();
  const auto t = pipeline::read_intention_tree(doc.value());
  IntentionTree out;
  for (const auto& n : t.nodes) {
    IntentionTree::Node m;
    m.leaf = n.leaf;
    m.then_child = n.then_child, m.else_child = n.else_child;
    if (n.leaf) {
      if (auto i = vocabulary::intention_id(n.name)) m.intention = *i;
    } else {
      if (auto c = vocabulary::condition_id(n.name)) m.condition = static_cast<int>(*c);
    }
    out.nodes.push_back(m);
  }
  if (auto st = out.validate(); !st) return Error::input(path, 0, 0, st.error().where.message);
  return out;
}

std::vector<TuningField> tuning_fields(Tuning& t) {
  auto& b = t.behaviour;
  auto& r = t.rules;
  std::vector<TuningField> f = {
      {"behaviour.ramps.facingDeg.full", &b.facing_deg.full}, {"behaviour.ramps.facingDeg.zero", &b.facing_deg.zero},
      {"behaviour.ramps.threatM.full", &b.threat_m.full}, {"behaviour.ramps.threatM.zero", &b.threat_m.zero},
      {"behaviour.ramps.tiredFraction.full", &b.tired_fraction.full}, {"behaviour.ramps.tiredFraction.zero", &b.tired_fraction.zero},
      {"behaviour.ramps.ropesM.full", &b.ropes_m.full}, {"behaviour.ramps.ropesM.zero", &b.ropes_m.zero},
      {"behaviour.ramps.rangeBeyondM.full", &b.range_beyond_m.full}, {"behaviour.ramps.rangeBeyondM.zero", &b.range_beyond_m.zero},
      {"behaviour.openness.reaction", &b.openness.reaction},
      {"behaviour.openness.punchBeforeImpact", &b.openness.punch_before_impact},
      {"behaviour.openness.punchAfterImpact", &b.openness.punch_after_impact},
      {"behaviour.openness.recover", &b.openness.recover},
      {"behaviour.openness.moving", &b.openness.moving},
      {"behaviour.openness.block", &b.openness.block},
      {"behaviour.openness.guard", &b.openness.guard},
      {"behaviour.openness.tiredBonus", &b.openness.tired_bonus},
      {"behaviour.footwork.standOffM", &b.footwork.stand_off_m},
      {"behaviour.footwork.bandM", &b.footwork.band_m},
      {"behaviour.footwork.tooClose", &b.footwork.too_close},
      {"behaviour.footwork.stepInM", &b.footwork.step_in_m},
      {"behaviour.footwork.circleShare", &b.footwork.circle_share},
      {"behaviour.footwork.cutOffM", &b.footwork.cut_off_m},
      {"behaviour.punches.lightJab", &b.punches.light_jab},
      {"behaviour.punches.combinationShare", &b.punches.combination_share},
      {"behaviour.punches.stepOutShare", &b.punches.step_out_share},
      {"rules.timing.decisionPeriodS", &r.decision_period_s},
      {"rules.timing.impactWindowS", &r.impact_window_s},
      {"rules.timing.contactPeriodS", &r.contact_period_s},
      {"rules.punches.headFactor", &r.head_factor},
      {"rules.punches.energyPerDamage", &r.energy_per_damage},
      {"rules.punches.heavyReactionDamage", &r.heavy_reaction_damage},
      {"rules.punches.blockConeDeg", &r.block_cone_deg},
      {"rules.knockdowns.points", &r.knockdown_points},
      {"rules.knockdowns.hurtGain", &r.hurt_gain},
      {"rules.knockdowns.hurtRestHealing", &r.hurt_rest_healing},
      {"rules.knockdowns.bodyFactor", &r.body_factor},
      {"rules.knockdowns.tiredFactor", &r.tired_factor},
      {"rules.knockdowns.stop", nullptr, &r.knockdowns_stop},
      {"rules.count.countS", &r.count_s},
      {"rules.count.riseMinS", &r.rise_min_s},
      {"rules.count.riseMaxS", &r.rise_max_s},
      {"rules.count.countedOutBase", &r.counted_out_base},
      {"rules.count.countedOutPerKnockdown", &r.counted_out_per_knockdown},
      {"rules.count.countedOutHurt", &r.counted_out_hurt},
      {"rules.count.downRecovery", &r.down_recovery},
      {"rules.count.neutralCornerInsetM", &r.neutral_corner_inset_m},
      {"rules.aim.skillSpread", &r.skill_spread},
      {"rules.aim.defence", &r.defence},
      {"rules.aim.missClearanceM", &r.miss_clearance_m},
      {"rules.aim.contactToleranceM", &r.contact_tolerance_m},
  };
  // The four punch types, in the order of the structs' arrays (jab, cross, hook, uppercut).
  static const char* const kBehaviourPunches[4][2] = {{"behaviour.punches.jab.base", "behaviour.punches.jab.power"},
                                                      {"behaviour.punches.cross.base", "behaviour.punches.cross.power"},
                                                      {"behaviour.punches.hook.base", "behaviour.punches.hook.power"},
                                                      {"behaviour.punches.uppercut.base", "behaviour.punches.uppercut.power"}};
  static const char* const kRulePunches[4][5] = {
      {"rules.punches.jab.damage", "rules.punches.jab.points", "rules.punches.jab.knockdownChance", "rules.punches.jab.headShare",
       "rules.punches.jab.accuracy"},
      {"rules.punches.cross.damage", "rules.punches.cross.points", "rules.punches.cross.knockdownChance", "rules.punches.cross.headShare",
       "rules.punches.cross.accuracy"},
      {"rules.punches.hook.damage", "rules.punches.hook.points", "rules.punches.hook.knockdownChance", "rules.punches.hook.headShare",
       "rules.punches.hook.accuracy"},
      {"rules.punches.uppercut.damage", "rules.punches.uppercut.points", "rules.punches.uppercut.knockdownChance",
       "rules.punches.uppercut.headShare", "rules.punches.uppercut.accuracy"}};
  for (int k = 0; k < 4; ++k) {
    f.push_back({kBehaviourPunches[k][0], &b.punches.base[k]});
    f.push_back({kBehaviourPunches[k][1], &b.punches.power[k]});
    f.push_back({kRulePunches[k][0], &r.damage[k]});
    f.push_back({kRulePunches[k][1], &r.points[k]});
    f.push_back({kRulePunches[k][2], &r.knockdown_chance[k]});
    f.push_back({kRulePunches[k][3], &r.head_share[k]});
    f.push_back({kRulePunches[k][4], &r.accuracy[k]});
  }
  return f;
}

Result<Tuning> load_tuning(const std::string& path) {
  if (path.empty()) return Error::usage("no tuning file given (the shipped one is annotations/tuning.xml)");
  auto doc = linted(path, "tuning", "a tuning file");
  if (!doc) return doc.error();
  const auto values = pipeline::read_tuning(doc.value());
  Tuning t;
  for (auto& field : tuning_fields(t)) {
    const auto* v = values.find(field.name);
    // The schema requires every number; a name missing here is a schema and table out of step.
    if (!v) return Error::input(path, 0, 0, std::string("tuning: no ") + field.name);
    if (field.f) *field.f = static_cast<float>(v->value);
    else *field.i = static_cast<int>(v->value);
  }
  const int root_line = pipeline::xml_line(doc->root());
  if (auto st = t.behaviour.validate(); !st) return Error::input(path, root_line, 0, st.error().where.message);
  if (auto st = t.rules.validate(); !st) return Error::input(path, root_line, 0, st.error().where.message);
  return t;
}

pipeline::Profile with_learned_adjustments(const pipeline::Profile& source, const BoxerProfile& learned) {
  auto p = source;
  p.adjustments.clear();
  for (int k = 0; k < kConditionCount; ++k) p.adjustments.push_back({std::string(vocabulary::kConditions[k].name), round6(learned.adjustments[k]), 0});
  if (!p.learning.present) {
    const auto& l = learned.learning;
    p.learning = {true, round6(l.reward_step), round6(l.punish_step), round6(l.min_alpha), round6(l.max_alpha), 0};
  }
  return p;
}

}  // namespace ringside::simreport
