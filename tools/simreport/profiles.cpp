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
  if (path.empty()) return IntentionTree::reconstructed_default();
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
