// Lint: each schema rejects broken files at the right line; each semantic rule fires; the shipped
// annotations are clean.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>

#include "ringside/core/vocabulary.hpp"
#include "ringside/annotations/annotations.hpp"
#include "ringside/annotations/lint.hpp"
#include "ringside/annotations/xml.hpp"
#include "test_support.hpp"

using namespace ringside;
using namespace ringside::pipeline;

namespace {

const std::string kManifest = std::string(RINGSIDE_SOURCE_DIR) + "/assets_raw/takes.xml";

LintResult lint_text(const std::string& name, const std::string& xml, LintOptions opt = {}) {
  const std::string path = test_out("lint_" + name);
  std::ofstream(path) << xml;
  auto r = lint_file(path, opt);
  EXPECT_TRUE(r.ok());
  return r.ok() ? r.value() : LintResult{};
}

std::string dump(const LintResult& r) {
  std::string s;
  for (const auto& f : r.findings) s += "  [" + f.code + "] " + f.where.format() + "\n";
  return s;
}

void expect_finding(const LintResult& r, const std::string& code, int line, int col, const std::string& text,
                    Severity sev = Severity::Error) {
  for (const auto& f : r.findings)
    if (f.code == code && f.where.line == line && (col == 0 || f.where.column == col) && f.where.severity == sev &&
        f.where.message.find(text) != std::string::npos)
      return;
  ADD_FAILURE() << "no [" << code << "] at line " << line << ":" << col << " with '" << text << "' in\n" << dump(r);
}

std::string profile(const std::string& body_replacement_from = "", const std::string& to = "") {
  std::string p =
      "<?xml version=\"1.0\"?>\n"                                                      // 1
      "<profile version=\"1\" name=\"Test\" archetype=\"boxer\">\n"                   // 2
      "  <skill>0.5</skill>\n"                                                          // 3
      "  <style>0.5</style>\n"                                                          // 4
      "  <strength>0.5</strength>\n"                                                    // 5
      "  <energy max=\"100\" moveDrainPerSecond=\"1\" punchDrain=\"4\" restRecoveryPerSecond=\"6\" landBoost=\"8\" tired=\"30\"/>\n"  // 6
      "  <handedness>right</handedness>\n"                                              // 7
      "  <colours skin=\"#e0ac69\" trunks=\"#c0392b\" gloves=\"#f5f5f5\" shoes=\"#f5f5f5\"/>\n"  // 8
      "  <adjustments><adjustment condition=\"opening\" alpha=\"1.5\"/></adjustments>\n"  // 9
      "</profile>\n";
  if (!body_replacement_from.empty()) {
    auto at = p.find(body_replacement_from);
    EXPECT_NE(at, std::string::npos) << body_replacement_from;
    p.replace(at, body_replacement_from.size(), to);
  }
  return p;
}

std::string repertoire(const std::string& clips, const std::string& manifest = kManifest) {
  return "<?xml version=\"1.0\"?>\n"                                                   // 1
         "<repertoire version=\"1\" manifest=\"" + manifest + "\">\n" +                // 2
         clips + "</repertoire>\n";
}

}  // namespace

TEST(Lint, ShippedAnnotationsAreClean) {
  for (const char* f : {"annotations/profiles/grinder.xml", "annotations/profiles/boxer.xml",
                        "annotations/profiles/puncher.xml", "annotations/intention_tree.xml", "assets_raw/takes.xml"}) {
    auto r = lint_file(std::string(RINGSIDE_SOURCE_DIR) + "/" + f);
    ASSERT_TRUE(r.ok()) << f;
    EXPECT_EQ(r->findings.size(), 0u) << f << "\n" << dump(r.value());
  }
}

TEST(Lint, DefaultRepertoireHasNoErrorsOnlyTheOptionalActionsTheTakeLacks) {
  auto r = lint_file(std::string(RINGSIDE_SOURCE_DIR) + "/annotations/repertoire.xml");
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->errors(), 0) << dump(r.value());
  for (const auto& f : r->findings) EXPECT_EQ(f.code, "optional-action") << f.where.format();
}

