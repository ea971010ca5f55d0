// BVH reader: what real files contain, and every malformed input it must reject with path:line:col.
#include <gtest/gtest.h>

#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "ringside/mocap/bvh.hpp"

using namespace ringside;
using namespace ringside::pipeline;

namespace {

// Two joints, ZXY root with positions first, a child with XYZ rotations; 2 frames.
const char* kSmall =
    "HIERARCHY\n"                                                              // 1
    "ROOT Hips\n"                                                              // 2
    "{\n"                                                                      // 3
    "  OFFSET 0 0 0\n"                                                         // 4
    "  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"  // 5
    "  JOINT Spine\n"                                                          // 6
    "  {\n"                                                                    // 7
    "    OFFSET 0 10 0\n"                                                      // 8
    "    CHANNELS 3 Xrotation Yrotation Zrotation\n"                           // 9
    "    End Site\n"                                                           // 10
    "    {\n"                                                                  // 11
    "      OFFSET 0 5 0\n"                                                     // 12
    "    }\n"                                                                  // 13
    "  }\n"                                                                    // 14
    "}\n"                                                                      // 15
    "MOTION\n"                                                                 // 16
    "Frames: 2\n"                                                              // 17
    "Frame Time: 0.01\n"                                                       // 18
    "1 2 3 10 20 30 40 50 60\n"                                                // 19
    "4 5 6 11 21 31 41 51 61\n";                                               // 20

std::string replace(std::string s, const std::string& from, const std::string& to) {
  auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) s.replace(at, from.size(), to);
  return s;
}

void expect_error(const std::string& text, int line, int col, const std::string& needle,
                  const BvhReadOptions& opt = {}) {
  auto r = parse_bvh(text, "t.bvh", opt);
  ASSERT_FALSE(r.ok()) << "accepted: " << needle;
  const auto& e = r.error();
  EXPECT_EQ(e.kind, ErrorKind::BadInput);
  EXPECT_EQ(e.where.line, line) << e.format();
  if (col > 0) { EXPECT_EQ(e.where.column, col) << e.format(); }
  EXPECT_NE(e.where.message.find(needle), std::string::npos) << e.format();
  EXPECT_EQ(e.format().rfind("t.bvh:" + std::to_string(line) + ":", 0), 0u) << e.format();
}

}  // namespace

TEST(BvhReader, ReadsHierarchyChannelsAndMotion) {
  auto r = parse_bvh(kSmall, "t.bvh");
  ASSERT_TRUE(r.ok()) << r.error().format();
  const BvhFile& b = r.value();
  ASSERT_EQ(b.joints.size(), 2u);
  EXPECT_EQ(b.joints[0].name, "Hips");
  EXPECT_EQ(b.joints[1].name, "Spine");
  EXPECT_EQ(b.joints[1].parent, 0);
  EXPECT_EQ(b.joints[1].offset[1], 10);
  EXPECT_EQ(b.joints[1].first_channel, 6);
  ASSERT_EQ(b.end_sites.size(), 1u);
  EXPECT_EQ(b.end_sites[0].parent, 1);
  EXPECT_EQ(b.end_sites[0].offset[1], 5);
  EXPECT_EQ(b.channel_count, 9);
  EXPECT_EQ(b.frame_count, 2);
  EXPECT_DOUBLE_EQ(b.frame_time, 0.01);
  EXPECT_EQ(b.first_frame_line, 19);
  EXPECT_FLOAT_EQ(b.frame(1)[0], 4);
  EXPECT_FLOAT_EQ(b.frame(1)[8], 61);
  auto order = b.joints[0].rotation_order();
  ASSERT_EQ(order.size(), 3u);
  EXPECT_EQ(order[0], BvhChannel::Zrotation);
  EXPECT_EQ(order[2], BvhChannel::Yrotation);
  EXPECT_TRUE(b.warnings.empty());
}

