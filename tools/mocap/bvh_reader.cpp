// BVH reader: one pass over the text, no token vectors. The hierarchy is parsed iteratively with an
// explicit stack of open joints (no recursion, so deep nesting cannot overflow the call stack);
// motion lines are parsed in place with std::from_chars.
#include <bit>
#include <charconv>
#include <cmath>
#include <limits>
#include <cstdint>
#include <cstring>
#include <optional>
#include <string>

#include "ringside/mocap/bvh.hpp"
#include "ringside/infra/file_io.hpp"
#include "ringside/infra/format.hpp"
#include "ringside/infra/parallel.hpp"
#include "decimal.hpp"

namespace ringside::pipeline {

const char* to_string(BvhChannel c) {
  static const char* names[] = {"Xposition", "Yposition", "Zposition",
                                "Xrotation", "Yrotation", "Zrotation"};
  return names[static_cast<int>(c)];
}

bool BvhJoint::has_position() const {
  for (auto c : channels)
    if (!is_rotation(c)) return true;
  return false;
}
bool BvhJoint::has_rotation() const {
  for (auto c : channels)
    if (is_rotation(c)) return true;
  return false;
}
std::vector<BvhChannel> BvhJoint::rotation_order() const {
  std::vector<BvhChannel> out;
  for (auto c : channels)
    if (is_rotation(c)) out.push_back(c);
  return out;
}

namespace {

struct ParseError {
  Error error;
};

class Reader {
 public:
  Reader(std::string_view text, const std::string& path, const BvhReadOptions& options)
      : p_(text.data()), end_(text.data() + text.size()), line_start_(p_), path_(path), options_(options) {}

  BvhFile parse() {
    BvhFile file;
    file.path = path_;
    skip_space();
    if (at_end()) fail("empty file: expected HIERARCHY");
    auto kw = word();
    if (!iequals(kw, "HIERARCHY")) fail_at(kw, "expected HIERARCHY, found '" + std::string(kw) + "'");
    skip_space();
    kw = word();
    if (kw.empty()) fail("unexpected end of file: expected ROOT");
    if (!iequals(kw, "ROOT")) fail_at(kw, "expected ROOT, found '" + std::string(kw) + "'");
    parse_joint(file, -1, kw);
    skip_space();
    if (at_end()) fail("unexpected end of file: missing MOTION section");
    kw = word();
    if (iequals(kw, "ROOT"))
      fail_at(kw, "a second ROOT hierarchy: files with several skeletons are not supported");
    if (!iequals(kw, "MOTION")) fail_at(kw, "expected MOTION, found '" + std::string(kw) + "'");
    parse_motion(file);
    return file;
  }

 private:
  const char* p_;
  const char* end_;
  const char* line_start_;
  int line_ = 1;
  const std::string& path_;
  const BvhReadOptions& options_;
  int channel_count_ = 0;

  bool at_end() const { return p_ >= end_; }
  int column_of(const char* at) const { return static_cast<int>(at - line_start_) + 1; }

  [[noreturn]] void fail_line_col(int line, int col, std::string msg) {
    throw ParseError{Error::input(path_, line, col, std::move(msg))};
  }
  [[noreturn]] void fail(std::string msg) { fail_line_col(line_, column_of(p_), std::move(msg)); }
  [[noreturn]] void fail_at(std::string_view token, std::string msg) {
    fail_line_col(line_, column_of(token.data()), std::move(msg));
  }

