// Lint of tuning files (tuning.xsd and the relations between numbers): the shipped
// annotations/tuning.xml is clean; wrong types, out-of-range values, unknown or missing elements and
// attributes and broken relations each fail at their file:line.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "ringside/annotations/annotations.hpp"
#include "ringside/annotations/lint.hpp"
#include "ringside/annotations/xml.hpp"
#include "ringside/infra/file_io.hpp"
#include "test_support.hpp"

using namespace ringside;
using namespace ringside::pipeline;

namespace {

std::string shipped_text() {
  auto text = read_file(source_path("annotations/tuning.xml"));
  EXPECT_TRUE(text.ok());
  return text.ok() ? text.value() : std::string();
}

// The shipped file with `from` replaced by `to`; `line` receives the 1-based line where it was.
std::string changed(const std::string& from, const std::string& to, int* line = nullptr) {
  std::string text = shipped_text();
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at == std::string::npos) return text;
  if (line) *line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
  text.replace(at, from.size(), to);
  return text;
}

LintResult lint_text(const std::string& name, const std::string& xml) {
  const std::string path = test_out("tuning_" + name + ".xml");
  std::ofstream(path) << xml;
  auto r = lint_file(path);
  EXPECT_TRUE(r.ok());
  return r.ok() ? r.value() : LintResult{};
}

std::string dump(const LintResult& r) {
  std::string s;
  for (const auto& f : r.findings) s += "  [" + f.code + "] " + f.where.format() + "\n";
  return s;
}

// Exactly one error, of rule `code`, at `line`, saying `text`, formatted file:line:col: error:.
void expect_only_error(const LintResult& r, const std::string& code, int line, const std::string& text) {
  ASSERT_EQ(r.errors(), 1) << dump(r);
  const auto& f = r.findings.front();
  EXPECT_EQ(f.code, code) << dump(r);
  EXPECT_EQ(f.where.line, line) << dump(r);
  EXPECT_NE(f.where.message.find(text), std::string::npos) << dump(r);
  EXPECT_NE(f.where.format().find(r.path + ":" + std::to_string(line) + ":"), std::string::npos) << f.where.format();
  EXPECT_NE(f.where.format().find(": error: "), std::string::npos) << f.where.format();
}

}  // namespace

TEST(TuningLint, ShippedFileIsCleanAndReadsEveryNumber) {
  auto r = lint_file(source_path("annotations/tuning.xml"));
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->kind, "tuning");
  EXPECT_EQ(r->errors() + r->warnings(), 0) << dump(r.value());
  auto doc = XmlDocument::parse(shipped_text(), "tuning.xml");
  const auto t = read_tuning(doc);
  EXPECT_EQ(t.values.size(), 80u);  // 35 behaviour numbers (8 of them punch weights), 45 rules (20 per punch type)
  const auto* stand_off = t.find("behaviour.footwork.standOffM");
  ASSERT_NE(stand_off, nullptr);
  EXPECT_DOUBLE_EQ(stand_off->value, 0.12);
  EXPECT_EQ(stand_off->attribute, "standOffM");
  ASSERT_NE(t.find("rules.punches.uppercut.knockdownChance"), nullptr);
  EXPECT_DOUBLE_EQ(t.find("rules.punches.uppercut.knockdownChance")->value, 0.007);
}

TEST(TuningLint, WrongTypesFailAtTheirLine) {
  int line = 0;
  auto word = lint_text("word", changed("standOffM=\"0.12\"", "standOffM=\"wide\"", &line));
  expect_only_error(word, "schema", line, "standOffM");
  // xs:decimal: no NaN or INF sneaks past the ranges.
  auto nan = lint_text("nan", changed("hurtGain=\"1.5\"", "hurtGain=\"NaN\"", &line));
  expect_only_error(nan, "schema", line, "hurtGain");
  auto inf = lint_text("inf", changed("countS=\"10\"", "countS=\"INF\"", &line));
  expect_only_error(inf, "schema", line, "countS");
  auto fraction = lint_text("fraction", changed("stop=\"3\"", "stop=\"2.5\"", &line));
  expect_only_error(fraction, "schema", line, "stop");
}

TEST(TuningLint, OutOfRangeValuesFailAtTheirLine) {
  int line = 0;
  auto open = lint_text("open", changed("block=\"0.05\"", "block=\"1.5\"", &line));
  expect_only_error(open, "schema", line, "1.5");
  auto far = lint_text("far", changed("cutOffM=\"1.0\"", "cutOffM=\"7\"", &line));
  expect_only_error(far, "schema", line, "cutOffM");
  auto negative = lint_text("negative", changed("<jab damage=\"1\"", "<jab damage=\"-1\"", &line));
  expect_only_error(negative, "schema", line, "damage");
  auto chance = lint_text("chance", changed("knockdownChance=\"0.007\"", "knockdownChance=\"1.1\"", &line));
  expect_only_error(chance, "schema", line, "knockdownChance");
  auto instant = lint_text("instant", changed("decisionPeriodS=\"0.1\"", "decisionPeriodS=\"0\"", &line));
  expect_only_error(instant, "schema", line, "decisionPeriodS");
}

TEST(TuningLint, UnknownAndMissingElementsAndAttributesFail) {
  int line = 0;
  auto element = lint_text("element", changed("    <openness ", "    <spin rate=\"2\"/><openness ", &line));
  expect_only_error(element, "schema", line, "spin");
  auto attribute = lint_text("attribute", changed("<timing ", "<timing speed=\"2\" ", &line));
  expect_only_error(attribute, "schema", line, "speed");
  auto missing = lint_text("missing", changed(" tiredBonus=\"0.2\"", "", &line));
  expect_only_error(missing, "schema", line, "tiredBonus");
  auto punch = lint_text("punch", changed("      <hook base=\"0.25\" power=\"0.5\"/>\n", "", &line));
  expect_only_error(punch, "schema", line, "uppercut");  // the sequence expects the hook, finds the uppercut
}

TEST(TuningLint, RelationsBetweenNumbersFailAtTheirLine) {
  int line = 0;
  auto ramp = lint_text("ramp", changed("<threatM full=\"0.6\" zero=\"1.2\"/>", "<threatM full=\"0.6\" zero=\"0.6\"/>", &line));
  expect_only_error(ramp, "ramp-ends", line, "ramp threatM");
  auto rise = lint_text("rise", changed("riseMaxS=\"8\"", "riseMaxS=\"10\"", &line));
  expect_only_error(rise, "count", line, "riseMaxS");
  auto order = lint_text("order", changed("riseMinS=\"3\"", "riseMinS=\"9\"", &line));
  expect_only_error(order, "count", line, "riseMinS 9.000 exceeds riseMaxS 8.000");
  auto shares = lint_text("shares", changed("combinationShare=\"0.45\"", "combinationShare=\"0.8\"", &line));
  expect_only_error(shares, "shares", line, "combinationShare");
}

TEST(TuningLint, AnElementOverSeveralLinesGetsTheAttributesOwnLine) {
  int line = 0;
  auto split = lint_text("split", changed("riseMinS=\"3\" riseMaxS=\"8\"", "riseMinS=\"9\"\n           riseMaxS=\"8\"", &line));
  expect_only_error(split, "count", line, "riseMinS 9.000");
  EXPECT_EQ(split.findings.front().where.column, 24) << dump(split);  // at riseMinS=, on the line before the tag ends
}