TEST(Lint, TakeManifestSchemaRejectsBrokenFiles) {
  const std::string head = "<?xml version=\"1.0\"?>\n<takes>\n";
  const std::string take =
      "  <take id=\"t\" format=\"bvh\" package=\"p\" path=\"/usr/share/assimp/models/BVH/x.bvh\" sha256=\"%SHA%\">\n"          // 3
      "    <source>s</source><licence spdx=\"MIT\">l</licence><upAxis value=\"%UP%\">u</upAxis>\n"  // 4
      "    <units value=\"cm\">c</units><frameRate hz=\"100\" frames=\"%FRAMES%\">r</frameRate>\n"  // 5
      "  </take>\n";
  auto make = [&](std::string sha, std::string up, std::string frames) {
    std::string t = take;
    t.replace(t.find("%SHA%"), 5, sha);
    t.replace(t.find("%UP%"), 4, up);
    t.replace(t.find("%FRAMES%"), 8, frames);
    return head + t + "</takes>\n";
  };
  const std::string sha(64, 'a');
  LintOptions opt;
  opt.check_hashes = false;
  EXPECT_EQ(lint_text("m0.xml", make(sha, "+Y", "10"), opt).findings.size(), 0u);
  expect_finding(lint_text("m1.xml", make("abc", "+Y", "10"), opt), "schema", 3, 0, "sha256");
  expect_finding(lint_text("m2.xml", make(sha, "up", "10"), opt), "schema", 4, 0, "value");
  expect_finding(lint_text("m3.xml", make(sha, "+Y", "0"), opt), "schema", 5, 0, "frames");
}

// A take's performer (performer="ID"): optional, an id like the take's, the take's id when absent.
TEST(Lint, TakePerformerDefaultsToTheTakesId) {
  const std::string doc =
      "<?xml version=\"1.0\"?>\n<takes>\n"
      "  <take id=\"t\" %PERFORMER% format=\"bvh\" package=\"p\" path=\"/usr/share/assimp/models/BVH/x.bvh\" sha256=\"" +
      std::string(64, 'a') +
      "\">\n"  // 3
      "    <source>s</source><licence spdx=\"MIT\">l</licence><upAxis value=\"+Y\">u</upAxis>\n"
      "    <units value=\"cm\">c</units><frameRate hz=\"100\" frames=\"10\">r</frameRate>\n"
      "  </take>\n</takes>\n";
  const auto with = [&](const std::string& attr) {
    std::string d = doc;
    d.replace(d.find("%PERFORMER%"), 11, attr);
    return d;
  };
  LintOptions opt;
  opt.check_hashes = false;
  EXPECT_EQ(lint_text("p0.xml", with(""), opt).findings.size(), 0u);
  EXPECT_EQ(lint_text("p1.xml", with("performer=\"cmu13\""), opt).findings.size(), 0u);
  expect_finding(lint_text("p2.xml", with("performer=\"CMU 13\""), opt), "schema", 3, 0, "performer");
  const auto read = [&](const std::string& text) {
    auto x = XmlDocument::parse(text, "m.xml");
    return read_manifest(x).takes.at(0).performer;
  };
  EXPECT_EQ(read(with("")), "t");
  EXPECT_EQ(read(with("performer=\"cmu13\"")), "cmu13");
}

TEST(Lint, MalformedXml) {
  auto r = lint_text("malformed.xml", "<?xml version=\"1.0\"?>\n<profile version=\"1\">\n  <skill>0.5</skil>\n</profile>\n");
  expect_finding(r, "xml", 3, 0, "mismatch");
  auto e = lint_text("entity.xml", "<?xml version=\"1.0\"?>\n<!DOCTYPE p [<!ENTITY x SYSTEM \"file:///etc/passwd\">]>\n<profile>&x;</profile>\n");
  EXPECT_GT(e.errors(), 0) << dump(e);  // external entities are never loaded
  auto u = lint_text("unknown.xml", "<?xml version=\"1.0\"?>\n\n<boxers/>\n");
  expect_finding(u, "unknown-kind", 3, 1, "root element <boxers>");
}

