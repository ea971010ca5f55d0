#include "ringside/retarget/borrow.hpp"

#include <cmath>
#include <set>

#include "ringside/core/vocabulary.hpp"
#include "ringside/mocap/naming.hpp"
#include "ringside/motion/segment.hpp"

namespace ringside::pipeline {

namespace {

std::string action_of(const Animation& a) {
  const auto rs = a.extras.find("ringside");
  if (rs == a.extras.end() || !rs->is_object()) return {};
  const auto act = rs->find("action");
  return act != rs->end() && act->is_string() ? act->get<std::string>() : std::string();
}

bool has_name(const Take& t, const std::string& name) {
  for (const auto& a : t.animations)
    if (a.name == name) return true;
  return false;
}

// The clip as the other stance throws it: tracks mirrored, its action the vocabulary's mirror, its
// events on the partner joints.
Result<Animation> mirrored(const Take& source, const Animation& clip) {
  auto m = mirror_clip(source, clip, clip.name);
  if (!m) return m.error();
  auto& rs = m->extras["ringside"];
  if (const auto id = vocabulary::action_id(action_of(clip)))
    rs["action"] = std::string(vocabulary::action_name(vocabulary::action_info(*id).mirror));
  if (rs.contains("events") && rs["events"].is_array())
    for (auto& e : rs["events"])
      if (e.is_object() && e.contains("joint") && e["joint"].is_string()) e["joint"] = mirror_name(e["joint"].get<std::string>());
  return m;
}

// The action a performer's clip gives another: its own, or its mirror between opposite stances.
std::string provided_action(const std::string& act, bool mirror) {
  if (!mirror) return act;
  const auto id = vocabulary::action_id(act);
  return id ? std::string(vocabulary::action_name(vocabulary::action_info(*id).mirror)) : act;
}

}  // namespace

Status borrow_missing_actions(std::vector<PerformerClips>& performers, const RetargetOptions& options, BorrowReport* report) {
  for (const auto& p : performers)
    if (!p.take) return Error::usage("performer '" + p.id + "' has no take");
  // What each performer captured, before anything is lent.
  std::vector<std::set<std::string>> has(performers.size());
  std::vector<size_t> own(performers.size());
  for (size_t i = 0; i < performers.size(); ++i) {
    own[i] = performers[i].take->animations.size();
    for (const auto& a : performers[i].take->animations)
      if (auto act = action_of(a); !act.empty()) has[i].insert(act);
  }
  for (size_t i = 0; i < performers.size(); ++i) {
    Take& target = *performers[i].take;
    for (size_t j = 0; j < performers.size(); ++j) {
      if (j == i) continue;
      const Take& source = *performers[j].take;
      const bool mirror = performers[j].orthodox != performers[i].orthodox;
      for (size_t k = 0; k < own[j]; ++k) {
        const Animation& clip = source.animations[k];
        const std::string act = provided_action(action_of(clip), mirror);
        if (act.empty() || has[i].count(act)) continue;
        // Only the first performer who has the action lends it.
        bool earlier = false;
        for (size_t e = 0; e < j && !earlier; ++e)
          earlier = e != i && has[e].count(provided_action(act, performers[e].orthodox != performers[i].orthodox));
        if (earlier) continue;
        Result<Animation> in = clip;
        if (mirror) in = mirrored(source, clip);
        if (!in) return in.error();
        RetargetReport r;
        auto out = retarget_clip(source, in.value(), target, options, &r);
        if (!out) return out.error();
        Animation a = std::move(out).value();
        if (has_name(target, a.name)) a.name += "_from_" + performers[j].id;
        const auto& m = r.clips.back();
        auto& flag = a.extras["ringside"]["retargeted"];
        flag["from"] = performers[j].id;
        flag["clip"] = clip.name;
        flag["mirrored"] = mirror;  // thrown from the other stance: its source clip mirrored first
        auto micro = [](double v) { return std::round(v * 1e6) / 1e6; };  // stable bytes
        flag["metrics"] = {{"maxFootSlideM", micro(m.max_foot_slide_m)}, {"sourceFootSlideM", micro(m.source_foot_slide_m)},
                           {"gloveError", micro(m.glove_path_error)},    {"kneeFlips", m.knee_flips},
                           {"elbowFlips", m.elbow_flips},         {"contacts", m.contacts},
                           {"impacts", m.impacts}};
        if (report) report->clips.push_back({performers[i].id, performers[j].id, a.name, clip.name, act, m});
        target.animations.push_back(std::move(a));
      }
    }
  }
  return {};
}

}  // namespace ringside::pipeline
