// Lint and load agree (issue 24): for variants of the shipped profile, tree and tuning (numbers at
// their bounds and just beyond, NaN, INF, beyond a float's range; chain trees of every depth to past
// the runtime's), lint passes exactly when load succeeds, a refusal is lint's first error at the same
// line:col, and what loads the runtime accepts (BoxerProfile::validate, IntentionGenerator::create,
// the tuning structs' validate()). Parse errors reach the loaders at libxml2's line:col.
#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "ringside/annotations/lint.hpp"
#include "ringside/simreport/profiles.hpp"

namespace {

using namespace ringside;
namespace fs = std::filesystem;

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}
std::string shipped(const std::string& rel) { return slurp(std::string(RINGSIDE_SOURCE_DIR) + "/" + rel); }

std::string write(const std::string& name, const std::string& text) {
  const fs::path dir = fs::path(RINGSIDE_TEST_OUT) / "loaders";
  fs::create_directories(dir);
  const auto path = (dir / (name + ".xml")).string();
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

// Lint's first error, or nothing when it passes.
std::optional<Diagnostic> lint_error(const std::string& path) {
  auto r = pipeline::lint_file(path);
  EXPECT_TRUE(r) << path;
  if (!r) return std::nullopt;
  for (const auto& f : r->findings)
    if (f.where.severity == Severity::Error) return f.where;
  return std::nullopt;
}

// Lint's verdict against load's on one file; `accepted` says whether the runtime takes the loaded value.
template <class T>
void expect_agreement(const std::string& path, const Result<T>& loaded, const std::function<Status(const T&)>& accepted) {
  const auto lint = lint_error(path);
  if (lint) {
    ASSERT_FALSE(loaded) << path << ": lint refuses (" << lint->format() << ") and load accepts";
    EXPECT_EQ(loaded.error().where.format(), lint->format()) << path;
    EXPECT_GT(loaded.error().where.line, 0) << path;
  } else {
    ASSERT_TRUE(loaded) << path << ": lint passes and load refuses: " << loaded.error().format();
    const auto st = accepted(loaded.value());
    EXPECT_TRUE(st) << path << ": lint passes and the runtime refuses: " << st.error().format();
  }
}

Status runtime_accepts_profile(const behaviour::BoxerProfile& p) {
  if (auto st = p.validate(); !st) return st;
  behaviour::IntentionTree leaf;
  leaf.nodes.push_back({true});
  if (auto g = behaviour::IntentionGenerator::create(leaf, p.learning); !g) return g.error();
  return {};
}

struct Variant {
  std::string name, text;
};

std::vector<Variant> profile_variants() {
  const std::string base = shipped("annotations/profiles/boxer.xml");
  std::vector<Variant> v;
  const auto attr = [&](const std::string& text, const std::string& name, const std::string& value) {
    return std::regex_replace(text, std::regex(" " + name + "=\"[^\"]*\""), " " + name + "=\"" + value + "\"",
                              std::regex_constants::format_first_only);
  };
  const std::vector<std::string> numbers = {"0", "-0", "1e-50", "1e-40", "0.1", "1", "1.0000001", "10", "10.0001", "30",
                                            "99.99999", "100", "100.00001", "3.4e38", "3.5e38", "1e39", "INF", "-INF", "NaN", "-1"};
  for (const char* e : {"max", "start", "moveDrainPerSecond", "punchDrain", "restRecoveryPerSecond", "landBoost", "tired"})
    for (const auto& n : numbers) v.push_back({std::string(e) + "_" + n, attr(base, e, n)});
  for (const char* element : {"skill", "style", "strength"})
    for (const auto& n : numbers)
      v.push_back({std::string(element) + "_" + n,
                   std::regex_replace(base, std::regex("<" + std::string(element) + ">[^<]*<"), "<" + std::string(element) + ">" + n + "<")});
  const std::string learning = "<learning rewardStep=\"0.1\" punishStep=\"0.1\" minAlpha=\"0.1\" maxAlpha=\"10\"/>\n";
  const std::string adjustment = "<adjustments><adjustment condition=\"facing\" alpha=\"1\"/></adjustments>\n";
  for (const bool with_learning : {false, true}) {
    const std::string body = with_learning ? learning + adjustment : adjustment;
    const std::string text = std::regex_replace(base, std::regex("</profile>"), body + "</profile>");
    for (const auto& n : numbers) v.push_back({std::string("alpha_") + (with_learning ? "learning_" : "") + n, attr(text, "alpha", n)});
    if (with_learning)
      for (const char* l : {"rewardStep", "punishStep", "minAlpha", "maxAlpha"})
        for (const auto& n : numbers) v.push_back({std::string(l) + "_" + n, attr(text, l, n)});
  }
  return v;
}

// A tree whose one long path tests `conditions` conditions (each else leads on).
std::string chain_tree(int conditions) {
  static const char* const names[] = {"facing", "threatened", "near_ropes", "tired", "in_range", "opening"};
  std::string s = "<intention name=\"attack\"/>";
  for (int k = conditions - 1; k >= 0; --k)
    s = "<if condition=\"" + std::string(names[k % 6]) + "\"><then><intention name=\"defend\"/></then><else>" + s + "</else></if>\n";
  return "<?xml version=\"1.0\"?>\n<intentionTree version=\"1\">\n" + s + "</intentionTree>\n";
}

}  // namespace

