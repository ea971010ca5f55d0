// ASF/AMC reader: a line at a time, each line cut into blank-separated tokens that know their column,
// so every error names path:line:col. Bones are reordered so parents precede children, iteratively
// (a hostile hierarchy cannot overflow the stack). asf_amc_to_bvh composes each bone's rotation in
// double precision.
#include "ringside/mocap/asf_amc.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <unordered_map>

#include <glm/gtc/quaternion.hpp>

#include "ringside/infra/file_io.hpp"
#include "ringside/infra/format.hpp"
#include "ringside/infra/parallel.hpp"
#include "decimal.hpp"

namespace ringside::pipeline {

const char* to_string(AsfDof d) {
  static const char* names[] = {"tx", "ty", "tz", "rx", "ry", "rz", "l"};
  return names[static_cast<int>(d)];
}

int AsfSkeleton::channel_count() const {
  size_t n = root_order.size();
  for (const auto& b : bones) n += b.dofs.size();
  return static_cast<int>(n);
}

int AsfSkeleton::find_bone(std::string_view name) const {
  for (size_t i = 0; i < bones.size(); ++i)
    if (bones[i].name == name) return static_cast<int>(i);
  return -1;
}

namespace {

struct Token {
  std::string_view text;
  int column = 0;
};

struct Fail {
  Error error;
};

// Lines of the text (LF, CRLF or lone CR), each cut into tokens; '#' starts a comment line.
class LineReader {
 public:
  LineReader(std::string_view text, const std::string& path) : p_(text.data()), end_(p_ + text.size()), path_(path) {
    if (text.size() >= 3 && static_cast<unsigned char>(p_[0]) == 0xEF && static_cast<unsigned char>(p_[1]) == 0xBB &&
        static_cast<unsigned char>(p_[2]) == 0xBF)
      p_ += 3;  // a UTF-8 byte order mark
  }

  // The next line with tokens (blank and comment lines skipped); false at the end.
  bool next() {
    while (p_ < end_) {
      ++line_;
      const char* s = p_;
      while (p_ < end_ && *p_ != '\n' && *p_ != '\r') ++p_;
      const char* e = p_;
      // LF, CRLF or a lone CR ends the line.
      if (p_ < end_ && *p_ == '\r') {
        ++p_;
        if (p_ < end_ && *p_ == '\n') ++p_;
      } else if (p_ < end_ && *p_ == '\n') {
        ++p_;
      }
      tokens_.clear();
      for (const char* q = s; q < e;) {
        while (q < e && (*q == ' ' || *q == '\t' || *q == '\f' || *q == '\v')) ++q;
        if (q >= e) break;
        const char* t = q;
        while (q < e && *q != ' ' && *q != '\t' && *q != '\f' && *q != '\v') ++q;
        tokens_.push_back({{t, static_cast<size_t>(q - t)}, static_cast<int>(t - s) + 1});
      }
      if (tokens_.empty() || tokens_[0].text[0] == '#') continue;
      line_start_col_ = 1;
      return true;
    }
    tokens_.clear();
    return false;
  }
  // Keeps the current line for the next call to next().
  void push_back() { held_ = true; }
  bool next_or_held() {
    if (held_) { held_ = false; return true; }
    return next();
  }

  const std::vector<Token>& tokens() const { return tokens_; }
  const Token& at(size_t i) const { return tokens_[i]; }
  size_t size() const { return tokens_.size(); }
  int line() const { return line_; }

  [[noreturn]] void fail(const Token& t, std::string msg) const { throw Fail{Error::input(path_, line_, t.column, std::move(msg))}; }
  [[noreturn]] void fail_line(std::string msg) const {
    throw Fail{Error::input(path_, line_, tokens_.empty() ? 1 : tokens_[0].column, std::move(msg))};
  }
  [[noreturn]] void fail_at_line(int line, std::string msg) const { throw Fail{Error::input(path_, line, 1, std::move(msg))}; }