  void newline() {
    ++line_;
    line_start_ = p_;
  }
  // Skips blanks and line breaks (LF, CRLF or lone CR).
  void skip_space() {
    while (p_ < end_) {
      char c = *p_;
      if (c == ' ' || c == '\t' || c == '\f' || c == '\v') {
        ++p_;
      } else if (c == '\n') {
        ++p_;
        newline();
      } else if (c == '\r') {
        ++p_;
        if (p_ < end_ && *p_ == '\n') ++p_;
        newline();
      } else {
        break;
      }
    }
  }
  void skip_blanks() {
    while (p_ < end_ && (*p_ == ' ' || *p_ == '\t' || *p_ == '\f' || *p_ == '\v')) ++p_;
  }
  static bool is_space(char c) {
    return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
  }
  // The next run of non-blank characters on the current position (may be empty at EOF).
  std::string_view word() {
    const char* s = p_;
    while (p_ < end_ && !is_space(*p_)) ++p_;
    return {s, static_cast<size_t>(p_ - s)};
  }
  // The rest of the line, trimmed (joint names may contain spaces).
  std::string_view rest_of_line() {
    skip_blanks();
    const char* s = p_;
    while (p_ < end_ && *p_ != '\n' && *p_ != '\r') ++p_;
    const char* e = p_;
    while (e > s && (e[-1] == ' ' || e[-1] == '\t')) --e;
    return {s, static_cast<size_t>(e - s)};
  }

  // Parses a finite number at p_ (optional leading '+'); `what` names it in messages.
  double number(const char* what) {
    skip_space();
    if (at_end()) fail(std::string("unexpected end of file: expected ") + what);
    const char* s = p_;
    const char* q = p_;
    if (*q == '+') ++q;
    double v = 0;
    auto [ptr, ec] = std::from_chars(q, end_, v);
    if (ec == std::errc::result_out_of_range)
      fail_at({s, static_cast<size_t>(ptr - s)}, std::string(what) + " is not finite (out of range)");
    if (ec != std::errc() || (ptr < end_ && !is_space(*ptr))) {
      const char* e = s;
      while (e < end_ && !is_space(*e)) ++e;
      fail_at({s, static_cast<size_t>(e - s)},
              std::string("expected ") + what + ", found '" + std::string(s, e) + "'");
    }
    if (!std::isfinite(v)) fail_at({s, static_cast<size_t>(ptr - s)}, std::string(what) + " is not finite");
    p_ = ptr;
    return v;
  }

  std::array<double, 3> offset() {
    std::array<double, 3> o{};
    static const char* names[] = {"OFFSET x", "OFFSET y", "OFFSET z"};
    for (int i = 0; i < 3; ++i) o[i] = number(names[i]);
    return o;
  }

  void expect_open_brace(const std::string& owner) {
    skip_space();
    if (at_end()) fail("unexpected end of file: expected '{' after " + owner);
    auto w = word();
    if (w != "{") fail_at(w, "expected '{' after " + owner + ", found '" + std::string(w) + "'");
  }

  // Parses a joint and everything nested in it. Iterative, with an explicit stack: a hostile file
  // nesting joints a million deep must get an answer, not a stack overflow.
  void parse_joint(BvhFile& file, int parent, std::string_view keyword) {
    struct Open {
      int index, line;
      std::string owner;
      bool have_offset = false, have_channels = false;
    };
    std::vector<Open> stack;
    auto open = [&](int parent_index, std::string_view kw) {
      const int kw_line = line_;
      auto name = rest_of_line();
      if (name.empty()) fail_at(kw, std::string(kw) + " without a name");
      if (!valid_utf8(name)) fail_at(kw, std::string(kw) + " name is not valid UTF-8 (glTF and JSON names must be)");
      if (file.joints.size() >= kMaxBvhJoints)
        fail_at(kw, "more than " + std::to_string(kMaxBvhJoints) + " joints (the limit, docs/reliability.md)");
      const int index = static_cast<int>(file.joints.size());
      file.joints.push_back({});
      file.joints[index].name = std::string(name);
      file.joints[index].parent = parent_index;
      file.joints[index].line = kw_line;
      stack.push_back({index, kw_line, "joint '" + std::string(name) + "'"});
      expect_open_brace(stack.back().owner);
    };
    open(parent, keyword);
    while (!stack.empty()) {
      Open& top = stack.back();
      skip_space();
      if (at_end())
        fail("unexpected end of file inside " + top.owner + " (opened at line " + std::to_string(top.line) +
             "): truncated file?");
      auto w = word();
      if (w == "}") {
        if (!top.have_offset) fail(top.owner + " has no OFFSET");
        stack.pop_back();
      } else if (iequals(w, "OFFSET")) {
        if (top.have_offset) fail_at(w, "second OFFSET in " + top.owner);
        file.joints[top.index].offset = offset();
        top.have_offset = true;
      } else if (iequals(w, "CHANNELS")) {
        if (top.have_channels) fail_at(w, "second CHANNELS in " + top.owner);
        top.have_channels = true;
        parse_channels(file.joints[top.index], top.owner);
      } else if (iequals(w, "JOINT")) {
        if (!top.have_offset) fail_at(w, top.owner + " has no OFFSET before its children");
        open(top.index, w);  // invalidates `top`
      } else if (iequals(w, "End")) {
        parse_end_site(file, top.index, w);
      } else {
        fail_at(w, "unexpected '" + std::string(w) + "' in " + top.owner +
                       " (expected OFFSET, CHANNELS, JOINT, End Site or '}')");
      }
    }
  }