TEST(Loaders, ProfileLintVerdictIsLoadVerdict) {
  int refused = 0, passed = 0;
  for (const auto& v : profile_variants()) {
    const auto path = write("profile_" + v.name, v.text);
    const auto loaded = simreport::load_profile(path);
    expect_agreement<behaviour::BoxerProfile>(path, loaded, runtime_accepts_profile);
    (loaded ? passed : refused)++;
  }
  // The variants exercise both verdicts.
  EXPECT_GT(refused, 50);
  EXPECT_GT(passed, 50);
}

TEST(Loaders, TreeLintVerdictIsLoadVerdictAtEveryDepth) {
  for (int conditions = 1; conditions <= 19; ++conditions) {
    const auto path = write("tree_" + std::to_string(conditions), chain_tree(conditions));
    const auto loaded = simreport::load_tree(path);
    expect_agreement<behaviour::IntentionTree>(path, loaded, [](const behaviour::IntentionTree& t) -> Status {
      if (auto g = behaviour::IntentionGenerator::create(t); !g) return g.error();
      return {};
    });
    // The generator walks 16 conditions (the intention takes no step).
    EXPECT_EQ(loaded.ok(), conditions <= behaviour::IntentionGenerator::kMaxDepth) << conditions;
  }
}

TEST(Loaders, TuningLintVerdictIsLoadVerdict) {
  const std::string base = shipped("annotations/tuning.xml");
  const std::regex number("=\"(-?[0-9][0-9.eE+-]*)\"");
  int variants = 0, refused = 0;
  // Every number of the file in turn, at a few hostile values.
  std::vector<std::pair<size_t, size_t>> spans;
  for (auto it = std::sregex_iterator(base.begin(), base.end(), number); it != std::sregex_iterator(); ++it)
    spans.push_back({static_cast<size_t>(it->position(1)), static_cast<size_t>(it->length(1))});
  for (size_t k = 0; k < spans.size(); ++k) {
    const auto [at, len] = spans[k];
    const double was = std::stod(base.substr(at, len));
    for (const std::string& value : std::vector<std::string>{"0", "-1", "1", "1e39", "NaN", "INF", std::to_string(was * 1.00000001)}) {
      std::string text = base;
      text.replace(at, len, value);
      const auto path = write("tuning_" + std::to_string(k) + "_" + std::to_string(variants % 7), text);
      const auto loaded = simreport::load_tuning(path);
      expect_agreement<simreport::Tuning>(path, loaded, [](const simreport::Tuning& t) -> Status {
        if (auto st = t.behaviour.validate(); !st) return st;
        return t.rules.validate();
      });
      ++variants;
      refused += !loaded;
    }
  }
  EXPECT_GT(variants, 300);
  EXPECT_GT(refused, 100);
}

// A file that does not parse reaches the loaders as libxml2's line:col, not as "is not a profile".
TEST(Loaders, ParseErrorsKeepTheirLineAndColumn) {
  const std::string profile = shipped("annotations/profiles/boxer.xml");
  const auto dup = write("dup_attribute", std::regex_replace(profile, std::regex("name=\"Boxer\""), "name=\"Boxer\" name=\"B\""));
  const auto p = simreport::load_profile(dup);
  ASSERT_FALSE(p);
  EXPECT_EQ(p.error().where.line, 4);
  EXPECT_GT(p.error().where.column, 0);
  EXPECT_NE(p.error().where.message.find("redefined"), std::string::npos) << p.error().format();
  const auto t = simreport::load_tree(write("truncated_tree", shipped("annotations/intention_tree.xml").substr(0, 900)));
  ASSERT_FALSE(t);
  EXPECT_GT(t.error().where.line, 0) << t.error().format();
  EXPECT_EQ(t.error().where.message.find("is not"), std::string::npos) << t.error().format();
  // Another kind is still named as such.
  const auto other = simreport::load_profile(std::string(RINGSIDE_SOURCE_DIR) + "/annotations/intention_tree.xml");
  ASSERT_FALSE(other);
  EXPECT_NE(other.error().where.message.find("is not a profile (root element <intentionTree>)"), std::string::npos);
}