TEST(Lint, ProfileSchemaRejectsBrokenFiles) {
  expect_finding(lint_text("p1.xml", profile("<skill>0.5</skill>", "<skill>1.5</skill>")), "schema", 3, 0, "skill");
  expect_finding(lint_text("p2.xml", profile("<style>0.5</style>\n", "")), "schema", 4, 5, "Expected is ( style )");
  expect_finding(lint_text("p3.xml", profile("<handedness>right", "<handedness>both")), "schema", 7, 0, "handedness");
  expect_finding(lint_text("p4.xml", profile("trunks=\"#c0392b\"", "trunks=\"red\"")), "schema", 8, 0, "trunks");
  expect_finding(lint_text("p5.xml", profile("punchDrain=\"4\"", "punchDrain=\"-4\"")), "schema", 6, 0, "punchDrain");
  expect_finding(lint_text("p6.xml", profile("alpha=\"1.5\"", "alpha=\"0\"")), "schema", 9, 0, "alpha");
  expect_finding(lint_text("p7.xml", profile(" version=\"1\"", "")), "schema", 2, 0, "version");
}

TEST(Lint, ProfileSemantics) {
  expect_finding(lint_text("ps1.xml", profile("condition=\"opening\"", "condition=\"hungry\"")), "unknown-condition", 9, 28,
                 "unknown condition 'hungry'");
  expect_finding(lint_text("ps2.xml", profile("tired=\"30\"", "tired=\"120\"")), "range", 6, 0, "tired threshold 120.000");
  expect_finding(lint_text("ps3.xml", profile("max=\"100\"", "max=\"100\" start=\"150\"")), "range", 6, 0, "start 150.000 exceeds");
  expect_finding(lint_text("ps4.xml", profile("landBoost=\"8\"", "landBoost=\"INF\"")), "non-finite", 6, 0, "landBoost");
}

TEST(Lint, IntentionTreeSchemaAndSemantics) {
  const std::string head = "<?xml version=\"1.0\"?>\n<intentionTree version=\"1\">\n";
  expect_finding(lint_text("t1.xml", head + "  <if condition=\"facing\">\n    <then><intention name=\"attack\"/></then>\n  </if>\n</intentionTree>\n"),
                 "schema", 3, 0, "else");
  auto r = lint_text("t2.xml", head +
                                   "  <if condition=\"facing\">\n"                                   // 3
                                   "    <then><if condition=\"daydreaming\">\n"                      // 4
                                   "      <then><intention name=\"attack\"/></then>\n"               // 5
                                   "      <else><intention name=\"dance\"/></else></if></then>\n"    // 6
                                   "    <else><if condition=\"facing\">\n"                           // 7
                                   "      <then><intention name=\"approach\"/></then>\n"             // 8
                                   "      <else><intention name=\"face_opponent\"/></else></if></else>\n"  // 9
                                   "  </if>\n</intentionTree>\n");
  expect_finding(r, "unknown-condition", 4, 15, "unknown condition 'daydreaming'");
  expect_finding(r, "unknown-intention", 6, 24, "unknown intention 'dance'");
  expect_finding(r, "repeated-condition", 7, 15, "'facing' is tested again", Severity::Warning);
  expect_finding(r, "unreachable-intention", 3, 0, "intention 'recover' is never chosen", Severity::Warning);
}