  void parse_channels(BvhJoint& joint, const std::string& owner) {
    skip_space();
    const char* s = p_;
    double n = number("channel count");
    if (n < 0 || n > 6 || n != std::floor(n))
      fail_line_col(line_, column_of(s), "channel count of " + owner + " must be 0..6, found " +
                                             std::string(s, p_));
    joint.first_channel = channel_count_;
    int count = static_cast<int>(n);
    unsigned seen = 0;
    for (int i = 0; i < count; ++i) {
      skip_space();
      if (at_end()) fail("unexpected end of file in the CHANNELS of " + owner);
      auto w = word();
      static const char* names[] = {"Xposition", "Yposition", "Zposition",
                                    "Xrotation", "Yrotation", "Zrotation"};
      int found = -1;
      for (int k = 0; k < 6; ++k)
        if (iequals(w, names[k])) found = k;
      if (found < 0)
        fail_at(w, "unknown channel '" + std::string(w) + "' in " + owner +
                       " (expected X/Y/Z followed by position or rotation)");
      if (seen & (1u << found)) fail_at(w, "channel " + std::string(w) + " repeated in " + owner);
      seen |= 1u << found;
      joint.channels.push_back(static_cast<BvhChannel>(found));
    }
    channel_count_ += count;
  }

  void parse_end_site(BvhFile& file, int parent, std::string_view end_kw) {
    int kw_line = line_;
    skip_blanks();
    auto w = word();
    if (!iequals(w, "Site")) fail_at(end_kw, "expected 'End Site'");
    if (file.end_sites.size() >= kMaxBvhJoints)
      fail_at(end_kw, "more than " + std::to_string(kMaxBvhJoints) + " End Sites (the limit, docs/reliability.md)");
    expect_open_brace("End Site");
    skip_space();
    auto o = word();
    if (!iequals(o, "OFFSET")) fail_at(o, "expected OFFSET in End Site");
    BvhEndSite site;
    site.parent = parent;
    site.offset = offset();
    site.line = kw_line;
    skip_space();
    if (at_end()) fail("unexpected end of file in End Site (opened at line " + std::to_string(kw_line) + ")");
    auto c = word();
    if (c != "}") fail_at(c, "expected '}' closing End Site, found '" + std::string(c) + "'");
    file.end_sites.push_back(site);
  }

  // "Frames:" and "Frame Time:" may be written with or without a space before the colon.
  void expect_label(std::initializer_list<const char*> words, const char* label) {
    skip_space();
    if (at_end()) fail(std::string("unexpected end of file: expected '") + label + "'");
    const char* start = p_;
    size_t i = 0;
    for (const char* expected : words) {
      if (i++ > 0) skip_blanks();
      auto w = word();
      std::string_view ew(expected);
      bool last = i == words.size();
      if (last && w.size() > 0 && w.back() == ':') w.remove_suffix(1);
      else if (last) {
        skip_blanks();
        if (p_ < end_ && *p_ == ':') ++p_;
        else fail_line_col(line_, column_of(start), std::string("expected '") + label + "'");
      }
      if (!iequals(w, ew)) fail_line_col(line_, column_of(start), std::string("expected '") + label + "'");
    }
  }

