// simreport::load_tuning: annotations/tuning.xml into BehaviourTuning and BoutRules. Every field is
// read from the file (and the shipped file holds the C++ defaults); a changed value in a copy changes
// that field and no other; a file that fails lint is refused with its line.
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "ringside/annotations/annotations.hpp"
#include "ringside/annotations/xml.hpp"
#include "ringside/simreport/profiles.hpp"

namespace {

using namespace ringside;
namespace fs = std::filesystem;

const std::string kShipped = std::string(RINGSIDE_SOURCE_DIR) + "/annotations/tuning.xml";

std::string shipped_text() {
  std::ifstream in(kShipped);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// A copy of the shipped file with `from` replaced by `to`.
std::string copy_with(const std::string& name, const std::string& from, const std::string& to) {
  std::string text = shipped_text();
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  const fs::path dir = fs::path(RINGSIDE_TEST_OUT) / "simreport";
  fs::create_directories(dir);
  const auto path = (dir / ("tuning_" + name + ".xml")).string();
  std::ofstream(path) << text;
  return path;
}

double field_value(const simreport::TuningField& f) { return f.f ? *f.f : *f.i; }

// The fields of `a` and `b` whose values differ, by name.
std::set<std::string> differences(simreport::Tuning a, simreport::Tuning b) {
  const auto fa = simreport::tuning_fields(a), fb = simreport::tuning_fields(b);
  std::set<std::string> out;
  for (size_t k = 0; k < fa.size(); ++k)
    if (field_value(fa[k]) != field_value(fb[k])) out.insert(fa[k].name);
  return out;
}

}  // namespace

TEST(Tuning, EveryFieldIsReadFromTheFile) {
  auto loaded = simreport::load_tuning(kShipped);
  ASSERT_TRUE(loaded) << loaded.error().format();
  auto doc = pipeline::XmlDocument::parse(shipped_text(), kShipped);
  const auto values = pipeline::read_tuning(doc);
  auto tuning = loaded.value();
  const auto fields = simreport::tuning_fields(tuning);
  // One field per number of the file, each named once.
  std::set<std::string> names;
  for (const auto& f : fields) {
    EXPECT_TRUE(names.insert(f.name).second) << f.name << " twice";
    EXPECT_TRUE((f.f == nullptr) != (f.i == nullptr)) << f.name;
    const auto* v = values.find(f.name);
    ASSERT_NE(v, nullptr) << f.name << " is not in the file";
    if (f.f) EXPECT_FLOAT_EQ(*f.f, static_cast<float>(v->value)) << f.name;
    else EXPECT_EQ(*f.i, static_cast<int>(v->value)) << f.name;
  }
  EXPECT_EQ(fields.size(), values.values.size());
}

TEST(Tuning, ShippedFileHoldsTheCppDefaults) {
  auto loaded = simreport::load_tuning(kShipped);
  ASSERT_TRUE(loaded) << loaded.error().format();
  EXPECT_EQ(differences(loaded.value(), simreport::Tuning{}), std::set<std::string>{});
}

TEST(Tuning, AChangedValueChangesThatFieldOnly) {
  auto shipped = simreport::load_tuning(kShipped);
  ASSERT_TRUE(shipped);
  struct Case {
    const char *from, *to, *field;
    double value;
  };
  const Case cases[] = {
      {"standOffM=\"0.12\"", "standOffM=\"0.2\"", "behaviour.footwork.standOffM", 0.2},
      {"<facingDeg full=\"10\"", "<facingDeg full=\"15\"", "behaviour.ramps.facingDeg.full", 15},
      {"<hook base=\"0.25\"", "<hook base=\"0.3\"", "behaviour.punches.hook.base", 0.3},
      {"tiredBonus=\"0.2\"", "tiredBonus=\"0.3\"", "behaviour.openness.tiredBonus", 0.3},
      {"knockdownChance=\"0.007\"", "knockdownChance=\"0.02\"", "rules.punches.uppercut.knockdownChance", 0.02},
      {"stop=\"3\"", "stop=\"0\"", "rules.knockdowns.stop", 0},
      {"contactPeriodS=\"0.03\"", "contactPeriodS=\"0.05\"", "rules.timing.contactPeriodS", 0.05},
      {"neutralCornerInsetM=\"0.7\"", "neutralCornerInsetM=\"0.9\"", "rules.count.neutralCornerInsetM", 0.9},
  };
  int n = 0;
  for (const auto& c : cases) {
    auto changed = simreport::load_tuning(copy_with("changed_" + std::to_string(n++), c.from, c.to));
    ASSERT_TRUE(changed) << c.field << ": " << changed.error().format();
    EXPECT_EQ(differences(changed.value(), shipped.value()), std::set<std::string>{c.field});
    auto t = changed.value();
    for (const auto& f : simreport::tuning_fields(t))
      if (std::string(f.name) == c.field) {
        EXPECT_FLOAT_EQ(static_cast<float>(field_value(f)), static_cast<float>(c.value)) << c.field;
      }
  }
}

TEST(Tuning, FileThatFailsLintIsRefusedWithItsLine) {
  auto bad = simreport::load_tuning(copy_with("bad", "riseMaxS=\"8\"", "riseMaxS=\"11\""));
  ASSERT_FALSE(bad);
  EXPECT_EQ(bad.error().kind, ErrorKind::BadInput);
  EXPECT_GT(bad.error().where.line, 0);
  EXPECT_NE(bad.error().where.message.find("riseMaxS"), std::string::npos) << bad.error().format();
  auto tree = simreport::load_tuning(std::string(RINGSIDE_SOURCE_DIR) + "/annotations/intention_tree.xml");
  ASSERT_FALSE(tree);
  EXPECT_NE(tree.error().where.message.find("is not a tuning file"), std::string::npos);
  EXPECT_FALSE(simreport::load_tuning(""));
}
