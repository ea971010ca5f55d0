// The transition measurement (docs/runtime.md): for every ordered pair of the default repertoire's
// clips, play A to its end and switch to B at 100 Hz, and report the largest frame-to-frame change
// of any joint's world velocity at the transition's start: with a cut, a crossfade and
// inertialization, each over the interval given (default 0.2 s).
//   build/bin/ringside_measure_transitions [BOUT.glb] [blend seconds]
#include <cstdio>
#include <cstdlib>

#include "ringside/assets/bout_asset.hpp"
#include "transition_metric.hpp"

using namespace ringside;

int main(int argc, char** argv) {
  const std::string path = argc > 1 ? argv[1] : "build/assets/bout.glb";
  const float blend = argc > 2 ? std::strtof(argv[2], nullptr) : 0.2f;
  auto a = assets::load_bout(path);
  if (!a) {
    std::fprintf(stderr, "%s\n", a.error().format().c_str());
    return 1;
  }
  const auto& set = *a->performers[0].animation;
  std::vector<std::pair<int, int>> pairs, moves;
  for (size_t i = 0; i < set.clips.size(); ++i)
    for (size_t j = 0; j < set.clips.size(); ++j) {
      pairs.emplace_back(int(i), int(j));
      const auto loco = [&](size_t k) { return set.clips[k].action.rfind("step_", 0) == 0 || set.clips[k].action.rfind("turn_", 0) == 0; };
      if (loco(i) && loco(j)) moves.emplace_back(int(i), int(j));
    }
  std::printf("%zu clips; blend %.2f s; largest per-frame change of joint world velocity at the switch, m/s\n", set.clips.size(), blend);
  std::printf("%-22s %8s %8s %8s\n", "pairs / method", "max", "median", "mean");
  for (const auto* group : {&pairs, &moves}) {
    for (auto mode : {anim::TransitionMode::Cut, anim::TransitionMode::Crossfade, anim::TransitionMode::Inertialize}) {
      const auto j = measure_transition_jumps(a->performers[0].animation, *group, mode, blend);
      const char* m = mode == anim::TransitionMode::Cut ? "cut" : mode == anim::TransitionMode::Crossfade ? "crossfade" : "inertialization";
      std::printf("%-6s %-15s %8.2f %8.2f %8.2f   (%zu pairs)\n", group == &pairs ? "all" : "loco", m, j.max, j.median, j.mean, group->size());
    }
  }
  return 0;
}