  double number(size_t i, const char* what) const {
    if (i >= tokens_.size()) fail_line(std::string("expected ") + what + " at the end of the line");
    const Token& t = tokens_[i];
    const char* s = t.text.data();
    const char* e = s + t.text.size();
    if (s < e && *s == '+') ++s;
    double v = 0;
    // Plain decimals the fast way (it may look past the token, inside the text, and must stop at its end).
    if (detail::parse_plain_decimal(s, end_, v) == e) return v;
    auto [ptr, ec] = std::from_chars(s, e, v);
    if (ec == std::errc::result_out_of_range) fail(t, std::string(what) + " is not finite (out of range)");
    if (ec != std::errc() || ptr != e) fail(t, std::string("expected ") + what + ", found '" + std::string(t.text) + "'");
    if (!std::isfinite(v)) fail(t, std::string(what) + " is not finite");
    return v;
  }
  void expect_count(size_t n, const std::string& what) const {
    if (tokens_.size() > n) fail(tokens_[n], "unexpected '" + std::string(tokens_[n].text) + "' after " + what);
    if (tokens_.size() < n) fail_line(what + ": expected " + std::to_string(n - 1) + " values, found " + std::to_string(tokens_.size() - 1));
  }

 private:
  const char* p_;
  const char* end_;
  const std::string& path_;
  int line_ = 0;
  int line_start_col_ = 1;
  bool held_ = false;
  std::vector<Token> tokens_;
};

std::optional<AsfDof> dof_of(std::string_view s) {
  static const char* names[] = {"tx", "ty", "tz", "rx", "ry", "rz", "l"};
  for (int i = 0; i < 7; ++i)
    if (iequals(s, names[i])) return static_cast<AsfDof>(i);
  return std::nullopt;
}

AsfAxisOrder axis_order(const LineReader& in, const Token& t) {
  AsfAxisOrder o{};
  bool ok = t.text.size() == 3;
  unsigned seen = 0;
  for (size_t i = 0; ok && i < 3; ++i) {
    char c = t.text[i];
    int a = (c == 'X' || c == 'x') ? 0 : (c == 'Y' || c == 'y') ? 1 : (c == 'Z' || c == 'z') ? 2 : -1;
    if (a < 0 || (seen & (1u << a))) ok = false;
    else { seen |= 1u << a; o[i] = a; }
  }
  if (!ok) in.fail(t, "expected a rotation order of X, Y and Z once each (like XYZ), found '" + std::string(t.text) + "'");
  return o;
}

std::array<double, 3> three(const LineReader& in, size_t first, const char* what) {
  std::array<double, 3> v{};
  for (int i = 0; i < 3; ++i) v[i] = in.number(first + i, what);
  return v;
}

bool is_section(const LineReader& in) { return in.at(0).text[0] == ':'; }

void parse_units(LineReader& in, AsfSkeleton& s) {
  while (in.next()) {
    if (is_section(in)) { in.push_back(); return; }
    const auto& key = in.at(0);
    if (iequals(key.text, "mass")) {
      in.expect_count(2, "mass");
      s.mass = in.number(1, "mass");
    } else if (iequals(key.text, "length")) {
      in.expect_count(2, "length");
      s.length = in.number(1, "length");
      if (!(s.length > 0)) in.fail(in.at(1), "the length unit must be positive");
    } else if (iequals(key.text, "angle")) {
      in.expect_count(2, "angle");
      const auto& v = in.at(1);
      if (iequals(v.text, "deg") || iequals(v.text, "degrees")) s.degrees = true;
      else if (iequals(v.text, "rad") || iequals(v.text, "radians")) s.degrees = false;
      else in.fail(v, "angle unit must be deg or rad, found '" + std::string(v.text) + "'");
    } else {
      in.fail(key, "unknown unit '" + std::string(key.text) + "' (expected mass, length or angle)");
    }
  }
}

void parse_root(LineReader& in, AsfSkeleton& s) {
  s.root_line = in.line();
  while (in.next()) {
    if (is_section(in)) { in.push_back(); return; }
    const auto& key = in.at(0);
    if (iequals(key.text, "order")) {
      unsigned seen = 0;
      for (size_t i = 1; i < in.size(); ++i) {
        auto d = dof_of(in.at(i).text);
        if (!d || *d == AsfDof::L) in.fail(in.at(i), "unknown root channel '" + std::string(in.at(i).text) + "' (expected TX TY TZ RX RY RZ)");
        if (seen & (1u << static_cast<int>(*d))) in.fail(in.at(i), "root channel " + std::string(in.at(i).text) + " repeated");
        seen |= 1u << static_cast<int>(*d);
        s.root_order.push_back(*d);
      }
    } else if (iequals(key.text, "axis")) {
      in.expect_count(2, "axis");
      s.root_axis = axis_order(in, in.at(1));
    } else if (iequals(key.text, "position")) {
      in.expect_count(4, "position");
      s.root_position = three(in, 1, "a root position");
    } else if (iequals(key.text, "orientation")) {
      in.expect_count(4, "orientation");
      s.root_orientation = three(in, 1, "a root orientation angle");
    } else {
      in.fail(key, "unknown root field '" + std::string(key.text) + "' (expected order, axis, position or orientation)");
    }
  }
}

void finish_bone(const LineReader& in, AsfBone& b, int end_line, bool have_name, bool have_dir, bool have_len) {
  if (!have_name) in.fail_at_line(b.line, "bone without a name");
  if (!have_dir) in.fail_at_line(b.line, "bone '" + b.name + "' has no direction");
  if (!have_len) in.fail_at_line(b.line, "bone '" + b.name + "' has no length");
  const double n = std::sqrt(b.direction[0] * b.direction[0] + b.direction[1] * b.direction[1] + b.direction[2] * b.direction[2]);
  if (n == 0) {
    if (b.length != 0) in.fail_at_line(b.line, "bone '" + b.name + "' has a zero direction but a length");
  } else {
    // Exporters write 6 digits; a direction far from unit length is a broken file, not rounding.
    if (std::abs(n - 1) > 1e-3) in.fail_at_line(b.line, "bone '" + b.name + "' direction is not a unit vector (length " + std::to_string(n) + ")");
    for (auto& c : b.direction) c /= n;
  }
  (void)end_line;
}

void parse_bone(LineReader& in, AsfSkeleton& s, std::unordered_map<std::string, int>& by_name) {
  AsfBone b;
  b.line = in.line();
  bool have_name = false, have_dir = false, have_len = false, have_dof = false;
  while (in.next()) {
    const auto& key = in.at(0);
    if (iequals(key.text, "end")) {
      finish_bone(in, b, in.line(), have_name, have_dir, have_len);
      if (s.bones.size() >= kMaxBvhJoints) in.fail_at_line(b.line, "more than " + std::to_string(kMaxBvhJoints) + " bones (the limit, docs/reliability.md)");
      by_name.emplace(b.name, static_cast<int>(s.bones.size()));
      s.bones.push_back(std::move(b));
      return;
    }
    if (is_section(in) || iequals(key.text, "begin"))
      in.fail_at_line(b.line, "bone block opened here has no 'end'");
    if (iequals(key.text, "id")) {
      in.expect_count(2, "id");
      const double id = in.number(1, "a bone id");
      if (!(std::abs(id) <= 1e9) || id != std::floor(id)) in.fail(in.at(1), "a bone id must be a whole number");
      b.id = static_cast<int>(id);
    } else if (iequals(key.text, "name")) {
      in.expect_count(2, "name");
      b.name = std::string(in.at(1).text);
      if (!valid_utf8(b.name)) in.fail(in.at(1), "bone name is not valid UTF-8 (glTF and JSON names must be)");
      if (iequals(b.name, "root")) in.fail(in.at(1), "a bone may not be called 'root' (the AMC root line)");
      if (by_name.count(b.name)) in.fail(in.at(1), "bone '" + b.name + "' defined twice");
      have_name = true;
    } else if (iequals(key.text, "direction")) {
      in.expect_count(4, "direction");
      b.direction = three(in, 1, "a direction component");
      have_dir = true;
    } else if (iequals(key.text, "length")) {
      in.expect_count(2, "length");
      b.length = in.number(1, "a bone length");
      if (b.length < 0) in.fail(in.at(1), "bone length is negative");
      have_len = true;
    } else if (iequals(key.text, "axis")) {
      in.expect_count(5, "axis");
      b.axis = three(in, 1, "an axis angle");
      b.axis_order = axis_order(in, in.at(4));
    } else if (iequals(key.text, "dof")) {
      if (have_dof) in.fail(key, "second dof line in bone '" + b.name + "'");
      have_dof = true;
      unsigned seen = 0;
      for (size_t i = 1; i < in.size(); ++i) {
        auto d = dof_of(in.at(i).text);
        if (!d) in.fail(in.at(i), "unknown dof '" + std::string(in.at(i).text) + "' (expected rx ry rz tx ty tz l)");
        if (*d == AsfDof::L) in.fail(in.at(i), "dof l (bone stretch) is not supported");
        if (is_translation(*d)) in.fail(in.at(i), "translation dofs below the root are not supported");
        if (seen & (1u << static_cast<int>(*d))) in.fail(in.at(i), "dof " + std::string(in.at(i).text) + " repeated");
        seen |= 1u << static_cast<int>(*d);
        b.dofs.push_back(*d);
      }
    } else if (iequals(key.text, "limits") || key.text[0] == '(' || iequals(key.text, "bodymass") ||
               iequals(key.text, "cofmass")) {
      // Joint limits and mass properties: nothing playback uses.
    } else {
      in.fail(key, "unknown bone field '" + std::string(key.text) + "'");
    }
  }
  in.fail_at_line(b.line, "unexpected end of file in the bone block opened here");
}

void parse_bonedata(LineReader& in, AsfSkeleton& s, std::unordered_map<std::string, int>& by_name) {
  while (in.next()) {
    if (is_section(in)) { in.push_back(); return; }
    if (!iequals(in.at(0).text, "begin")) in.fail(in.at(0), "expected 'begin' of a bone, found '" + std::string(in.at(0).text) + "'");
    in.expect_count(1, "begin");
    parse_bone(in, s, by_name);
  }
}

// `:hierarchy`: parent and children per line. Returns children lists (index -1 = root at the back).
void parse_hierarchy(LineReader& in, const AsfSkeleton& s, const std::unordered_map<std::string, int>& by_name,
                     std::vector<std::vector<int>>& children, std::vector<int>& lines) {
  const int n = static_cast<int>(s.bones.size());
  children.assign(n + 1, {});
  lines.assign(n, 0);
  std::vector<int> placed_line(n, 0);
  bool begun = false;
  while (in.next()) {
    const auto& key = in.at(0);
    if (!begun) {
      if (!iequals(key.text, "begin")) in.fail(key, "expected 'begin' of the hierarchy");
      begun = true;
      continue;
    }
    if (iequals(key.text, "end")) return;
    if (is_section(in)) in.fail(key, "the hierarchy has no 'end'");
    int parent = n;  // the root
    if (!iequals(key.text, "root")) {
      auto it = by_name.find(std::string(key.text));
      if (it == by_name.end()) in.fail(key, "unknown bone '" + std::string(key.text) + "' in the hierarchy");
      parent = it->second;
    }
    if (in.size() < 2) in.fail(key, "hierarchy line without children");
    for (size_t i = 1; i < in.size(); ++i) {
      auto it = by_name.find(std::string(in.at(i).text));
      if (it == by_name.end()) in.fail(in.at(i), "unknown bone '" + std::string(in.at(i).text) + "' in the hierarchy");
      if (placed_line[it->second])
        in.fail(in.at(i), "bone '" + std::string(in.at(i).text) + "' placed twice (first at line " + std::to_string(placed_line[it->second]) + ")");
      placed_line[it->second] = in.line();
      children[parent].push_back(it->second);
    }
  }
  in.fail_line(begun ? "unexpected end of file in the hierarchy" : "unexpected end of file: expected the hierarchy's 'begin'");
}

AsfSkeleton parse_asf_text(std::string_view text, const std::string& path) {
  LineReader in(text, path);
  AsfSkeleton s;
  s.path = path;
  std::unordered_map<std::string, int> by_name;
  bool have_root = false, have_bones = false, have_hierarchy = false;
  std::vector<std::vector<int>> children;
  std::vector<int> lines;
  while (in.next_or_held()) {
    const auto& key = in.at(0);
    if (!is_section(in)) in.fail(key, "expected a section (':units', ':root', ':bonedata', ...), found '" + std::string(key.text) + "'");
    if (iequals(key.text, ":version") || iequals(key.text, ":name")) {
      if (iequals(key.text, ":name") && in.size() > 1) s.name = std::string(in.at(1).text);
    } else if (iequals(key.text, ":units")) {
      parse_units(in, s);
    } else if (iequals(key.text, ":documentation")) {
      while (in.next())
        if (is_section(in)) { in.push_back(); break; }
    } else if (iequals(key.text, ":root")) {
      if (have_root) in.fail(key, "second :root section");
      have_root = true;
      parse_root(in, s);
    } else if (iequals(key.text, ":bonedata")) {
      // The hierarchy names bones: they must all be defined before it.
      if (have_hierarchy) in.fail(key, ":bonedata after :hierarchy (bones must be defined before the hierarchy places them)");
      have_bones = true;
      parse_bonedata(in, s, by_name);
    } else if (iequals(key.text, ":hierarchy")) {
      if (have_hierarchy) in.fail(key, "second :hierarchy section");
      have_hierarchy = true;
      parse_hierarchy(in, s, by_name, children, lines);
    } else {
      in.fail(key, "unknown section '" + std::string(key.text) + "'");
    }
  }
  const int last = std::max(1, in.line());
  if (!have_root) in.fail_at_line(last, "no :root section");
  if (!have_bones) in.fail_at_line(last, "no :bonedata section");
  if (!have_hierarchy && !s.bones.empty()) in.fail_at_line(last, "no :hierarchy section: the bones are not connected");

  // Reorder depth first from the root, so that parents precede children.
  const int n = static_cast<int>(s.bones.size());
  std::vector<int> order;
  std::vector<int> parent_of(n, -1);
  std::vector<int> stack(children.empty() ? std::vector<int>{} : std::vector<int>(children[n].rbegin(), children[n].rend()));
  while (!stack.empty()) {
    int b = stack.back();
    stack.pop_back();
    order.push_back(b);
    for (auto it = children[b].rbegin(); it != children[b].rend(); ++it) {
      parent_of[*it] = b;
      stack.push_back(*it);
    }
  }
  if (static_cast<int>(order.size()) != n) {
    std::vector<char> seen(n, 0);
    for (int b : order) seen[b] = 1;
    for (int b = 0; b < n; ++b)
      if (!seen[b])
        in.fail_at_line(s.bones[b].line, "bone '" + s.bones[b].name + "' is not reached from the root in the hierarchy");
  }
  std::vector<int> new_index(n);
  for (int i = 0; i < n; ++i) new_index[order[i]] = i;
  std::vector<AsfBone> bones(n);
  for (int i = 0; i < n; ++i) {
    bones[i] = std::move(s.bones[order[i]]);
    bones[i].parent = parent_of[order[i]] < 0 ? -1 : new_index[parent_of[order[i]]];
  }
  s.bones = std::move(bones);
  return s;
}

AmcMotion parse_amc_text(std::string_view text, const std::string& path, const AsfSkeleton& s) {
  LineReader in(text, path);
  AmcMotion m;
  m.path = path;
  m.degrees = s.degrees;
  const int nb = static_cast<int>(s.bones.size());
  std::unordered_map<std::string_view, int> by_name;  // -1: root
  std::vector<int> first_value(nb + 1, 0);           // [nb]: root
  int c = static_cast<int>(s.root_order.size());
  for (int b = 0; b < nb; ++b) {
    by_name.emplace(s.bones[b].name, b);
    first_value[b] = c;
    c += static_cast<int>(s.bones[b].dofs.size());
  }
  m.channel_count = c;
  m.values.reserve(std::min<size_t>(text.size() / 8, size_t{1} << 28));
  // Each frame must give these once: the root (if it has values) and every bone with dofs.
  int expected_lines = s.root_order.empty() ? 0 : 1;
  for (const auto& b : s.bones) expected_lines += b.dofs.empty() ? 0 : 1;
  std::vector<int> given(nb + 1, 0);
  int frame_line = 0, lines_in_frame = 0, number = 0, guess = 0;
  auto close_frame = [&] {
    if (m.frame_count == 0 || lines_in_frame == expected_lines) return;
    if (!s.root_order.empty() && given[nb] != m.frame_count) in.fail_at_line(frame_line, "frame " + std::to_string(number) + " does not give the root");
    for (int b = 0; b < nb; ++b)
      if (!s.bones[b].dofs.empty() && given[b] != m.frame_count)
        in.fail_at_line(frame_line, "frame " + std::to_string(number) + " does not give bone '" + s.bones[b].name + "'");
  };
  while (in.next()) {
    const auto& key = in.at(0);
    if (key.text[0] == ':') {
      if (m.frame_count > 0) in.fail(key, "header line '" + std::string(key.text) + "' after the first frame");
      if (iequals(key.text, ":DEGREES")) m.degrees = true;
      else if (iequals(key.text, ":RADIANS")) m.degrees = false;
      else if (!iequals(key.text, ":FULLY-SPECIFIED")) in.fail(key, "unknown AMC header '" + std::string(key.text) + "'");
      continue;
    }
    const bool is_number = std::all_of(key.text.begin(), key.text.end(), [](char ch) { return ch >= '0' && ch <= '9'; });
    if (is_number && in.size() == 1) {
      close_frame();
      int f = 0;
      auto [ptr, ec] = std::from_chars(key.text.data(), key.text.data() + key.text.size(), f);
      if (ec != std::errc()) in.fail(key, "frame number out of range");
      if (f == std::numeric_limits<int>::max()) in.fail(key, "frame number out of range");
      if (m.frame_count == 0) {
        m.first_frame_number = f;
        m.first_frame_line = in.line();
      } else if (f != number + 1) {
        in.fail(key, "frame " + std::string(key.text) + " follows frame " + std::to_string(number) + ": frames must be numbered consecutively");
      }
      if (m.values.size() + static_cast<size_t>(m.channel_count) > m.values.max_size() / 2)
        in.fail(key, "too many frames");
      number = f;
      frame_line = in.line();
      lines_in_frame = 0;
      ++m.frame_count;
      m.values.resize(m.values.size() + static_cast<size_t>(m.channel_count), 0.0f);
      continue;
    }
    if (m.frame_count == 0) in.fail(key, "expected a frame number before '" + std::string(key.text) + "'");
    int b = nb;
    size_t count = s.root_order.size();
    if (key.text == "root" && s.root_order.empty())
      in.fail(key, "the root has no values in this skeleton (its :root has no order line)");
    if (key.text != "root") {
      // Lines usually follow the skeleton's order: the bone after the last one, else by name.
      if (guess < nb && s.bones[guess].name == key.text) {
        b = guess;
      } else {
        auto it = by_name.find(key.text);
        if (it == by_name.end()) in.fail(key, "unknown bone '" + std::string(key.text) + "' (not in " + s.path + ")");
        b = it->second;
      }
      for (guess = b + 1; guess < nb && s.bones[guess].dofs.empty();) ++guess;
      count = s.bones[b].dofs.size();
      if (count == 0) in.fail(key, "bone '" + std::string(key.text) + "' has no dofs in the skeleton but values here");
    }
    if (given[b] == m.frame_count) in.fail(key, "'" + std::string(key.text) + "' given twice in frame " + std::to_string(number));
    given[b] = m.frame_count;
    if (in.size() != count + 1)
      in.fail(in.size() > count + 1 ? in.at(count + 1) : key,
              "'" + std::string(key.text) + "' has " + std::to_string(count) + " dofs, found " + std::to_string(in.size() - 1) + " values");
    float* out = m.values.data() + static_cast<size_t>(m.frame_count - 1) * m.channel_count + first_value[b];
    for (size_t i = 0; i < count; ++i) out[i] = static_cast<float>(in.number(i + 1, "a value"));
    // A float overflow turns a finite huge double into infinity.
    for (size_t i = 0; i < count; ++i)
      if (!std::isfinite(out[i])) in.fail(in.at(i + 1), "value out of range");
    ++lines_in_frame;
  }
  close_frame();
  if (m.frame_count == 0) in.fail_at_line(std::max(1, in.line()), "the motion has no frames");
  return m;
}

glm::dquat euler(const std::array<double, 3>& angles, const AsfAxisOrder& order, bool degrees) {
  const double k = degrees ? 3.14159265358979323846 / 180.0 : 1.0;
  glm::dquat q(1, 0, 0, 0);
  for (int i = 0; i < 3; ++i) {  // order[0] is applied first: innermost
    glm::dvec3 axis(0.0);
    axis[order[i]] = 1;
    q = glm::angleAxis(angles[order[i]] * k, axis) * q;
  }
  return q;
}

// Angles (z, y, x) with R = Rz(z) * Ry(y) * Rx(x), stable through gimbal lock: z from the first
// column, then x from the rows left once z is undone.
std::array<double, 3> zyx_angles(const glm::dquat& q) {
  const glm::dmat3 m = glm::mat3_cast(q);
  auto R = [&](int row, int col) { return m[col][row]; };  // glm is column-major
  const double z = std::atan2(R(1, 0), R(0, 0));
  const double y = std::atan2(-R(2, 0), std::sqrt(R(0, 0) * R(0, 0) + R(1, 0) * R(1, 0)));
  const double sz = std::sin(z), cz = std::cos(z);
  const double x = std::atan2(sz * R(0, 2) - cz * R(1, 2), cz * R(1, 1) - sz * R(0, 1));
  return {z, y, x};
}

}  // namespace

Result<AsfSkeleton> parse_asf(std::string_view text, const std::string& path) {
  try {
    return parse_asf_text(text, path);
  } catch (Fail& f) {
    return std::move(f.error);
  }
}

Result<AmcMotion> parse_amc(std::string_view text, const std::string& path, const AsfSkeleton& skeleton) {
  try {
    return parse_amc_text(text, path, skeleton);
  } catch (Fail& f) {
    return std::move(f.error);
  }
}

Result<AsfSkeleton> read_asf(const std::string& path) {
  auto file = MappedFile::open(path);
  if (!file) return file.error();
  return parse_asf(file->bytes(), path);
}

Result<AmcMotion> read_amc(const std::string& path, const AsfSkeleton& skeleton) {
  auto file = MappedFile::open(path);
  if (!file) return file.error();
  return parse_amc(file->bytes(), path, skeleton);
}

Result<BvhFile> asf_amc_to_bvh(const AsfSkeleton& s, const AmcMotion& m, double frame_rate) {
  if (!(frame_rate > 0) || !std::isfinite(frame_rate) || 1 / frame_rate < kMinFrameTime || 1 / frame_rate > kMaxFrameTime)
    return Error::usage("frame rate must be between 0.1 and 100000 Hz");
  if (m.channel_count != s.channel_count() || m.values.size() != static_cast<size_t>(m.frame_count) * m.channel_count)
    return Error::input(m.path, 0, 0, "the motion was not read against this skeleton (" + s.path + ")");
  if (m.frame_count <= 0) return Error::input(m.path, 0, 0, "the motion has no frames");
  const int nb = static_cast<int>(s.bones.size());
  BvhFile out;
  out.path = s.path;
  out.frame_count = m.frame_count;
  out.frame_time = 1.0 / frame_rate;
  out.first_frame_line = m.first_frame_line;

  // Joints: the root, then a joint per bone at its start; a bone's vector offsets its children.
  // The root's preset orientation O and position offset all of its motion: W = O * M, p = position
  // + O * T (zero in every file BodyBuilder writes).
  const glm::dquat O = euler(s.root_orientation, s.root_axis, s.degrees);
  const bool root_turned = std::abs(O.w) < 1 - 1e-15;
  const bool root_rotates = root_turned || std::any_of(s.root_order.begin(), s.root_order.end(), [](AsfDof d) { return is_rotation(d); });
  const bool root_moves = std::any_of(s.root_order.begin(), s.root_order.end(), [](AsfDof d) { return is_translation(d); });
  BvhJoint root;
  root.name = "root";
  root.offset = s.root_position;
  root.line = s.root_line;
  if (root_moves)
    for (auto c : {BvhChannel::Xposition, BvhChannel::Yposition, BvhChannel::Zposition}) root.channels.push_back(c);
  if (root_rotates)
    for (auto c : {BvhChannel::Zrotation, BvhChannel::Yrotation, BvhChannel::Xrotation}) root.channels.push_back(c);
  out.joints.push_back(root);
  std::vector<char> has_child(nb, 0);
  for (int b = 0; b < nb; ++b) {
    const auto& bone = s.bones[b];
    BvhJoint j;
    j.name = bone.name;
    j.parent = bone.parent + 1;
    j.line = bone.line;
    if (bone.parent >= 0) {
      has_child[bone.parent] = 1;
      const auto& p = s.bones[bone.parent];
      for (int i = 0; i < 3; ++i) j.offset[i] = p.direction[i] * p.length;
    }
    if (std::any_of(bone.dofs.begin(), bone.dofs.end(), [](AsfDof d) { return is_rotation(d); }))
      for (auto c : {BvhChannel::Zrotation, BvhChannel::Yrotation, BvhChannel::Xrotation}) j.channels.push_back(c);
    out.joints.push_back(std::move(j));
  }
  for (int b = 0; b < nb; ++b)
    if (!has_child[b]) {
      BvhEndSite e;
      e.parent = b + 1;
      for (int i = 0; i < 3; ++i) e.offset[i] = s.bones[b].direction[i] * s.bones[b].length;
      e.line = s.bones[b].line;
      out.end_sites.push_back(e);
    }
  int c = 0;
  for (auto& j : out.joints) {
    j.first_channel = c;
    c += static_cast<int>(j.channels.size());
  }
  out.channel_count = c;

  // Per frame: each bone's rotation C * M * C^-1 in the skeleton's axes (M composed in its dof
  // line's order, C in its axis line's), the root's O * M (M in its order line's), as Z, Y, X degrees.
  struct Source {
    int first = 0;                       // first AMC value
    std::vector<AsfDof> dofs;
    AsfAxisOrder order{};                // M's order: the rotation dofs as listed, then the others
    glm::dquat C{1, 0, 0, 0}, C_inv{1, 0, 0, 0};
  };
  const auto motion_order = [](const std::vector<AsfDof>& dofs) {
    AsfAxisOrder o{};
    int n = 0;
    unsigned seen = 0;
    for (AsfDof d : dofs)
      if (is_rotation(d)) { o[n++] = static_cast<int>(d) % 3; seen |= 1u << (static_cast<int>(d) % 3); }
    for (int a = 0; a < 3; ++a)
      if (!(seen & (1u << a))) o[n++] = a;
    return o;
  };
  std::vector<Source> src(nb + 1);
  src[0].dofs = s.root_order;
  src[0].order = motion_order(s.root_order);
  src[0].C = O;  // W = O * M (C_inv stays the identity)
  int v = static_cast<int>(s.root_order.size());
  for (int b = 0; b < nb; ++b) {
    auto& x = src[b + 1];
    x.first = v;
    x.dofs = s.bones[b].dofs;
    x.order = motion_order(x.dofs);
    x.C = euler(s.bones[b].axis, s.bones[b].axis_order, s.degrees);
    x.C_inv = glm::conjugate(x.C);
    v += static_cast<int>(x.dofs.size());
  }
  out.motion.assign(static_cast<size_t>(out.frame_count) * out.channel_count, 0.0f);
  constexpr double kDeg = 180.0 / 3.14159265358979323846;
  const glm::dvec3 base(s.root_position[0], s.root_position[1], s.root_position[2]);
  // Frames are independent and fill disjoint rows: converted in chunks on every core, the same
  // numbers as in one pass.
  const auto convert_frame = [&](int f) {
    const float* in = m.frame(f);
    float* o = out.motion.data() + static_cast<size_t>(f) * out.channel_count;
    for (size_t j = 0; j < out.joints.size(); ++j) {
      const auto& x = src[j];
      const auto& joint = out.joints[j];
      std::array<double, 3> angles{0, 0, 0};
      glm::dvec3 t(0.0);
      for (size_t d = 0; d < x.dofs.size(); ++d) {
        const int axis = static_cast<int>(x.dofs[d]) % 3;
        if (is_rotation(x.dofs[d])) angles[axis] = in[x.first + d];
        else t[axis] = in[x.first + d];
      }
      int k = joint.first_channel;
      if (j == 0 && root_moves) {
        const glm::dvec3 p = base + O * t;
        for (int a = 0; a < 3; ++a) o[k++] = static_cast<float>(p[a]);
      }
      if (joint.channels.size() == static_cast<size_t>(k - joint.first_channel)) continue;  // no rotation channels
      const glm::dquat L = x.C * euler(angles, x.order, m.degrees) * x.C_inv;
      const auto zyx = zyx_angles(L);
      for (double a : zyx) o[k++] = static_cast<float>(a * kDeg);
    }
  };
  constexpr int kChunk = 256;
  parallel_for((m.frame_count + kChunk - 1) / kChunk, [&](int chunk) {
    const int end = std::min(m.frame_count, (chunk + 1) * kChunk);
    for (int f = chunk * kChunk; f < end; ++f) convert_frame(f);
  });
  return out;
}

}  // namespace ringside::pipeline