TEST(Lint, RepertoireSchemaRejectsBrokenFiles) {
  LintOptions opt;
  opt.check_coverage = false;
  expect_finding(lint_text("r1.xml", repertoire("  <clip id=\"Jab 1\" take=\"boxing_toes\" start=\"1\" end=\"2\" action=\"jab\"/>\n"), opt),
                 "schema", 3, 0, "id");
  expect_finding(lint_text("r2.xml", repertoire("  <clip id=\"jab_1\" take=\"boxing_toes\" start=\"1.5 s\" end=\"2\" action=\"jab\"/>\n"), opt),
                 "schema", 3, 0, "start");
  expect_finding(lint_text("r3.xml", repertoire("  <clip id=\"jab_1\" take=\"boxing_toes\" end=\"2\" action=\"jab\"/>\n"), opt),
                 "schema", 3, 0, "start");
  expect_finding(lint_text("r4.xml", repertoire("  <clip id=\"jab_1\" take=\"boxing_toes\" start=\"1\" end=\"2\" action=\"jab\">\n"
                                                "    <event type=\"punch\" time=\"1.5\"/>\n  </clip>\n"), opt),
                 "schema", 4, 0, "type");
  expect_finding(lint_text("r5.xml", repertoire("  <derivedClip id=\"a\" from=\"b\" action=\"jab\" method=\"flip\"/>\n"), opt),
                 "schema", 3, 0, "method");
  expect_finding(lint_text("r6.xml", repertoire("  <clip id=\"jab_1\" take=\"boxing_toes\" start=\"1\" end=\"2\" action=\"jab\">\n"
                                                "    <attribute name=\"skilled\" weight=\"high\"/>\n  </clip>\n"), opt),
                 "schema", 4, 0, "weight");
}

TEST(Lint, RepertoireSemantics) {
  LintOptions opt;
  opt.check_coverage = false;
  auto r = lint_text("rs.xml", repertoire(
      "  <clip id=\"jab_1\" take=\"boxing_toes\" start=\"10\" end=\"11\" action=\"jab\">\n"                   // 3
      "    <attribute name=\"skilled\" weight=\"0.5\"/>\n"                                                    // 4
      "    <attribute name=\"sneaky\" weight=\"0.5\"/>\n"                                                     // 5
      "    <attribute name=\"skilled\" weight=\"NaN\"/>\n"                                                    // 6
      "    <event type=\"impact\" time=\"11.5\" joint=\"LeftWrist\" target=\"head\"/>\n"                      // 7
      "    <event type=\"impact\" time=\"10.5\" joint=\"LeftFist\" target=\"head\"/>\n"                       // 8
      "    <event type=\"contact\" time=\"10.2\"/>\n"                                                         // 9
      "  </clip>\n"                                                                                          // 10
      "  <clip id=\"jab_1\" take=\"boxing_toes\" start=\"3000f\" end=\"3100f\" action=\"jab\"/>\n"            // 11
      "  <clip id=\"cross_1\" take=\"boxing_feet\" start=\"1\" end=\"2\" action=\"cross\"/>\n"                // 12
      "  <clip id=\"hook_1\" take=\"boxing_toes\" start=\"5\" end=\"4\" action=\"haymaker\"/>\n"              // 13
      "  <derivedClip id=\"jab_m\" from=\"jab_2\" action=\"jab\" method=\"mirror\"/>\n"                       // 14
      "  <derivedClip id=\"loop_a\" from=\"loop_b\" action=\"jab\" method=\"mirror\"/>\n"                     // 15
      "  <derivedClip id=\"loop_b\" from=\"loop_a\" action=\"jab\" method=\"mirror\"/>\n"                     // 16
      "  <derivedClip id=\"turn_w\" from=\"jab_1\" action=\"turn_left_large\" method=\"yawWarp\"/>\n"         // 17
      "  <derivedClip id=\"slow\" from=\"jab_1\" action=\"jab\" method=\"retime\" factor=\"-2\"/>\n"          // 18
  ), opt);
  expect_finding(r, "unknown-attribute", 5, 16, "attribute 'sneaky' is not in the vocabulary");
  expect_finding(r, "duplicate-attribute", 6, 16, "'skilled' is given twice");
  expect_finding(r, "non-finite-weight", 6, 31, "weight of 'skilled' is not finite");
  expect_finding(r, "event-outside-clip", 7, 26, "impact event at 11.500 s lies outside the clip (10.000-11.000 s)");
  expect_finding(r, "unknown-joint", 8, 38, "joint 'LeftFist' is not in take 'boxing_toes'");
  expect_finding(r, "event-joint", 9, 12, "a contact event names its joint");
  expect_finding(r, "duplicate-id", 11, 9, "clip id 'jab_1' is already used at line 3");
  expect_finding(r, "clip-outside-take", 11, 53, "end 31.000 s is past the end of take 'boxing_toes' (30.680 s)");
  expect_finding(r, "unknown-take", 12, 22, "take 'boxing_feet' is not in");
  expect_finding(r, "unknown-action", 13, 58, "action 'haymaker' is not in the vocabulary");
  expect_finding(r, "empty-clip", 13, 40, "start 5.000 s is not before end 4.000 s");
  expect_finding(r, "unknown-source", 14, 27, "no clip 'jab_2' to derive it from");
  expect_finding(r, "derivation-cycle", 15, 28, "derives from itself (loop_a -> loop_b -> loop_a)");
  expect_finding(r, "derivation-cycle", 16, 28, "derives from itself (loop_b -> loop_a -> loop_b)");
  expect_finding(r, "derivation-parameter", 17, 66, "yawWarp needs a finite angle");
  expect_finding(r, "derivation-parameter", 18, 52, "retime needs a positive factor");
  EXPECT_EQ(r.errors(), 16) << dump(r);
}