TEST(BvhReader, AcceptsCrlfTabsScientificNotationSignsAndTrailingBlanks) {
  std::string t = kSmall;
  std::string crlf;
  for (char c : t) {
    if (c == '\n') crlf += " \t\r\n";  // trailing blanks, then CRLF
    else if (c == ' ') crlf += "\t ";
    else crlf += c;
  }
  crlf = replace(crlf, "4\t 5\t 6", "4e0\t +5.0E+00\t 0.6e1");
  crlf += "\r\n\r\n";  // blank lines at the end
  auto r = parse_bvh(crlf, "t.bvh");
  ASSERT_TRUE(r.ok()) << r.error().format();
  EXPECT_FLOAT_EQ(r->frame(1)[0], 4);
  EXPECT_FLOAT_EQ(r->frame(1)[1], 5);
  EXPECT_FLOAT_EQ(r->frame(1)[2], 6);
  EXPECT_EQ(r->joints[1].name, "Spine");
}

TEST(BvhReader, KeepsFullPrecisionOfPlainDecimals) {
  std::string t = replace(kSmall, "1 2 3 10", "-176.896808 0.0083333 .5 -0");
  auto r = parse_bvh(t, "t.bvh");
  ASSERT_TRUE(r.ok()) << r.error().format();
  EXPECT_EQ(r->frame(0)[0], -176.896808f);
  EXPECT_EQ(r->frame(0)[1], 0.0083333f);
  EXPECT_EQ(r->frame(0)[2], 0.5f);
  EXPECT_EQ(r->frame(0)[3], 0.0f);
}

TEST(BvhReader, PositionChannelsAfterRotationsAndSixChannelJoints) {
  std::string t = replace(kSmall, "CHANNELS 3 Xrotation Yrotation Zrotation",
                          "CHANNELS 6 Yrotation Xposition Zrotation Yposition Xrotation Zposition");
  t = replace(t, "1 2 3 10 20 30 40 50 60", "1 2 3 10 20 30 40 0.5 50 10.5 60 0.25");
  t = replace(t, "4 5 6 11 21 31 41 51 61", "4 5 6 11 21 31 41 0 51 10 61 0");
  auto r = parse_bvh(t, "t.bvh");
  ASSERT_TRUE(r.ok()) << r.error().format();
  const auto& j = r->joints[1];
  EXPECT_TRUE(j.has_position());
  ASSERT_EQ(j.channels.size(), 6u);
  auto order = j.rotation_order();
  EXPECT_EQ(order[0], BvhChannel::Yrotation);
  EXPECT_EQ(order[1], BvhChannel::Zrotation);
  EXPECT_EQ(order[2], BvhChannel::Xrotation);
  EXPECT_EQ(r->channel_count, 12);
}

TEST(BvhReader, JointNamesWithSpacesAndMultipleEndSites) {
  std::string t = replace(kSmall, "JOINT Spine", "JOINT Lower Spine 1");
  t = replace(t, "      OFFSET 0 5 0\n    }\n", "      OFFSET 0 5 0\n    }\n    End Site\n    {\n      OFFSET 1 0 0\n    }\n");
  auto r = parse_bvh(t, "t.bvh");
  ASSERT_TRUE(r.ok()) << r.error().format();
  EXPECT_EQ(r->joints[1].name, "Lower Spine 1");
  EXPECT_EQ(r->end_sites.size(), 2u);
}

TEST(BvhReader, VeryLongMotionLines) {
  // A chain of 3000 joints: every motion line holds 9003 values (about 40 KB).
  std::string t = "HIERARCHY\nROOT j0\n{\nOFFSET 0 0 0\nCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n";
  const int n = 3000;
  for (int i = 1; i < n; ++i) t += "JOINT j" + std::to_string(i) + "\n{\nOFFSET 0 1 0\nCHANNELS 3 Zrotation Xrotation Yrotation\n";
  t += "End Site\n{\nOFFSET 0 1 0\n}\n";
  for (int i = 0; i < n; ++i) t += "}\n";
  t += "MOTION\nFrames: 3\nFrame Time: 0.0333333\n";
  for (int f = 0; f < 3; ++f) {
    for (int c = 0; c < 3 * n + 3; ++c) t += std::to_string(c % 90) + ".123456 ";
    t += "\n";
  }
  auto r = parse_bvh(t, "long.bvh");
  ASSERT_TRUE(r.ok()) << r.error().format();
  EXPECT_EQ(r->joints.size(), static_cast<size_t>(n));
  EXPECT_EQ(r->channel_count, 3 * n + 3);
  EXPECT_FLOAT_EQ(r->frame(2)[3 * n + 2], (3 * n + 2) % 90 + 0.123456f);
}