  // The values at p while they take the 16-byte fast path and the row has room: a loop with little
  // else in it (what it leaves, the caller's general loop reads, with its checks and messages).
  static const char* fast_values(const char* p, const char* end, float* row, int& k, const int cc) {
    int n = k;
    for (double v; n < cc;) {
      const char* next = detail::parse_value16(p, end, v);
      if (!next) break;
      row[n++] = static_cast<float>(v);
      p = next;
    }
    k = n;
    return p;
  }

  // Parses motion lines from p_ (at the line break before the first line) into rows [frame, n) of
  // file.motion until end_; returns the frame reached. Handles lines beyond n (warning or error).
  int parse_rows(BvhFile& file, int frame, const int n, int& last_data_line) {
    const int cc = channel_count_ ? channel_count_ : file.channel_count;
    float* out = file.motion.data();
    while (p_ < end_) {
      // Move to the next line.
      if (*p_ == '\r') { ++p_; if (p_ < end_ && *p_ == '\n') ++p_; newline(); }
      else if (*p_ == '\n') { ++p_; newline(); }
      skip_blanks();
      if (p_ >= end_) break;
      if (*p_ == '\n' || *p_ == '\r') continue;  // blank line
      if (frame == n) {
        if (options_.strict)
          fail("more motion lines than the " + std::to_string(n) +
               " frames the header declares (this line would be frame " + std::to_string(n + 1) + ")");
        int first_extra = line_, extra = 0;
        while (p_ < end_) {  // count the non-blank lines left
          skip_blanks();
          if (p_ < end_ && *p_ != '\n' && *p_ != '\r') ++extra;
          while (p_ < end_ && *p_ != '\n' && *p_ != '\r') ++p_;
          skip_space();
        }
        file.warnings.push_back({path_, first_extra, 1, Severity::Warning,
                                 std::to_string(extra) + " motion line" + (extra == 1 ? "" : "s") +
                                     " beyond the " + std::to_string(n) +
                                     " frames the header declares; ignored (use --strict to reject)"});
        break;
      }
      if (frame == 0) file.first_frame_line = line_;
      float* row = out + static_cast<size_t>(frame) * cc;
      int k = 0;
      while (p_ < end_ && *p_ != '\n' && *p_ != '\r') {
        p_ = fast_values(p_, end_, row, k, cc);
        if (p_ >= end_ || *p_ == '\n' || *p_ == '\r') break;
        const char* v0 = p_;
        double v;
        if (const char* fast = detail::parse_plain_decimal(p_, end_, v)) {
          if (k == cc)
            fail_line_col(line_, column_of(v0), "frame " + std::to_string(frame + 1) + " has more than the " +
                                                    std::to_string(cc) + " values the CHANNELS declare");
          row[k++] = static_cast<float>(v);
          p_ = detail::skip_separators(fast, end_);
          continue;
        }
        const char* q = p_;
        if (*q == '+') ++q;
        auto [ptr, ec] = std::from_chars(q, end_, v);
        if (ec == std::errc::result_out_of_range)
          fail_line_col(line_, column_of(v0), "frame " + std::to_string(frame + 1) + ": value '" +
                                                  std::string(v0, ptr) + "' is not finite (out of range)");
        if (ec != std::errc() || (ptr < end_ && !is_space(*ptr))) {
          const char* e = v0;
          while (e < end_ && !is_space(*e)) ++e;
          fail_line_col(line_, column_of(v0), "frame " + std::to_string(frame + 1) + ": '" +
                                                  std::string(v0, e) + "' is not a number");
        }
        if (!std::isfinite(v))
          fail_line_col(line_, column_of(v0), "frame " + std::to_string(frame + 1) + ": value '" +
                                                  std::string(v0, ptr) + "' is not finite");
        // Motion is stored as float: a value beyond FLT_MAX would become infinity there (and a NaN
        // quaternion downstream). (The fast path's 15 digits always fit.)
        if (std::fabs(v) > std::numeric_limits<float>::max())
          fail_line_col(line_, column_of(v0), "frame " + std::to_string(frame + 1) + ": value '" + std::string(v0, ptr) +
                                                  "' does not fit a float (at most 3.4e38)");
        if (k == cc)
          fail_line_col(line_, column_of(v0), "frame " + std::to_string(frame + 1) + " has more than the " +
                                                  std::to_string(cc) + " values the CHANNELS declare");
        row[k++] = static_cast<float>(v);
        p_ = ptr;
        skip_blanks();
      }
      if (k < cc) {
        if (p_ >= end_)
          fail("file ends inside frame " + std::to_string(frame + 1) + " (" + std::to_string(k) + " of " +
               std::to_string(cc) + " values): truncated file?");
        fail("frame " + std::to_string(frame + 1) + " has " + std::to_string(k) + " values, but the CHANNELS declare " +
             std::to_string(cc));
      }
      ++frame;
      last_data_line = line_;
    }
    return frame;
  }

