// ringside_simreport: the sim command's reports, profile conversion and shard merging, over
// hand-made bout records and the shipped profiles.
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "ringside/simreport/profiles.hpp"
#include "ringside/simreport/report.hpp"
#include "shipped_tree.hpp"

namespace {

using nlohmann::json;
namespace fs = std::filesystem;
using namespace ringside;

const std::string kSource = RINGSIDE_SOURCE_DIR;

sim::BoutResult result(int winner, int thrown_red, int landed_head_red) {
  sim::BoutResult r;
  r.winner = winner;
  r.method = winner < 0 ? sim::Method::Draw : sim::Method::Decision;
  r.stats[0].thrown[0] = thrown_red;
  r.stats[0].landed_head[0] = landed_head_red;
  r.stats[0].time = r.stats[1].time = 10;
  r.stats[0].energy_sum = 800, r.stats[1].energy_sum = 600;
  return r;
}

fs::path out_dir() {
  const fs::path dir = fs::path(RINGSIDE_TEST_OUT) / "simreport";
  fs::create_directories(dir);
  return dir;
}

std::string write(const fs::path& path, const json& j) {
  std::ofstream(path) << simreport::report_text(j);
  return path.string();
}

json shard(const json& config, const json& bouts) { return {{"config", config}, {"summary", json::object()}, {"perBout", bouts}}; }

TEST(SimReport, RoundsToSixDecimals) {
  EXPECT_EQ(simreport::round6(0.1234564), 0.123456);
  EXPECT_EQ(simreport::round6(0.1234566), 0.123457);
  EXPECT_STREQ(simreport::corner_name(0), "red");
  EXPECT_STREQ(simreport::corner_name(1), "blue");
}

TEST(SimReport, BoutRecordCarriesWinnerTotalsAndMotionOnlyWhenAsked) {
  const auto j = simreport::bout_json(4, 11, result(1, 7, 3), false, false);
  EXPECT_EQ(j["index"], 4);
  EXPECT_EQ(j["seed"], 11);
  EXPECT_EQ(j["winner"], "blue");
  EXPECT_EQ(j["method"], "decision");
  EXPECT_EQ(j["red"]["punches"]["jab"]["thrown"], 7);
  EXPECT_EQ(j["red"]["energy"]["mean"], 80.0);
  EXPECT_FALSE(j.contains("motion"));
  EXPECT_FALSE(j["red"].contains("adjustments"));
  const auto m = simreport::bout_json(4, 11, result(1, 7, 3), true, true);
  EXPECT_TRUE(m.contains("motion"));
  EXPECT_TRUE(m["red"].contains("adjustments"));
}

TEST(SimReport, SummaryAddsTheBoutsAndGivesRedsWinRate) {
  const json bouts = {simreport::bout_json(0, 1, result(0, 5, 2), false, false),
                      simreport::bout_json(1, 2, result(0, 3, 1), false, false),
                      simreport::bout_json(2, 3, result(-1, 4, 0), false, false)};
  const auto s = simreport::summarize(bouts);
  EXPECT_EQ(s["bouts"], 3);
  EXPECT_EQ(s["wins"]["red"], 2);
  EXPECT_EQ(s["wins"]["draw"], 1);
  EXPECT_EQ(s["methods"]["decision"], 2);
  EXPECT_EQ(s["red"]["totals"]["thrown"], 12);
  EXPECT_EQ(s["red"]["totals"]["landedHead"], 3);
  EXPECT_EQ(s["blue"]["energyMean"], 60.0);
  EXPECT_EQ(s["redWinRate"]["rate"], 1.0);  // two decided bouts, both red's
  EXPECT_LT(s["redWinRate"]["low95"].get<double>(), 1.0);
  EXPECT_FALSE(s.contains("motion"));
}

// A config as `ringside sim` writes it.
json sim_config(int bouts) {
  return {{"assets", "mini_bout.glb"}, {"red", "Boxer"}, {"blue", "Puncher"}, {"bouts", bouts}, {"rounds", 1}, {"seed", 1},
          {"learn", false}, {"recoverPunishment", true}, {"dt", 0.01}, {"ringMetres", 6.1}, {"footLocking", true}};
}

TEST(SimReport, StreamedReportIsTheReportText) {
  const json config = sim_config(2);
  const json b0 = simreport::bout_json(0, 1, result(0, 5, 2), false, true), b1 = simreport::bout_json(1, 2, result(1, 3, 1), false, true);
  const json all = {b0, b1};
  const json summary = simreport::summarize(all);
  EXPECT_EQ(simreport::report_head(config) + simreport::report_record(b0, true) + simreport::report_record(b1, false) +
                simreport::report_tail(summary, true),
            simreport::report_text(json{{"config", config}, {"summary", summary}, {"perBout", all}}));
  EXPECT_EQ(simreport::report_head(config) + simreport::report_tail(simreport::summarize(json::array()), false),
            simreport::report_text(json{{"config", config}, {"summary", simreport::summarize(json::array())}, {"perBout", json::array()}}));
}

TEST(SimReport, SummaryBuilderAddsInBoutOrderAsSummarizeDoes) {
  const json b0 = simreport::bout_json(0, 1, result(0, 5, 2), false, true), b1 = simreport::bout_json(1, 2, result(-1, 3, 1), false, true);
  simreport::SummaryBuilder s(2);
  s.add(b0);
  s.add(b1);
  const json r = s.result();
  EXPECT_EQ(r, simreport::summarize(json{b0, b1}));
  EXPECT_EQ(r["bouts"], 2);
  EXPECT_EQ(r["wins"]["red"], 1);
  EXPECT_EQ(r["wins"]["draw"], 1);
  EXPECT_EQ(r["red"]["totals"]["thrown"], 8);
  EXPECT_TRUE(r.contains("motion"));
}

TEST(SimReport, MergedShardsEqualOneRun) {
  const json config = sim_config(3);
  const json b0 = simreport::bout_json(0, 1, result(0, 5, 2), false, false),
             b1 = simreport::bout_json(1, 2, result(1, 3, 1), false, false),
             b2 = simreport::bout_json(2, 3, result(0, 4, 0), false, false);
  json c1 = config, c2 = config;
  c1["shard"] = "1/2", c2["shard"] = "2/2";
  const auto dir = out_dir();
  const auto a = write(dir / "a.json", shard(c1, json::array({b0, b2}))), b = write(dir / "b.json", shard(c2, json::array({b1})));
  auto merged = simreport::merge_shards({b, a});  // in any order
  ASSERT_TRUE(merged) << merged.error().where.message;
  const json all = {b0, b1, b2};
  EXPECT_EQ(merged.value(), (json{{"config", config}, {"summary", simreport::summarize(all)}, {"perBout", all}}));
}

TEST(SimReport, MergeRefusesMissingRepeatedAndMismatchedShards) {
  json config = sim_config(2);
  config["shard"] = "1/2";
  const json b0 = simreport::bout_json(0, 1, result(0, 5, 2), false, false), b1 = simreport::bout_json(1, 2, result(1, 3, 1), false, false);
  const auto dir = out_dir();
  const auto first = write(dir / "first.json", shard(config, json::array({b0})));
  const auto again = write(dir / "again.json", shard(config, json::array({b0})));
  json other_config = config;
  other_config["seed"] = 2, other_config["shard"] = "2/2";
  const auto other = write(dir / "other.json", shard(other_config, json::array({b1})));
  const auto not_sim = write(dir / "not_sim.json", json{{"hello", 1}});

  auto missing = simreport::merge_shards({first});
  ASSERT_FALSE(missing);
  EXPECT_NE(missing.error().where.message.find("shard 2/2 is missing"), std::string::npos) << missing.error().format();
  auto twice = simreport::merge_shards({first, again});
  ASSERT_FALSE(twice);
  EXPECT_NE(twice.error().where.message.find("is shard 1/2 again"), std::string::npos) << twice.error().format();
  auto mismatched = simreport::merge_shards({first, other});
  ASSERT_FALSE(mismatched);
  EXPECT_NE(mismatched.error().where.message.find("other settings than " + first + ": config.seed is 2 here, 1 there"), std::string::npos)
      << mismatched.error().format();
  auto foreign = simreport::merge_shards({not_sim});
  ASSERT_FALSE(foreign);
  EXPECT_EQ(foreign.error().kind, ErrorKind::BadInput);
}

TEST(SimReport, MergeChecksEveryFieldItReadsAndNamesTheFile) {
  json c1 = sim_config(2), c2 = sim_config(2);
  c1["shard"] = "1/2", c2["shard"] = "2/2";
  const json b0 = simreport::bout_json(0, 1, result(0, 5, 2), false, false), b1 = simreport::bout_json(1, 2, result(1, 3, 1), false, false);
  const auto dir = out_dir();
  const auto first = write(dir / "f1.json", shard(c1, json::array({b0})));
  auto merge_with = [&](const json& second) {
    const auto path = write(dir / "f2.json", shard(c2, json::array({second})));
    auto merged = simreport::merge_shards({first, path});
    EXPECT_FALSE(merged);
    return merged ? std::string() : merged.error().format();
  };
  json no_red = b1;
  no_red.erase("red");
  EXPECT_NE(merge_with(no_red).find("f2.json: error: bout 1.red is missing"), std::string::npos) << merge_with(no_red);
  json huge = b1;
  huge["red"]["punches"]["jab"]["thrown"] = 3000000000LL;
  EXPECT_NE(merge_with(huge).find("bout 1.red.punches.jab.thrown is 3000000000, outside 0 .. 1000000000"), std::string::npos);
  json motion = simreport::bout_json(1, 2, result(1, 3, 1), false, true);
  EXPECT_NE(merge_with(motion).find("--motion"), std::string::npos) << merge_with(motion);
  // A syntax error is placed at its line and column.
  std::ofstream(dir / "f3.json") << "{\n  \"config\": {\"bouts\": 2,\n  \"x\" 1}\n}\n";
  auto syntax = simreport::merge_shards({(dir / "f3.json").string()});
  ASSERT_FALSE(syntax);
  EXPECT_EQ(syntax.error().where.line, 3);
  EXPECT_EQ(syntax.error().where.column, 7);
}

TEST(SimReport, ShippedProfileConvertsToTheRuntimeStruct) {
  pipeline::Profile source;
  auto boxer = simreport::load_profile(kSource + "/annotations/profiles/boxer.xml", &source);
  ASSERT_TRUE(boxer) << boxer.error().where.message;
  EXPECT_EQ(boxer->name, "Boxer");
  EXPECT_FLOAT_EQ(boxer->skill, 0.8f);
  EXPECT_FLOAT_EQ(boxer->strength, 0.6f);
  EXPECT_FLOAT_EQ(boxer->energy.punch_drain, 1.2f);
  EXPECT_TRUE(boxer->orthodox);
  EXPECT_EQ(source.name, "Boxer");
}

TEST(SimReport, ProfileThatFailsLintIsABadInputError) {
  auto bad = simreport::load_profile(kSource + "/tests/data/xml/bad_profile.xml");
  ASSERT_FALSE(bad);
  EXPECT_EQ(bad.error().kind, ErrorKind::BadInput);
  auto tree_as_profile = simreport::load_profile(kSource + "/annotations/intention_tree.xml");
  ASSERT_FALSE(tree_as_profile);
  EXPECT_NE(tree_as_profile.error().where.message.find("is not a profile"), std::string::npos);
}

// The tools' reading of annotations/intention_tree.xml (lint, libxml2) and the runtime tests' (the
// build-time preorder of tests/support/shipped_tree_data.cmake) give the same tree, node for node.
TEST(SimReport, ShippedTreeFromTheXmlEqualsTheOneGeneratedForTheRuntimeTests) {
  auto file = simreport::load_tree(kSource + "/annotations/intention_tree.xml");
  ASSERT_TRUE(file) << file.error().where.message;
  const auto generated = ringside_test::shipped_tree();
  ASSERT_TRUE(generated.validate());
  ASSERT_EQ(file->nodes.size(), generated.nodes.size());
  for (size_t i = 0; i < generated.nodes.size(); ++i) {
    const auto &a = file->nodes[i], &b = generated.nodes[i];
    EXPECT_EQ(a.leaf, b.leaf) << "node " << i;
    EXPECT_EQ(a.then_child, b.then_child) << "node " << i;
    EXPECT_EQ(a.else_child, b.else_child) << "node " << i;
    if (a.leaf) EXPECT_EQ(a.intention, b.intention) << "node " << i;
    else EXPECT_EQ(a.condition, b.condition) << "node " << i;
  }
  EXPECT_FALSE(simreport::load_tree(""));  // no built-in tree: the file is the only source
}

TEST(SimReport, LearnedAdjustmentsReplaceTheFilesOwn) {
  pipeline::Profile source;
  auto boxer = simreport::load_profile(kSource + "/annotations/profiles/boxer.xml", &source);
  ASSERT_TRUE(boxer);
  auto learned = boxer.value();
  learned.adjustments[0] = 1.23456789f;
  const auto saved = simreport::with_learned_adjustments(source, learned);
  ASSERT_EQ(saved.adjustments.size(), static_cast<size_t>(behaviour::kConditionCount));
  EXPECT_EQ(saved.adjustments[0].alpha, simreport::round6(1.23456789f));
  EXPECT_TRUE(saved.learning.present);
  EXPECT_EQ(saved.name, source.name);
}

}  // namespace