TEST(BvhReader, ExtraMotionLinesWarnOrFailWhenStrict) {
  std::string t = std::string(kSmall) + "7 8 9 12 22 32 42 52 62\n";
  auto r = parse_bvh(t, "t.bvh");
  ASSERT_TRUE(r.ok()) << r.error().format();
  EXPECT_EQ(r->frame_count, 2);
  ASSERT_EQ(r->warnings.size(), 1u);
  EXPECT_EQ(r->warnings[0].line, 21);
  EXPECT_NE(r->warnings[0].message.find("1 motion line beyond the 2 frames"), std::string::npos);
  expect_error(t, 21, 0, "more motion lines than the 2 frames", {.strict = true});
}

TEST(BvhReaderErrors, TruncatedHierarchy) {
  std::string t(kSmall);
  t = t.substr(0, t.find("    End Site"));
  expect_error(t, 10, 0, "unexpected end of file inside joint 'Spine' (opened at line 6)");
}

TEST(BvhReaderErrors, TruncatedMotion) {
  std::string t(kSmall);
  t = t.substr(0, t.size() - 10);  // cut inside the last frame
  expect_error(t, 20, 0, "file ends inside frame 2");
}

TEST(BvhReaderErrors, FewerFramesThanDeclared) {
  std::string t = replace(kSmall, "Frames: 2", "Frames: 5");
  expect_error(t, 17, 1, "the header declares 5 frames, but the motion data ends after 2 (line 20)");
}

TEST(BvhReaderErrors, WrongValueCountOnALine) {
  expect_error(replace(kSmall, "4 5 6 11 21 31 41 51 61", "4 5 6 11 21 31 41 51"), 20, 0,
               "frame 2 has 8 values, but the CHANNELS declare 9");
  expect_error(replace(kSmall, "4 5 6 11 21 31 41 51 61", "4 5 6 11 21 31 41 51 61 71"), 20, 25,
               "frame 2 has more than the 9 values");
}

TEST(BvhReaderErrors, WrongChannelCountInHierarchy) {
  expect_error(replace(kSmall, "CHANNELS 3 Xrotation", "CHANNELS 7 Xrotation"), 9, 14, "channel count of joint 'Spine' must be 0..6");
  expect_error(replace(kSmall, "CHANNELS 3 Xrotation Yrotation Zrotation", "CHANNELS 3 Xrotation Yrotation"), 10, 5,
               "unknown channel 'End'");
}

TEST(BvhReaderErrors, NonNumericValue) {
  expect_error(replace(kSmall, "4 5 6 11", "4 5 six 11"), 20, 5, "'six' is not a number");
  expect_error(replace(kSmall, "OFFSET 0 10 0", "OFFSET 0 1o 0"), 8, 14, "expected OFFSET y, found '1o'");
}

TEST(BvhReaderErrors, NanAndInfinity) {
  expect_error(replace(kSmall, "4 5 6 11", "4 nan 6 11"), 20, 3, "value 'nan' is not finite");
  expect_error(replace(kSmall, "4 5 6 11", "4 5 -inf 11"), 20, 5, "value '-inf' is not finite");
  expect_error(replace(kSmall, "4 5 6 11", "4 5 1e999 11"), 20, 5, "is not finite");
  expect_error(replace(kSmall, "OFFSET 0 10 0", "OFFSET 0 inf 0"), 8, 14, "OFFSET y is not finite");
}

TEST(BvhReaderErrors, MissingMotion) {
  std::string t(kSmall);
  t = t.substr(0, t.find("MOTION"));
  expect_error(t, 16, 0, "missing MOTION section");
  expect_error(replace(kSmall, "MOTION", "MOTON"), 16, 1, "expected MOTION, found 'MOTON'");
}

TEST(BvhReaderErrors, ZeroFrames) {
  expect_error(replace(kSmall, "Frames: 2", "Frames: 0"), 17, 9, "the take has zero frames");
}