  // A line start near the middle of the motion text, or nullptr when the take is small.
  const char* split_point() const {
    if (end_ - p_ < (1 << 20)) return nullptr;
    const char* m = p_ + (end_ - p_) / 2;
    while (m < end_ && *m != '\n' && *m != '\r') ++m;
    if (m < end_ && *m == '\r' && m + 1 < end_ && m[1] == '\n') ++m;
    return m + 1 < end_ ? m + 1 : nullptr;
  }

  // Counts the non-blank lines in [from, to) and the line breaks (CRLF, LF or lone CR count once);
  // `from` is at a line break, `to` just after one.
  static int count_lines(const char* from, const char* to, int& breaks) {
    if (!std::memchr(from, '\r', static_cast<size_t>(to - from))) {
      // LF only (the usual case): a line per '\n', found with memchr; a line counts when it holds
      // more than blanks.
      int lines = 0;
      breaks = 0;
      for (const char* line = from; line < to;) {
        const char* nl = static_cast<const char*>(std::memchr(line, '\n', static_cast<size_t>(to - line)));
        const char* line_end = nl ? nl : to;
        const char* c = line;
        while (c < line_end && (*c == ' ' || *c == '\t' || *c == '\f' || *c == '\v')) ++c;
        lines += c < line_end;
        if (!nl) break;
        ++breaks;
        line = nl + 1;
      }
      return lines;
    }
    int lines = 0;
    bool content = false;
    breaks = 0;
    for (const char* c = from; c < to; ++c) {
      if (*c == '\n' || *c == '\r') {
        if (*c == '\r' && c + 1 < to && c[1] == '\n') ++c;
        ++breaks;
        lines += content;
        content = false;
      } else if (*c != ' ' && *c != '\t' && *c != '\f' && *c != '\v') {
        content = true;
      }
    }
    return lines + content;
  }