TEST(Lint, RepertoireManifestAndHashes) {
  LintOptions opt;
  opt.check_coverage = false;
  expect_finding(lint_text("rm1.xml", repertoire("  <clip id=\"a\" take=\"boxing_toes\" start=\"1\" end=\"2\" action=\"jab\"/>\n",
                                                 "/nonexistent/takes.xml"), opt),
                 "manifest", 2, 25, "cannot use the take manifest /nonexistent/takes.xml");
  // A manifest whose hash does not match the installed file.
  const std::string bad = test_out("lint_bad_takes.xml");
  {
    std::ifstream in(kManifest);
    std::string m((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    m.replace(m.find("ad81c1e3"), 8, "00000000");
    // The committed CMU takes by absolute path from the copy, and a wrong hash for their skeleton.
    const std::string cmu = source_path("assets_raw/cmu/");
    ::setenv("RINGSIDE_TAKE_ROOTS", cmu.c_str(), 1);  // the copy is elsewhere: let it name them
    for (const std::string attr : {"path=\"cmu/", "skeleton=\"cmu/"})
      for (size_t at = m.find(attr); at != std::string::npos; at = m.find(attr, at + 1))
        m.replace(at, attr.size(), attr.substr(0, attr.size() - 4) + cmu);
    m.replace(m.find("skeletonSha256=\"eb33390b") + 16, 8, "00000000");
    std::ofstream(bad) << m;
  }
  auto r = lint_text("rm2.xml", repertoire("  <clip id=\"a\" take=\"boxing_toes\" start=\"1\" end=\"2\" action=\"jab\"/>\n", bad), opt);
  expect_finding(r, "take-hash", 3, 16, "Boxing_Toes.bvh has sha256 ad81c1e3");
  auto m = lint_file(bad);
  ASSERT_TRUE(m.ok());
  expect_finding(m.value(), "take-hash", 10, 9, "the manifest says 00000000");
  expect_finding(m.value(), "take-hash", 43, 0, "13.asf has sha256 eb33390b");
  EXPECT_EQ(m->errors(), 2) << dump(m.value());  // the AMC motions hash right
  ::unsetenv("RINGSIDE_TAKE_ROOTS");
}

TEST(Lint, RepertoireMustCoverEveryActionTheBehaviourNeeds) {
  auto r = lint_text("rc.xml", repertoire("  <clip id=\"jab_1\" take=\"boxing_toes\" start=\"10\" end=\"11\" action=\"jab\" hand=\"lead\"/>\n"));
  int required = 0, optional = 0;
  for (const auto& a : vocabulary::kActions) (a.required ? required : optional)++;
  EXPECT_EQ(r.errors(), required - 1) << dump(r);  // jab is there
  EXPECT_EQ(r.warnings(), optional) << dump(r);
  expect_finding(r, "missing-action", 2, 0, "no clip performs 'cross', which the attack routine needs");
  expect_finding(r, "missing-action", 2, 0, "no clip performs 'get_up', which the bout simulation needs");
  expect_finding(r, "optional-action", 2, 0, "no clip performs 'uppercut': the attack routine will play 'cross' instead",
                 Severity::Warning);
}

TEST(Lint, UnreadableFileIsAnIoError) {
  auto r = lint_file("/nonexistent/profile.xml");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().kind, ErrorKind::Io);
}

// The punching hand (`hand`, data): a jab by the rear hand, a cross by the lead, a punch in a finished
// repertoire without its hand and a hand on a move that is not a punch are warnings; the schema
// takes only lead and rear.
TEST(Lint, PunchHandsAreLeadForJabsAndRearForCrosses) {
  LintOptions opt;
  opt.check_hashes = false;
  opt.check_coverage = false;
  const std::string clips =
      "  <clip id=\"a\" take=\"boxing_toes\" start=\"3\" end=\"4\" action=\"jab\" hand=\"rear\"/>\n"     // 3
      "  <clip id=\"b\" take=\"boxing_toes\" start=\"3\" end=\"4\" action=\"cross\" hand=\"lead\"/>\n"   // 4
      "  <clip id=\"c\" take=\"boxing_toes\" start=\"3\" end=\"4\" action=\"hook\"/>\n"                  // 5
      "  <clip id=\"d\" take=\"boxing_toes\" start=\"3\" end=\"4\" action=\"guard\" hand=\"lead\"/>\n"   // 6
      "  <clip id=\"e\" take=\"boxing_toes\" start=\"3\" end=\"4\" action=\"jab\" hand=\"lead\"/>\n"     // 7
      "  <clip id=\"f\" take=\"boxing_toes\" start=\"3\" end=\"4\" action=\"cross\" hand=\"rear\"/>\n"   // 8
      "  <clip id=\"g\" take=\"boxing_toes\" start=\"3\" end=\"4\" action=\"uppercut\" hand=\"rear\"/>\n";  // 9
  auto r = lint_text("hands.xml", repertoire(clips), opt);
  EXPECT_EQ(r.errors(), 0) << dump(r);
  expect_finding(r, "hand", 3, 0, "a jab is thrown by the lead hand", Severity::Warning);
  expect_finding(r, "hand", 4, 0, "a cross is thrown by the rear hand", Severity::Warning);
  expect_finding(r, "hand", 5, 0, "names its hand", Severity::Warning);
  expect_finding(r, "hand", 6, 0, "not a punch", Severity::Warning);
  int hand_findings = 0;
  for (const auto& f : r.findings) hand_findings += f.code == "hand";
  EXPECT_EQ(hand_findings, 4) << dump(r);  // lines 7-9 are right
  // A draft need not name its hands yet.
  std::string draft = repertoire(clips);
  draft.replace(draft.find("\">\n"), 3, "\" draft=\"true\">\n");
  auto d = lint_text("hands_draft.xml", draft, opt);
  for (const auto& f : d.findings) EXPECT_FALSE(f.code == "hand" && f.where.line == 5) << f.where.format();
  auto bad = lint_text("hands_bad.xml", repertoire("  <clip id=\"a\" take=\"boxing_toes\" start=\"3\" end=\"4\" action=\"jab\" hand=\"left\"/>\n"), opt);
  expect_finding(bad, "schema", 3, 0, "hand");
}
