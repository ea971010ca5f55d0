#include "ringside/annotations/runtime_forms.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "ringside/annotations/xml.hpp"
#include "ringside/core/vocabulary.hpp"
#include "ringside/infra/format.hpp"

namespace ringside::pipeline {

namespace bv = ringside::vocabulary;
using behaviour::IntentionGenerator;

namespace {

std::string fmt(double v) { return format_number(v, "%.3f"); }
std::string fmt_g(double v) { return format_number(v, "%g"); }

struct Findings {
  const XmlDocument& doc;
  std::vector<LintFinding>& out;
  size_t first = out.size();  // where this kind's findings begin

  void error(int line, const char* code, std::string msg, const char* attr = nullptr) {
    out.push_back({doc.at_line(line, Severity::Error, std::move(msg), attr), code});
  }
  void warning(int line, const char* code, std::string msg, const char* attr = nullptr) {
    out.push_back({doc.at_line(line, Severity::Warning, std::move(msg), attr), code});
  }
  bool any_error() const {
    for (size_t i = first; i < out.size(); ++i)
      if (out[i].where.severity == Severity::Error) return true;
    return false;
  }
  // The runtime's own verdict, where none of the rules above caught what it refuses.
  void runtime(const Status& st, int line) {
    if (!st && !any_error()) error(line, "runtime", st.error().where.message + " (the runtime refuses it)");
  }
};

// The runtime holds these numbers as floats: a finite double beyond a float's range becomes
// infinite there, and a tiny positive one 0.
bool float_overflows(double v) { return std::isfinite(v) && std::fabs(v) > std::numeric_limits<float>::max(); }
bool float_vanishes(double v) { return v > 0 && static_cast<float>(v) == 0.0f; }

int child_line(const XmlDocument& doc, const char* name) {
  for (auto* n : xml_children(doc.root(), name)) return xml_line(n);
  return xml_line(doc.root());
}

}  // namespace

ProfileForm build_profile(const XmlDocument& doc, std::vector<LintFinding>& out) {
  Findings f{doc, out};
  ProfileForm form;
  form.source = read_profile(doc);
  const Profile& p = form.source;
  const auto finite = [&](double v, int line, const char* what, const char* attr) {
    if (!std::isfinite(v)) f.error(line, "non-finite", std::string(what) + " is not finite", attr);
  };
  finite(p.energy.max, p.energy.line, "energy max", "max");
  finite(p.energy.move_drain_per_second, p.energy.line, "moveDrainPerSecond", "moveDrainPerSecond");
  finite(p.energy.punch_drain, p.energy.line, "punchDrain", "punchDrain");
  finite(p.energy.rest_recovery_per_second, p.energy.line, "restRecoveryPerSecond", "restRecoveryPerSecond");
  finite(p.energy.land_boost, p.energy.line, "landBoost", "landBoost");
  if (p.energy.start > p.energy.max)
    f.error(p.energy.line, "range", "energy start " + fmt(p.energy.start) + " exceeds max " + fmt(p.energy.max), "start");
  if (!(p.energy.tired < p.energy.max))
    f.error(p.energy.line, "range", "the tired threshold " + fmt(p.energy.tired) + " must lie below max " + fmt(p.energy.max), "tired");
  if (p.learning.present) {
    const auto& l = p.learning;
    for (double v : {l.reward_step, l.punish_step, l.min_alpha, l.max_alpha})
      if (!std::isfinite(v)) f.error(l.line, "non-finite", "a learning parameter is not finite", "rewardStep");
    if (!(l.min_alpha <= 1 && l.max_alpha >= 1))
      f.error(l.line, "range", "the adjustment bounds must hold 1 (minAlpha " + fmt(l.min_alpha) + ", maxAlpha " + fmt(l.max_alpha) + ")", "minAlpha");
  }
  for (const auto& a : p.adjustments) {
    if (p.learning.present && (a.alpha < p.learning.min_alpha || a.alpha > p.learning.max_alpha))
      f.error(a.line, "range", "adjustment " + fmt(a.alpha) + " lies outside the learning bounds", "alpha");
    if (!bv::is_condition(a.condition))
      f.error(a.line, "unknown-condition", "adjustment of unknown condition '" + a.condition + "'", "condition");
    if (!std::isfinite(a.alpha)) f.error(a.line, "non-finite", "adjustment alpha is not finite", "alpha");
  }

  // What BoxerProfile::validate and IntentionGenerator::create refuse, at the number's own place: the
  // schema admits NaN and INF (xs:double), and the runtime's numbers are floats.
  const auto unit = [&](double v, const char* name) {
    if (!(v >= 0 && v <= 1)) f.error(child_line(doc, name), "range", std::string(name) + " " + fmt_g(v) + " lies outside [0, 1]");
  };
  unit(p.skill, "skill");
  unit(p.style, "style");
  unit(p.strength, "strength");
  if (!std::isfinite(p.energy.start)) f.error(p.energy.line, "non-finite", "energy start is not finite", "start");
  const auto as_float = [&](double v, int line, const std::string& what, const char* attr) {
    if (float_overflows(v))
      f.error(line, "range", what + " " + fmt_g(v) + " is beyond the runtime's range (a float, at most 3.4e38)", attr);
    else if (float_vanishes(v))
      f.error(line, "range", what + " " + fmt_g(v) + " is 0 in the runtime (a float), which needs it positive", attr);
  };
  const auto& e = p.energy;
  as_float(e.max, e.line, "energy max", "max");
  const std::pair<double, const char*> energy_fields[] = {{e.start, "start"}, {e.move_drain_per_second, "moveDrainPerSecond"},
                                                         {e.punch_drain, "punchDrain"}, {e.rest_recovery_per_second, "restRecoveryPerSecond"},
                                                         {e.land_boost, "landBoost"}, {e.tired, "tired"}};
  for (const auto& [v, name] : energy_fields)
    if (float_overflows(v)) as_float(v, e.line, name, name);
  if (p.learning.present) {
    const auto& l = p.learning;
    const std::pair<double, const char*> learning_fields[] = {
        {l.reward_step, "rewardStep"}, {l.punish_step, "punishStep"}, {l.min_alpha, "minAlpha"}, {l.max_alpha, "maxAlpha"}};
    for (const auto& [v, name] : learning_fields)
      if (float_overflows(v) || (name[0] == 'm' && float_vanishes(v))) as_float(v, l.line, name, name);
  }
  for (const auto& a : p.adjustments) as_float(a.alpha, a.line, "adjustment alpha", "alpha");

  behaviour::BoxerProfile& b = form.boxer;
  b.name = p.name;
  b.skill = static_cast<float>(p.skill), b.style = static_cast<float>(p.style), b.strength = static_cast<float>(p.strength);
  b.energy = {static_cast<float>(e.max), static_cast<float>(e.start), static_cast<float>(e.move_drain_per_second),
              static_cast<float>(e.punch_drain), static_cast<float>(e.rest_recovery_per_second), static_cast<float>(e.land_boost),
              static_cast<float>(e.tired)};
  b.orthodox = p.handedness != "left";
  b.captured_stance = p.handedness == "captured";
  b.performer = p.performer;
  for (const auto& a : p.adjustments)
    if (auto c = bv::condition_id(a.condition)) b.adjustments[static_cast<int>(*c)] = static_cast<float>(a.alpha);
  if (p.learning.present)
    b.learning = {static_cast<float>(p.learning.reward_step), static_cast<float>(p.learning.punish_step),
                  static_cast<float>(p.learning.min_alpha), static_cast<float>(p.learning.max_alpha)};
  f.runtime(b.validate(), p.line);
  behaviour::IntentionTree one_leaf;
  one_leaf.nodes.push_back({true});
  if (auto g = IntentionGenerator::create(one_leaf, b.learning); !g)
    f.runtime(g.error(), p.learning.present ? p.learning.line : p.line);
  return form;
}

behaviour::IntentionTree build_intention_tree(const XmlDocument& doc, std::vector<LintFinding>& out) {
  Findings f{doc, out};
  const IntentionTree t = read_intention_tree(doc);
  std::set<std::string> chosen;
  bool too_deep = false;
  // Walk every path: names known, no condition tested twice on one path, and no deeper than the
  // generator walks (IntentionGenerator::kMaxDepth conditions from the root; the intention takes no step).
  struct Step {
    int node, depth;
    std::vector<std::string> path;
  };
  std::vector<Step> stack{{0, 1, {}}};
  while (!stack.empty() && !t.nodes.empty()) {
    auto [i, depth, path] = stack.back();
    stack.pop_back();
    const auto& n = t.nodes[i];
    if (!n.leaf && depth > IntentionGenerator::kMaxDepth && !too_deep) {
      too_deep = true;
      f.error(n.line, "depth",
              "the tree is deeper than the runtime walks: " + std::to_string(depth) + " conditions from the root to here, at most " +
                  std::to_string(IntentionGenerator::kMaxDepth),
              "condition");
    }
    if (n.leaf) {
      if (!bv::is_intention(n.name)) f.error(n.line, "unknown-intention", "unknown intention '" + n.name + "'", "name");
      chosen.insert(n.name);
      continue;
    }
    if (!bv::is_condition(n.name)) f.error(n.line, "unknown-condition", "unknown condition '" + n.name + "'", "condition");
    else if (std::find(path.begin(), path.end(), n.name) != path.end())
      f.warning(n.line, "repeated-condition", "condition '" + n.name + "' is tested again on the same path", "condition");
    path.push_back(n.name);
    if (n.then_child >= 0) stack.push_back({n.then_child, depth + 1, path});
    if (n.else_child >= 0) stack.push_back({n.else_child, depth + 1, path});
  }
  for (const auto& i : bv::kIntentions)
    if (!chosen.count(std::string(i.name)))
      f.warning(t.nodes.empty() ? 0 : t.nodes[0].line, "unreachable-intention",
                "intention '" + std::string(i.name) + "' is never chosen: its behaviour routine would never run");

  behaviour::IntentionTree tree;
  for (const auto& n : t.nodes) {
    behaviour::IntentionTree::Node m;
    m.leaf = n.leaf;
    m.then_child = n.then_child, m.else_child = n.else_child;
    if (n.leaf) {
      if (auto i = bv::intention_id(n.name)) m.intention = *i;
    } else if (auto c = bv::condition_id(n.name)) {
      m.condition = static_cast<int>(*c);
    }
    tree.nodes.push_back(m);
  }
  f.runtime(tree.validate(), xml_line(doc.root()));
  return tree;
}

std::vector<TuningField> tuning_fields(TuningForm& t) {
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

TuningForm build_tuning(const XmlDocument& doc, std::vector<LintFinding>& out) {
  Findings f{doc, out};
  const Tuning t = read_tuning(doc);
  const auto at = [&](const std::string& name) { return t.find(name); };
  // The relations between numbers the schema cannot state (the structs' validate() rules), compared
  // as the runtime compares them: in floats.
  for (const auto& v : t.values) {
    if (float_overflows(v.value))
      f.error(v.line, "range", v.name + " " + fmt_g(v.value) + " is beyond the runtime's range (a float, at most 3.4e38)",
              v.attribute.c_str());
    if (v.attribute != "full" || v.name.rfind("behaviour.ramps.", 0) != 0) continue;
    const auto* zero = at(v.name.substr(0, v.name.size() - 4) + "zero");
    if (zero && static_cast<float>(zero->value) == static_cast<float>(v.value))
      f.error(v.line, "ramp-ends", "ramp " + v.name.substr(16, v.name.size() - 21) + ": full and zero are both " + fmt(v.value) +
                                       " (a ramp falls from full to zero: its ends differ)", "zero");
  }
  const auto *rise_min = at("rules.count.riseMinS"), *rise_max = at("rules.count.riseMaxS"), *count = at("rules.count.countS");
  if (rise_min && rise_max && rise_min->value > rise_max->value)
    f.error(rise_min->line, "count", "riseMinS " + fmt(rise_min->value) + " exceeds riseMaxS " + fmt(rise_max->value), "riseMinS");
  if (rise_max && count && !(rise_max->value < count->value && static_cast<float>(rise_max->value) < static_cast<float>(count->value)))
    f.error(rise_max->line, "count", "riseMaxS " + fmt(rise_max->value) + " must lie below the count, countS " + fmt(count->value) +
                                         " (a boxer who beats the count rises before it ends)", "riseMaxS");
  const auto *combination = at("behaviour.punches.combinationShare"), *step_out = at("behaviour.punches.stepOutShare");
  if (combination && step_out) {
    const double sum = combination->value * 1.5 + step_out->value;
    // The runtime's sum is in floats: 0.85 and 0.225 make 1.5000001 there.
    const float float_sum = static_cast<float>(combination->value) * 1.5f + static_cast<float>(step_out->value);
    if (sum > 1.5 + 1e-9 || float_sum > 1.5f)
      f.error(combination->line, "shares", "combinationShare x 1.5 + stepOutShare is " +
                                               (sum > 1.5 + 1e-9 ? fmt(sum) : format_number(float_sum, "%.8g") + " in the runtime's floats") +
                                               ", over 1.5: for an out-fighter the two shares would exceed 1", "combinationShare");
  }

  TuningForm form;
  const int root_line = xml_line(doc.root());
  for (auto& field : tuning_fields(form)) {
    const auto* v = t.find(field.name);
    // The schema requires every number; a name missing here is a schema and table out of step.
    if (!v) {
      f.error(root_line, "runtime", std::string("tuning: no ") + field.name);
      continue;
    }
    if (field.f) *field.f = static_cast<float>(v->value);
    else *field.i = static_cast<int>(std::clamp(v->value, -1e9, 1e9));
  }
  f.runtime(form.behaviour.validate(), root_line);
  f.runtime(form.rules.validate(), root_line);
  return form;
}

}  // namespace ringside::pipeline