TEST(BvhReaderErrors, UnknownChannelName) {
  expect_error(replace(kSmall, "Yrotation Zrotation\n", "Yrotation Wrotation\n"), 9, 36, "unknown channel 'Wrotation'");
}

TEST(BvhReaderErrors, BadFrameTimeAndHeader) {
  expect_error(replace(kSmall, "Frame Time: 0.01", "Frame Time: 0"), 18, 13, "frame time must be positive");
  expect_error(replace(kSmall, "HIERARCHY", "HIERACHY"), 1, 1, "expected HIERARCHY");
  expect_error("", 1, 1, "empty file");
  expect_error(replace(kSmall, "Frames: 2", "Frames: 2.5"), 17, 9, "frame count must be a whole number");
}

TEST(BvhReaderErrors, UnreadablePathIsAnIoError) {
  auto r = read_bvh("/nonexistent/dir/take.bvh");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().kind, ErrorKind::Io);
  EXPECT_EQ(r.error().format(), "/nonexistent/dir/take.bvh: error: cannot read: No such file or directory");
}

namespace {

// A take large enough (about 2 MB) for the reader to parse it in two halves.
std::string large_take(int frames) {
  std::string t = "HIERARCHY\nROOT Hips\n{\nOFFSET 0 0 0\nCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n";
  for (int i = 1; i < 20; ++i) t += "JOINT j" + std::to_string(i) + "\n{\nOFFSET 0 1 0\nCHANNELS 3 Zrotation Xrotation Yrotation\n";
  t += "End Site\n{\nOFFSET 0 1 0\n}\n";
  for (int i = 0; i < 20; ++i) t += "}\n";
  t += "MOTION\nFrames: " + std::to_string(frames) + "\nFrame Time: 0.01\n";
  for (int f = 0; f < frames; ++f) {
    for (int c = 0; c < 63; ++c) t += std::to_string((f * 63 + c) % 1000 - 500) + ".12345 ";
    t += (f % 3 == 0) ? "\r\n" : "\n";
    if (f % 97 == 0) t += "\n";  // blank lines between frames
  }
  return t;
}

}  // namespace

TEST(BvhReader, ParallelParseEqualsSerialParse) {
  const std::string t = large_take(3000);
  ASSERT_GT(t.size(), 1u << 20);
  auto serial = parse_bvh(t, "big.bvh", {.threads = 1});
  auto parallel = parse_bvh(t, "big.bvh", {.threads = 2});
  ASSERT_TRUE(serial.ok() && parallel.ok());
  EXPECT_EQ(serial->motion, parallel->motion);
  EXPECT_EQ(serial->first_frame_line, parallel->first_frame_line);
  // With an extra line, a short line in either half, or fewer lines than declared, both report the
  // same diagnostic.
  auto same = [&](const std::string& text, bool ok) {
    auto a = parse_bvh(text, "big.bvh", {.threads = 1});
    auto b = parse_bvh(text, "big.bvh", {.threads = 2});
    ASSERT_EQ(a.ok(), ok);
    ASSERT_EQ(b.ok(), ok);
    if (!ok) EXPECT_EQ(a.error().format(), b.error().format());
    else EXPECT_EQ(a->warnings.size(), b->warnings.size());
  };
  same(t + "1 2 3\n", true);
  std::string late = t;
  late.replace(late.rfind("500.12345 "), 10, "");  // drop a value near the end
  same(late, false);
  std::string early = t;
  early.replace(early.find("500.12345 ", early.find("MOTION")), 10, "x ");
  same(early, false);
  same(t.substr(0, t.size() * 3 / 4), false);
}