// A profile names its performer (<performer>): read into the runtime struct, written back, linted.
TEST(SimReport, ProfilePerformerIsReadAndWrittenBack) {
  pipeline::Profile source;
  auto boxer = simreport::load_profile(kSource + "/annotations/profiles/boxer.xml", &source);
  ASSERT_TRUE(boxer) << boxer.error().where.message;
  EXPECT_EQ(boxer->performer, "cmu13");  // the shipped boxer is CMU subject 13
  EXPECT_TRUE(boxer->captured_stance);     // handedness "captured"
  source.performer = "boxing_toes";
  const auto path = (out_dir() / "with_performer.xml").string();
  std::ofstream(path) << pipeline::write_profile(source);
  auto back = simreport::load_profile(path);
  ASSERT_TRUE(back) << back.error().where.message;
  EXPECT_EQ(back->performer, "boxing_toes");
  source.performer = "Not An Id";
  std::ofstream(path) << pipeline::write_profile(source);
  EXPECT_FALSE(simreport::load_profile(path)) << "the schema's id pattern";
}

// Records tagged with their corners' performers give the summary's byPerformer; untagged ones
// (a one-performer asset) give the summary as before.
TEST(SimReport, StatisticsPerPerformer) {
  json per = json::array();
  per.push_back(simreport::bout_json(0, 1, result(0, 10, 4), false, false));
  per.push_back(simreport::bout_json(1, 2, result(1, 6, 1), false, false));
  EXPECT_FALSE(simreport::summarize(per).contains("byPerformer"));
  simreport::tag_performers(per[0], {"mini", "cmu01"});
  simreport::tag_performers(per[1], {"cmu01", "mini"});
  const auto s = simreport::summarize(per);
  ASSERT_TRUE(s.contains("byPerformer"));
  const auto& mini = s["byPerformer"]["mini"];
  const auto& cmu = s["byPerformer"]["cmu01"];
  EXPECT_EQ(mini["corners"], 2);
  EXPECT_EQ(cmu["corners"], 2);
  EXPECT_EQ(mini["wins"], 2);  // red won bout 0 and blue bout 1: mini both times
  EXPECT_EQ(cmu["wins"], 0);
  EXPECT_EQ(mini["totals"]["thrown"], 10);  // red in bout 0 threw 10; as blue in bout 1, none
  EXPECT_EQ(cmu["totals"]["thrown"], 6);
  EXPECT_EQ(mini["totals"]["landedHead"], 4);
  EXPECT_EQ(cmu["totals"]["landedHead"], 1);
  EXPECT_EQ(per[0]["blue"]["performer"], "cmu01");
}