  void parse_motion(BvhFile& file) {
    file.channel_count = channel_count_;
    expect_label({"Frames"}, "Frames:");
    skip_blanks();
    const char* s = p_;
    int frames_line = line_;
    const int frames_col = column_of(s);
    double frames = number("frame count");
    if (frames != std::floor(frames) || frames < 0 || frames > 1e8)
      fail_line_col(frames_line, column_of(s), "frame count must be a whole number, found " + std::string(s, p_));
    if (frames == 0) fail_line_col(frames_line, column_of(s), "the take has zero frames");
    expect_label({"Frame", "Time"}, "Frame Time:");
    skip_blanks();
    const char* ts = p_;
    int time_line = line_;
    double ft = number("frame time");
    if (ft <= 0) fail_line_col(time_line, column_of(ts), "frame time must be positive, found " + std::string(ts, p_));
    if (!(ft >= kMinFrameTime && ft <= kMaxFrameTime))
      fail_line_col(time_line, column_of(ts), "frame time must be between 0.00001 and 10 seconds, found " + std::string(ts, p_));
    file.frame_time = ft;
    const int n = static_cast<int>(frames);
    const int cc = channel_count_;
    // Rest of the Frame Time line must be blank.
    skip_blanks();
    if (p_ < end_ && *p_ != '\n' && *p_ != '\r')
      fail("unexpected text after the frame time");
    // Size the motion from the bytes that are there, not from the header: every frame takes at least
    // a line break, and every value a character and a separator.
    // (Small takes go on to the precise message below, which says where the data ends.)
    const size_t room = static_cast<size_t>(end_ - p_) / (2 * static_cast<size_t>(std::max(cc, 1))) + 1;
    if (static_cast<size_t>(n) > room && static_cast<size_t>(n) * std::max(cc, 1) > (size_t(1) << 20))
      fail_line_col(frames_line, frames_col,
                    "the header declares " + std::to_string(n) + " frames, but the " + std::to_string(end_ - p_) +
                        " bytes of motion data hold at most " + std::to_string(room) + ": truncated file?");
    file.motion.resize(static_cast<size_t>(n) * cc);
    // Large takes are parsed in two halves at once (split at a line start); the halves fill disjoint
    // rows and the first error in file order wins, so the result is the same as a serial parse.
    const char* mid = split_point();
    int frame = 0, last_data_line = 0;
    if (mid) {
      int breaks = 0;
      const int first_frames = count_lines(p_, mid, breaks);
      if (first_frames < n && (options_.threads ? options_.threads : pipeline_threads()) > 1) {
        Reader second(std::string_view(mid - 1, static_cast<size_t>(end_ - (mid - 1))), path_, options_);
        second.line_ = line_ + breaks - 1;
        second.line_start_ = mid - 1;
        const char* full_end = end_;
        std::optional<ParseError> errors[2];
        int reached[2] = {0, 0}, last_lines[2] = {0, 0};
        parallel_for(2, [&](int part) {
          try {
            if (part == 0) {
              end_ = mid;
              reached[0] = parse_rows(file, 0, n, last_lines[0]);
            } else {
              reached[1] = second.parse_rows(file, first_frames, n, last_lines[1]);
            }
          } catch (ParseError& e) {
            errors[part] = std::move(e);
          }
        });
        end_ = full_end;
        if (errors[0]) throw std::move(*errors[0]);
        if (errors[1]) throw std::move(*errors[1]);
        frame = reached[1];
        last_data_line = last_lines[1] ? last_lines[1] : last_lines[0];
        p_ = end_;
      } else {
        frame = parse_rows(file, 0, n, last_data_line);
      }
    } else {
      frame = parse_rows(file, 0, n, last_data_line);
    }
    if (frame < n)
      fail_line_col(frames_line, 1,
                    "the header declares " + std::to_string(n) + " frames, but the motion data ends after " +
                        std::to_string(frame) + (last_data_line > 0 ? " (line " + std::to_string(last_data_line) + ")" : "") +
                        ": truncated file?");
    file.frame_count = n;
  }
};

}  // namespace

Result<BvhFile> parse_bvh(std::string_view text, const std::string& path, const BvhReadOptions& options) {
  try {
    Reader r(text, path, options);
    return r.parse();
  } catch (ParseError& e) {
    return std::move(e.error);
  }
}

Result<BvhFile> read_bvh(const std::string& path, const BvhReadOptions& options) {
  auto file = MappedFile::open(path);
  if (!file) return file.error();
  return parse_bvh(file->bytes(), path, options);
}

}  // namespace ringside::pipeline
