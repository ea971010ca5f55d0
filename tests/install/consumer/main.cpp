// A short bout through the installed runtime only: load a bout asset, create the two boxers, fight
// one short round, print the result on one line (checked by the test install.consumer_runs_a_bout).
#include <cstdio>

#include "ringside/assets/bout_asset.hpp"
#include "ringside/sim/bout.hpp"
using namespace ringside;

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: ringside_consumer BOUT.glb\n");
    return 2;
  }
  auto asset = assets::load_bout(argv[1]);
  if (!asset) {
    std::fprintf(stderr, "%s\n", asset.error().format().c_str());
    return 1;
  }
  sim::BoutConfig config;
  config.rounds = 1;
  config.round_s = 20;
  config.seed = 7;
  // The consumer's own small tree (the shipped annotations/intention_tree.xml is the tools' to read):
  // attack when facing the opponent, else turn to him.
  using behaviour::Intention;
  behaviour::IntentionTree tree;
  tree.nodes = {{false, static_cast<int>(behaviour::Condition::Facing), Intention::FaceOpponent, 1, 2},
                {true, -1, Intention::Attack, -1, -1},
                {true, -1, Intention::FaceOpponent, -1, -1}};
  auto bout = sim::Bout::create(asset->performers[0].animation, {}, {}, tree, config);
  if (!bout) {
    std::fprintf(stderr, "%s\n", bout.error().format().c_str());
    return 1;
  }
  const sim::BoutResult result = bout->run();
  const char* winner = result.winner == 0 ? "red" : result.winner == 1 ? "blue" : "nobody";
  std::printf("consumer: %zu clips, a bout of %.2f s, %s won, points %.1f-%.1f\n", asset->performers[0].animation->clips.size(), result.time,
              winner, result.points[0], result.points[1]);
  return 0;
}