TEST(BvhReader, DeepNestingIsParsedWithoutRecursionUpToTheJointLimit) {
  // Joints nested kMaxBvhJoints deep parse (a recursive reader would need that much stack); 200,000
  // nested joints are refused at the limit, with the line, and without recursion either.
  auto nested = [](int n) {
    std::string t = "HIERARCHY\nROOT j\n{\nOFFSET 0 0 0\nCHANNELS 3 Zrotation Xrotation Yrotation\n";
    t.reserve(static_cast<size_t>(n) * 40);
    for (int i = 1; i < n; ++i) t += "JOINT j\n{\nOFFSET 0 1 0\n";
    for (int i = 0; i < n; ++i) t += "}\n";
    return t + "MOTION\nFrames: 1\nFrame Time: 0.01\n0 0 0\n";
  };
  const int n = static_cast<int>(kMaxBvhJoints);
  const std::string t = nested(n);
  auto r = parse_bvh(t, "deep.bvh");
  ASSERT_TRUE(r.ok()) << r.error().format();
  EXPECT_EQ(r->joints.size(), static_cast<size_t>(n));
  EXPECT_EQ(r->joints.back().parent, n - 2);
  auto truncated = parse_bvh(t.substr(0, t.find("MOTION") - 400), "deep.bvh");
  ASSERT_FALSE(truncated.ok());
  EXPECT_NE(truncated.error().where.message.find("unexpected end of file inside joint 'j'"), std::string::npos);
  auto huge = parse_bvh(nested(200000), "huge.bvh");
  ASSERT_FALSE(huge.ok());
  EXPECT_EQ(huge.error().where.line, 3 * n + 3);  // the JOINT keyword of joint kMaxBvhJoints + 1
  EXPECT_NE(huge.error().where.message.find("more than 4096 joints"), std::string::npos) << huge.error().format();
}

// The reader's fast paths (16-byte masks, then a per-character one) against std::from_chars, on
// values of every shape motion data has and some it rarely has: signs, no integer or no fraction
// digits, up to 10 digits each side, exponents, runs of 1 to 20 blanks and tabs, LF and CRLF lines.
TEST(BvhReader, MotionValuesOfEveryShapeReadAsFromChars) {
  constexpr int kJoints = 20, kFrames = 300, kValues = kJoints * 3;
  std::string text = "HIERARCHY\nROOT J0\n{\n  OFFSET 0 0 0\n  CHANNELS 3 Zrotation Xrotation Yrotation\n";
  for (int j = 1; j < kJoints; ++j) text += "JOINT J" + std::to_string(j) + "\n{\n  OFFSET 0 1 0\n  CHANNELS 3 Zrotation Xrotation Yrotation\n";
  text += "End Site\n{\n  OFFSET 0 1 0\n}\n";
  for (int j = 0; j < kJoints; ++j) text += "}\n";
  text += "MOTION\nFrames: " + std::to_string(kFrames) + "\nFrame Time: 0.01\n";
  std::uint64_t state = 12345;
  const auto next = [&](int n) {  // a small deterministic generator
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<int>((state >> 33) % static_cast<std::uint64_t>(n));
  };
  std::vector<float> expected;
  for (int f = 0; f < kFrames; ++f) {
    for (int k = 0; k < kValues; ++k) {
      std::string v;
      const int sign = next(4);
      if (sign == 1) v += '-';
      if (sign == 2) v += '+';
      const int int_digits = next(11), frac_digits = next(11);
      const bool point = next(5) > 0 || int_digits == 0;
      for (int d = 0; d < int_digits; ++d) v += static_cast<char>('0' + next(10));
      if (point) v += '.';
      for (int d = 0; d < frac_digits || (int_digits == 0 && d == 0); ++d) v += static_cast<char>('0' + next(10));
      if (next(12) == 0) v += next(2) ? "e-3" : "E+2";
      double d = 0;
      const char* s = v.data() + (v[0] == '+');
      std::from_chars(s, v.data() + v.size(), d);
      expected.push_back(static_cast<float>(d));
      text += v;
      if (k + 1 < kValues) text += std::string(1 + next(next(4) == 0 ? 20 : 4), next(6) == 0 ? '\t' : ' ');
    }
    text += next(5) == 0 ? "\r\n" : "\n";
  }
  auto bvh = parse_bvh(text, "shapes.bvh");
  ASSERT_TRUE(bvh.ok()) << bvh.error().format();
  ASSERT_EQ(bvh->motion.size(), expected.size());
  for (size_t i = 0; i < expected.size(); ++i)
    ASSERT_EQ(std::bit_cast<std::uint32_t>(bvh->motion[i]), std::bit_cast<std::uint32_t>(expected[i]))
        << "value " << i << " of frame " << i / kValues + 1 << ": " << bvh->motion[i] << " for " << expected[i];
}
