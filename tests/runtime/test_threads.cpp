// What may run on several threads at once (docs/runtime.md, "Threads"): separate Bouts (and so
// separate Boxers and Actors) on separate threads, sharing one immutable AnimationSet. Two bouts run
// on two std::threads must give exactly what the same bouts give one after the other: nothing an
// Actor or Boxer writes is shared through the set.
#include <gtest/gtest.h>

#include <thread>
#include <vector>

#include "ringside/assets/bout_asset.hpp"
#include "ringside/sim/bout.hpp"
#include "shipped_tree.hpp"

using namespace ringside;

namespace {

struct BoutRecord {
  sim::BoutResult result;
  std::vector<sim::BoutEvent> log;
};

BoutRecord run_bout(std::shared_ptr<const anim::AnimationSet> set, std::uint64_t seed) {
  sim::BoutConfig cfg;
  cfg.rounds = 1;
  cfg.round_s = 30;
  cfg.seed = seed;
  cfg.learn = true;
  cfg.keep_log = true;
  cfg.measure_motion = true;
  behaviour::BoxerProfile puncher;
  puncher.style = 0.9f, puncher.strength = 0.9f;
  auto bout = sim::Bout::create(std::move(set), behaviour::BoxerProfile{}, puncher,
                                ringside_test::shipped_tree(), cfg);
  EXPECT_TRUE(bout.ok()) << (bout.ok() ? "" : bout.error().format());
  BoutRecord r;
  r.result = bout.value().run();
  r.log = bout.value().log();
  return r;
}

// Everything a bout reports, compared exactly (floats included: the same operations in the same
// order give the same bits).
void expect_same(const BoutRecord& a, const BoutRecord& b) {
  EXPECT_EQ(a.result.winner, b.result.winner);
  EXPECT_EQ(a.result.method, b.result.method);
  EXPECT_EQ(a.result.time, b.result.time);
  EXPECT_EQ(a.result.points, b.result.points);
  EXPECT_EQ(a.result.adjustments, b.result.adjustments);
  EXPECT_EQ(a.result.final_energy, b.result.final_energy);
  for (int i = 0; i < 2; ++i) {
    EXPECT_EQ(a.result.stats[i].thrown, b.result.stats[i].thrown);
    EXPECT_EQ(a.result.stats[i].hits_taken, b.result.stats[i].hits_taken);
    EXPECT_EQ(a.result.stats[i].intention_time, b.result.stats[i].intention_time);
    EXPECT_EQ(a.result.stats[i].energy_sum, b.result.stats[i].energy_sum);
    EXPECT_EQ(a.result.motion[i].sliding_m, b.result.motion[i].sliding_m);
    EXPECT_EQ(a.result.motion[i].jitter, b.result.motion[i].jitter);
  }
  ASSERT_EQ(a.log.size(), b.log.size());
  for (size_t k = 0; k < a.log.size(); ++k) {
    const auto &x = a.log[k], &y = b.log[k];
    ASSERT_TRUE(x.type == y.type && x.time == y.time && x.boxer == y.boxer && x.intention == y.intention &&
                x.clip == y.clip && x.punch == y.punch && x.outcome == y.outcome && x.damage == y.damage)
        << "event " << k;
  }
}

}  // namespace

TEST(Threads, TwoBoutsOnTwoThreadsGiveWhatTheyGiveOneAfterTheOther) {
  auto asset = assets::load_bout(RINGSIDE_MINI_BOUT);
  ASSERT_TRUE(asset.ok()) << asset.error().format();
  const std::shared_ptr<const anim::AnimationSet> set = asset.value().performers[0].animation;
  const std::uint64_t seeds[2] = {7, 8};

  BoutRecord sequential[2], parallel[2];
  for (int i = 0; i < 2; ++i) sequential[i] = run_bout(set, seeds[i]);
  {
    std::vector<std::thread> threads;
    for (int i = 0; i < 2; ++i) threads.emplace_back([&parallel, &set, &seeds, i] { parallel[i] = run_bout(set, seeds[i]); });
    for (auto& t : threads) t.join();
  }
  ASSERT_GT(sequential[0].log.size(), 10u) << "the bouts do something";
  for (int i = 0; i < 2; ++i) {
    SCOPED_TRACE(i);
    expect_same(sequential[i], parallel[i]);
  }
}

// With const meaning const (no mutable member, no const method that writes), two threads may read
// one Bout, and so its Boxers and Actors, through const at once: what each reads is what one
// reader alone reads.
TEST(Threads, TwoThreadsReadingOneBoutThroughConstReadWhatOneReads) {
  auto asset = assets::load_bout(RINGSIDE_MINI_BOUT);
  ASSERT_TRUE(asset.ok()) << asset.error().format();
  sim::BoutConfig cfg;
  cfg.seed = 3;
  auto created = sim::Bout::create(asset.value().performers[0].animation, behaviour::BoxerProfile{}, behaviour::BoxerProfile{},
                                   ringside_test::shipped_tree(), cfg);
  ASSERT_TRUE(created.ok()) << created.error().format();
  sim::Bout& bout = created.value();
  for (int i = 0; i < 150; ++i) bout.step();
  bout.evaluate_for_drawing();
  const sim::Bout& shared = bout;
  const auto read = [&shared] {
    std::vector<float> out;
    for (int b = 0; b < 2; ++b) {
      const anim::Actor& a = shared.boxer(b).actor();
      for (const auto& m : a.evaluated_model()) out.insert(out.end(), m.m, m.m + 16);
      for (int k = 0; k < static_cast<int>(a.set().skeleton.size()); ++k) out.push_back(a.evaluated_world(k).translation.x);
      out.push_back(shared.boxer(b).evaluated_position().z);
    }
    return out;
  };
  const std::vector<float> alone = read();
  ASSERT_FALSE(alone.empty());
  std::vector<float> together[2];
  {
    std::vector<std::thread> threads;
    for (int i = 0; i < 2; ++i) threads.emplace_back([&together, &read, i] { together[i] = read(); });
    for (auto& t : threads) t.join();
  }
  EXPECT_EQ(together[0], alone);
  EXPECT_EQ(together[1], alone);
}
