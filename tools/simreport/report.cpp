#include "ringside/simreport/report.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <optional>
#include <sys/stat.h>

#include "ringside/simreport/realism.hpp"

#include "ringside/infra/file_io.hpp"

namespace ringside::simreport {

using nlohmann::json;
using namespace ringside::behaviour;

namespace {

constexpr const char* kOutcome[] = {"landedHead", "landedBody", "blocked", "missed", "evaded"};
constexpr const char* kMethod[] = {"ko", "decision", "draw", "tko"};

json adjustments_json(const std::array<float, kConditionCount>& a) {
  json j = json::object();
  for (int c = 0; c < kConditionCount; ++c) j[std::string(vocabulary::kConditions[c].name)] = round6(a[c]);
  return j;
}

json boxer_json(const BoxerStats& s, const std::array<float, kConditionCount>& adj, float energy, bool learn) {
  json punches = json::object();
  for (int p = 0; p < 4; ++p)
    punches[std::string(vocabulary::action_name(kPunches[p]))] = {{"thrown", s.thrown[p]}, {"landedHead", s.landed_head[p]}, {"landedBody", s.landed_body[p]},
                                          {"blocked", s.blocked[p]}, {"missed", s.missed[p]}, {"evaded", s.evaded[p]}};
  json intentions = json::object();
  for (int i = 0; i < kIntentionCount; ++i)
    intentions[std::string(vocabulary::kIntentions[i].name)] = s.time > 0 ? round6(s.intention_time[i] / s.time) : 0.0;
  json j = {{"punches", punches},
            {"hitsTaken", s.hits_taken},
            {"knockdowns", s.knockdowns},
            {"intentionShare", intentions},
            {"energy", {{"min", round6(s.energy_min)}, {"mean", s.time > 0 ? round6(s.energy_sum / s.time) : 0.0},
                        {"tiredSeconds", round6(s.tired_time)}, {"final", round6(energy)}}},
            {"apartShare", s.time > 0 ? round6(s.apart_time / s.time) : 0.0},
            {"decisions", s.decisions}};
  if (learn) j["adjustments"] = adjustments_json(adj);
  return j;
}

json motion_json(const sim::MotionStats& m) {
  return {{"contacts", m.contacts},
          {"contactSeconds", round6(m.contact_s)},
          {"slidingMetres", round6(m.sliding_m)},
          {"worstContactCm", round6(m.worst_contact_cm)},
          {"jitter", round6(m.jitter)},
          {"worstPop", round6(m.worst_pop)},
          {"meanPop", round6(m.mean_pop)},
          {"clipStarts", m.clip_starts}};
}

json zero_totals() {
  return {{"thrown", 0}, {"landedHead", 0}, {"landedBody", 0}, {"blocked", 0}, {"missed", 0}, {"evaded", 0}, {"hitsTaken", 0}, {"knockdowns", 0}};
}

// A corner's punches by outcome, hits taken and knockdowns added into `t`.
void add_totals(json& t, const json& corner) {
  for (const auto& [punch, v] : corner["punches"].items())
    for (const auto& [k, n] : v.items()) t[k] = t[k].get<long>() + n.get<long>();
  t["hitsTaken"] = t["hitsTaken"].get<long>() + corner["hitsTaken"].get<long>();
  t["knockdowns"] = t["knockdowns"].get<long>() + corner["knockdowns"].get<long>();
}

// Red's win rate among `decided` bouts with a 95% Wilson interval.
json win_rate(double red_wins, double decided) {
  const double z = 1.96, p = red_wins / decided, d = 1 + z * z / decided, c = (p + z * z / (2 * decided)) / d,
               h = z * std::sqrt(p * (1 - p) / decided + z * z / (4 * decided * decided)) / d;
  return {{"rate", round6(p)}, {"low95", round6(c - h)}, {"high95", round6(c + h)}};
}

}  // namespace

double round6(double v) { return std::round(v * 1e6) / 1e6; }

const char* corner_name(int corner) { return corner == 0 ? "red" : "blue"; }

json bout_json(int index, std::uint64_t seed, const sim::BoutResult& r, bool learn, bool motion) {
  json j = {{"index", index},
            {"seed", seed},
            {"winner", r.winner < 0 ? "draw" : corner_name(r.winner)},
            {"method", kMethod[static_cast<int>(r.method)]},
            {"seconds", round6(r.time)},
            {"rounds", r.rounds},
            {"points", {round6(r.points[0]), round6(r.points[1])}},
            {"red", boxer_json(r.stats[0], r.adjustments[0], r.final_energy[0], learn)},
            {"blue", boxer_json(r.stats[1], r.adjustments[1], r.final_energy[1], learn)}};
  if (motion) j["motion"] = {{"red", motion_json(r.motion[0])}, {"blue", motion_json(r.motion[1])}};
  return j;
}

json summarize(const json& bouts) {
  SummaryBuilder s(bouts.size());
  for (const auto& b : bouts) s.add(b);
  return s.result();
}

SummaryBuilder::SummaryBuilder(size_t bouts) : bouts_(bouts) {
  for (int c = 0; c < 2; ++c) totals_[c] = zero_totals(), share_[c] = json::object();
  wins_ = {{"red", 0}, {"blue", 0}, {"draw", 0}};
  methods_ = {{"ko", 0}, {"decision", 0}, {"draw", 0}, {"tko", 0}};
}

// Each corner's totals, mean intention shares and mean energy; wins and methods; with the first
// record's motion measures the motion quality over every boxer (foot sliding per contact and per
// second of contact, mean jitter, transition pops); tagged records, per performer over every corner
// he played (corners, wins, totals).
void SummaryBuilder::add(const json& b) {
  if (added_++ == 0) motion_ = b.contains("motion"), by_performer_ = b["red"].contains("performer");
  const double n = static_cast<double>(bouts_);
  for (int c = 0; c < 2; ++c) {
    const auto& r = b[corner_name(c)];
    add_totals(totals_[c], r);
    for (const auto& [k, v] : r["intentionShare"].items()) share_[c][k] = share_[c].value(k, 0.0) + v.get<double>() / n;
    energy_mean_[c] += r["energy"]["mean"].get<double>() / n;
  }
  wins_[b["winner"].get<std::string>()] = wins_[b["winner"].get<std::string>()].get<int>() + 1;
  methods_[b["method"].get<std::string>()] = methods_[b["method"].get<std::string>()].get<int>() + 1;
  if (motion_)
    for (const char* c : {"red", "blue"}) {
      const auto& m = b["motion"][c];
      contacts_ += m["contacts"].get<double>();
      seconds_ += m["contactSeconds"].get<double>();
      sliding_ += m["slidingMetres"].get<double>();
      worst_contact_ = std::max(worst_contact_, m["worstContactCm"].get<double>());
      jitter_ += m["jitter"].get<double>() / (2.0 * n);
      worst_pop_ = std::max(worst_pop_, m["worstPop"].get<double>());
      pop_sum_ += m["meanPop"].get<double>() * m["clipStarts"].get<double>();
      starts_ += m["clipStarts"].get<double>();
    }
  if (by_performer_)
    for (const char* c : {"red", "blue"}) {
      if (!b[c].contains("performer")) continue;
      const std::string id = b[c]["performer"].get<std::string>();
      if (!performers_.contains(id)) performers_[id] = {{"corners", 0}, {"wins", 0}, {"totals", zero_totals()}};
      auto& p = performers_[id];
      p["corners"] = p["corners"].get<long>() + 1;
      if (b["winner"].get<std::string>() == c) p["wins"] = p["wins"].get<long>() + 1;
      add_totals(p["totals"], b[c]);
    }
}

json SummaryBuilder::result() const {
  json s = {{"bouts", added_}, {"wins", wins_}, {"methods", methods_}};
  for (int c = 0; c < 2; ++c) {
    json share = share_[c];
    for (auto& [k, v] : share.items()) v = round6(v.get<double>());
    s[corner_name(c)] = {{"totals", totals_[c]}, {"intentionShare", share}, {"energyMean", round6(energy_mean_[c])}};
  }
  if (motion_)
    s["motion"] = {{"contacts", contacts_},
                   {"contactSeconds", round6(seconds_)},
                   {"slidingCmPerContact", round6(contacts_ > 0 ? sliding_ * 100 / contacts_ : 0)},
                   {"slidingCmPerSecond", round6(seconds_ > 0 ? sliding_ * 100 / seconds_ : 0)},
                   {"worstContactCm", round6(worst_contact_)},
                   {"jitter", round6(jitter_)},
                   {"worstPop", round6(worst_pop_)},
                   {"meanPop", round6(starts_ > 0 ? pop_sum_ / starts_ : 0)}};
  if (by_performer_) s["byPerformer"] = performers_;
  const double decided = s["wins"]["red"].get<int>() + s["wins"]["blue"].get<int>();
  if (decided > 0) s["redWinRate"] = win_rate(s["wins"]["red"].get<int>(), decided);
  return s;
}

namespace {
// `text` (a value dumped with two-space indent) as it reads nested `by` spaces deeper: strings
// never hold a raw newline (JSON escapes it), so every newline starts a line of the value.
std::string reindent(const std::string& text, int by) {
  std::string out;
  out.reserve(text.size() + text.size() / 8);
  const std::string pad(static_cast<size_t>(by), ' ');
  for (char ch : text) {
    out += ch;
    if (ch == '\n') out += pad;
  }
  return out;
}
std::string dump2(const json& j) { return j.dump(2, ' ', false, json::error_handler_t::replace); }
}  // namespace

std::string report_head(const json& config) { return "{\n  \"config\": " + reindent(dump2(config), 2) + ",\n  \"perBout\": ["; }
std::string report_record(const json& record, bool first) { return (first ? "\n    " : ",\n    ") + reindent(dump2(record), 4); }
std::string report_tail(const json& summary, bool any) {
  return std::string(any ? "\n  ]" : "]") + ",\n  \"summary\": " + reindent(dump2(summary), 2) + "\n}\n";
}

void tag_performers(json& record, const std::array<std::string, 2>& performers) {
  for (int c = 0; c < 2; ++c) record[corner_name(c)]["performer"] = performers[c];
}

json event_json(const sim::BoutEvent& e, int bout, const anim::AnimationSet& animation) {
  json j = {{"bout", bout}, {"t", round6(e.time)}, {"boxer", corner_name(e.boxer)}};
  switch (e.type) {
    case sim::BoutEvent::Type::Intention: j["intention"] = vocabulary::kIntentions[e.intention].name; break;
    case sim::BoutEvent::Type::Action: j["action"] = animation.clips[e.clip].action, j["clip"] = animation.clips[e.clip].name; break;
    case sim::BoutEvent::Type::Punch:
      j["punch"] = vocabulary::action_name(kPunches[e.punch]), j["outcome"] = kOutcome[static_cast<int>(e.outcome)];
      if (e.intention >= 0) j["intention"] = vocabulary::kIntentions[e.intention].name;
      if (e.damage > 0) j["damage"] = round6(e.damage);
      break;
    case sim::BoutEvent::Type::Knockdown: j["event"] = "knockdown"; break;
    case sim::BoutEvent::Type::GetUp: j["event"] = "getUp"; break;
    case sim::BoutEvent::Type::KO: j["event"] = "ko"; break;
    case sim::BoutEvent::Type::Round: j["event"] = "round", j["round"] = e.intention; break;
    case sim::BoutEvent::Type::Throw: j["event"] = "throw", j["punch"] = vocabulary::action_name(kPunches[e.punch]); break;
  }
  return j;
}

bool parse_shard(std::string_view text, int& k, int& n) {
  const char *p = text.data(), *end = p + text.size();
  auto [after_k, ek] = std::from_chars(p, end, k);
  if (ek != std::errc() || after_k == p || after_k == end || *after_k != '/') return false;
  auto [after_n, en] = std::from_chars(after_k + 1, end, n);
  return en == std::errc() && after_n == end && after_n != after_k + 1 && n >= 1 && n <= kMaxShards && k >= 1 && k <= n;
}

long shard_bouts(long bouts, int k, int n) { return bouts >= k ? (bouts - k) / n + 1 : 0; }

namespace {

constexpr size_t kMaxConfigBytes = 1 << 20, kMaxRecordBytes = 16 << 20;
constexpr int kMaxDepth = 64;
constexpr long kMaxCount = 1000000000;  // any one count of a record; sums over kMaxBouts stay far inside a long

// Reads a JSON file's top-level object one value at a time from a buffered stream, so that a shard
// of any size is checked and merged holding one record. Values are cut out by their brackets (strings
// and escapes followed) and then parsed, so a syntax error anywhere says FILE:line:col.
struct ScanPosition {
  long offset = 0;
  int line = 1, column = 1;
};
class JsonScanner {
 public:
  using Position = ScanPosition;
  explicit JsonScanner(std::string path) : path_(std::move(path)) {}
  ~JsonScanner() { close(); }
  JsonScanner(const JsonScanner&) = delete;
  JsonScanner& operator=(const JsonScanner&) = delete;

  Status open(Position at = {}) {
    struct stat st {};
    if (::stat(path_.c_str(), &st) != 0 || !S_ISREG(st.st_mode)) {
      auto text = pipeline::read_file(path_);  // its error says why (missing, a directory, a FIFO, ...)
      if (!text) return text.error();
    }
    f_ = std::fopen(path_.c_str(), "rb");
    if (!f_) return Error::io(path_, std::string("cannot read: ") + std::strerror(errno));
    if (at.offset > 0 && std::fseek(f_, at.offset, SEEK_SET) != 0) return Error::io(path_, "cannot read: cannot seek");
    line_ = at.line, column_ = at.column;
    return {};
  }
  void close() {
    if (f_) std::fclose(f_);
    f_ = nullptr;
  }
  Position position() const { return {std::ftell(f_), line_, column_}; }
  const std::string& path() const { return path_; }

  Error syntax(const std::string& what) const { return Error::input(path_, line_, column_, what); }

  void skip_space() {
    for (int c = peek(); c == ' ' || c == '\t' || c == '\n' || c == '\r'; c = peek()) get();
  }
  bool at_end() {
    skip_space();
    return peek() == EOF;
  }
  // The next non-space character is `c` (consumed), else a syntax error.
  Status expect(char c) {
    skip_space();
    if (peek() != c) return syntax(std::string("expected '") + c + "'" + (peek() == EOF ? " before the end of the file" : ""));
    get();
    return {};
  }
  // Whether the next non-space character is `c` (then consumed).
  bool consume(char c) {
    skip_space();
    if (peek() != c) return false;
    get();
    return true;
  }
  // ',' (more follows: true) or `close` (false).
  Result<bool> more(char close) {
    skip_space();
    const int c = peek();
    if (c == ',' || c == close) {
      get();
      return c == ',';
    }
    return syntax(std::string("expected ',' or '") + close + "'" + (c == EOF ? " before the end of the file" : ""));
  }
  // A key and its colon; its raw text between the quotes (keys of the report need no escapes).
  Result<std::string> key() {
    skip_space();
    if (peek() != '"') return syntax("expected a key in double quotes");
    std::string k;
    if (auto st = cut(&k, 256); !st) return st.error();
    if (auto st = expect(':'); !st) return st.error();
    return k.substr(1, k.size() - 2);
  }
  // The next value parsed (`limit` bytes at most).
  Result<nlohmann::json> value(size_t limit) {
    skip_space();
    const int line = line_, column = column_;
    std::string text;
    if (auto st = cut(&text, limit); !st) return st.error();
    try {
      return nlohmann::json::parse(text);
    } catch (const nlohmann::json::parse_error& e) {
      // e.byte: 1-based offset of the offending character within `text`.
      int l = line, c = column;
      for (size_t i = 0; i + 1 < e.byte && i < text.size(); ++i) text[i] == '\n' ? (++l, c = 1) : ++c;
      std::string what = e.what();
      if (auto at = what.find(": ", what.find("column")); at != std::string::npos) what = what.substr(at + 2);
      return Error::input(path_, l, c, "is not valid JSON: " + what);
    } catch (const nlohmann::json::exception& e) {  // a number beyond a double, say
      std::string what = e.what();
      if (auto at = what.find("] "); at != std::string::npos) what = what.substr(at + 2);
      return Error::input(path_, line, column, "is not valid JSON: " + printable(what.substr(0, 200)));
    }
  }
  // Skips the next value (the shard's own summary: not read).
  Status skip() {
    skip_space();
    return cut(nullptr, 0);
  }

 private:
  int peek() {
    const int c = std::getc(f_);
    if (c != EOF) std::ungetc(c, f_);
    return c;
  }
  int get() {
    const int c = std::getc(f_);
    if (c == '\n') ++line_, column_ = 1;
    else if (c != EOF) ++column_;
    return c;
  }
  // Copies one value's text into `out` (when given, at most `limit` bytes) by its brackets.
  Status cut(std::string* out, size_t limit) {
    std::string open;  // the brackets open now
    auto keep = [&](int c) -> Status {
      if (!out) return {};
      if (out->size() >= limit) return syntax("a value longer than " + std::to_string(limit) + " bytes, more than a report holds");
      *out += static_cast<char>(c);
      return {};
    };
    do {
      const int c = peek();
      if (c == EOF) return syntax(open.empty() ? "expected a value before the end of the file" : "the file ends inside a value");
      if (c == '"') {
        if (auto st = keep(get()); !st) return st;
        for (;;) {
          int s = get();
          if (s == EOF) return syntax("the file ends inside a string");
          if (auto st = keep(s); !st) return st;
          if (s == '"') break;
          if (s == '\\') {
            s = get();
            if (s == EOF) return syntax("the file ends inside a string");
            if (auto st = keep(s); !st) return st;
          }
        }
      } else if (c == '{' || c == '[') {
        if (open.size() >= kMaxDepth) return syntax("nested deeper than " + std::to_string(kMaxDepth) + " levels, more than a report holds");
        open += static_cast<char>(c);
        if (auto st = keep(get()); !st) return st;
      } else if (c == '}' || c == ']') {
        if (open.empty()) return syntax(std::string("expected a value, not '") + static_cast<char>(c) + "'");
        if ((c == '}') != (open.back() == '{')) return syntax(std::string("'") + static_cast<char>(c) + "' closes a '" + open.back() + "'");
        open.pop_back();
        if (auto st = keep(get()); !st) return st;
      } else if (!open.empty() || (c != ',' && c != ' ' && c != '\t' && c != '\n' && c != '\r')) {
        if (auto st = keep(get()); !st) return st;
        if (open.empty()) {  // a scalar: up to the next delimiter
          for (int d = peek(); d != EOF && !std::strchr(",]} \t\r\n", d); d = peek())
            if (auto st = keep(get()); !st) return st;
        }
      } else {
        return syntax("expected a value");
      }
    } while (!open.empty());
    return {};
  }

  std::string path_;
  std::FILE* f_ = nullptr;
  int line_ = 1, column_ = 1;
};

// ---- the fields a merge reads, each checked: "" when good, else what is wrong ----
std::string kind_of(const json& j) {
  return j.is_null() ? "null" : j.is_boolean() ? "a boolean" : j.is_number() ? "a number" : j.is_string() ? "a string" : j.is_array() ? "an array" : "an object";
}
std::string want_object(const json& j, const std::string& name) { return j.is_object() ? "" : name + " is " + kind_of(j) + ", not an object"; }
const json* member(const json& obj, const char* key) {
  auto it = obj.find(key);
  return it == obj.end() ? nullptr : &*it;
}
std::string count_field(const json& obj, const char* key, const std::string& name, long max = kMaxCount) {
  const json* v = member(obj, key);
  if (!v) return name + "." + key + " is missing";
  if (!v->is_number_integer()) return name + "." + key + " is " + kind_of(*v) + ", not a whole number";
  if (v->is_number_unsigned() ? v->get<std::uint64_t>() > static_cast<std::uint64_t>(max) : (v->get<std::int64_t>() < 0 || v->get<std::int64_t>() > max))
    return name + "." + key + " is " + v->dump() + ", outside 0 .. " + std::to_string(max);
  return "";
}
std::string number_field(const json& obj, const char* key, const std::string& name, double lo, double hi) {
  const json* v = member(obj, key);
  if (!v) return name + "." + key + " is missing";
  if (!v->is_number()) return name + "." + key + " is " + kind_of(*v) + ", not a number";
  const double d = v->get<double>();
  if (!(d >= lo && d <= hi)) {
    char range[64];
    std::snprintf(range, sizeof range, "%g .. %g", lo, hi);
    return name + "." + key + " is " + v->dump() + ", outside " + range;
  }
  return "";
}
std::string one_of(const json& obj, const char* key, const std::string& name, std::initializer_list<const char*> names) {
  const json* v = member(obj, key);
  if (!v) return name + "." + key + " is missing";
  if (v->is_string())
    for (const char* n : names)
      if (v->get_ref<const std::string&>() == n) return "";
  std::string all;
  for (const char* n : names) all += std::string(all.empty() ? "" : ", ") + n;
  return name + "." + key + " is " + v->dump() + ", not one of " + all;
}
// An object with exactly the keys `keys`, each checked by `each`.
template <class F>
std::string exact_object(const json& obj, const char* key, const std::string& name, const std::vector<std::string>& keys, F each) {
  const json* v = member(obj, key);
  if (!v) return name + "." + key + " is missing";
  const std::string here = name + "." + key;
  if (auto w = want_object(*v, here); !w.empty()) return w;
  for (const auto& k : keys)
    if (!v->contains(k)) return here + "." + k + " is missing";
  if (v->size() != keys.size())
    for (const auto& [k, x] : v->items())
      if (std::find(keys.begin(), keys.end(), k) == keys.end()) return here + " has \"" + k + "\", which `ringside sim` does not write";
  for (const auto& k : keys)
    if (auto w = each(*v, k, here); !w.empty()) return w;
  return "";
}
#define RINGSIDE_CHECK(expr) \
  if (std::string why_ = (expr); !why_.empty()) return why_

// What every shard of a merge must agree on, from the first shard (and its first record).
struct MergeContext {
  json config;  // less "shard"
  long bouts = 0;
  std::uint64_t seed = 0;
  bool learn = false, realism = false, performers = false;
  int n = 0;                 // shards
  int records = -1;          // the first record's form: -1 none seen yet; else bit 0 motion, bit 1 realismData
};

std::string check_config(const json& c, int& k, int& n) {
  RINGSIDE_CHECK(want_object(c, "config"));
  RINGSIDE_CHECK(count_field(c, "bouts", "config", kMaxBouts));
  if (c["bouts"].get<long>() < 1) return "config.bouts is 0: a run has a bout at least";
  RINGSIDE_CHECK(count_field(c, "rounds", "config", kMaxRounds));
  if (!c.contains("seed") || !c["seed"].is_number_integer() || (c["seed"].is_number_integer() && !c["seed"].is_number_unsigned() && c["seed"].get<std::int64_t>() < 0))
    return "config.seed is " + (c.contains("seed") ? c["seed"].dump() : std::string("missing")) + ", not a seed (a whole number from 0)";
  for (const char* b : {"learn", "recoverPunishment", "footLocking"})
    if (!c.contains(b) || !c[b].is_boolean()) return std::string("config.") + b + " is " + (c.contains(b) ? kind_of(c[b]) : "missing") + ", not true or false";
  if (c.contains("realism") && !c["realism"].is_boolean()) return "config.realism is " + kind_of(c["realism"]) + ", not true or false";
  for (const char* s : {"assets", "red", "blue"})
    if (!c.contains(s) || !c[s].is_string()) return std::string("config.") + s + " is " + (c.contains(s) ? kind_of(c[s]) : "missing") + ", not a string";
  if (c.contains("performers")) {
    RINGSIDE_CHECK(want_object(c["performers"], "config.performers"));
    for (const char* s : {"red", "blue"})
      if (!c["performers"].contains(s) || !c["performers"][s].is_string()) return std::string("config.performers.") + s + " is not a performer's id";
  }
  k = n = 1;
  if (c.contains("shard") && (!c["shard"].is_string() || !parse_shard(c["shard"].get_ref<const std::string&>(), k, n)))
    return "config.shard is " + c["shard"].dump() + ", not K/N with 1 <= K <= N";
  return "";
}

std::string check_corner(const json& b, const char* c, const MergeContext& ctx, const std::string& where) {
  const std::string name = where + "." + c;
  const json* r = member(b, c);
  if (!r) return name + " is missing";
  RINGSIDE_CHECK(want_object(*r, name));
  static const std::vector<std::string> punches = [] {
    std::vector<std::string> v;
    for (auto p : kPunches) v.emplace_back(vocabulary::action_name(p));
    return v;
  }();
  static const std::vector<std::string> outcomes = {"thrown", "landedHead", "landedBody", "blocked", "missed", "evaded"};
  static const std::vector<std::string> intentions = [] {
    std::vector<std::string> v;
    for (const auto& i : vocabulary::kIntentions) v.emplace_back(i.name);
    return v;
  }();
  RINGSIDE_CHECK(exact_object(*r, "punches", name, punches, [&](const json& p, const std::string& k, const std::string& here) {
    return exact_object(p, k.c_str(), here, outcomes,
                        [](const json& o, const std::string& x, const std::string& h) { return count_field(o, x.c_str(), h); });
  }));
  RINGSIDE_CHECK(count_field(*r, "hitsTaken", name));
  RINGSIDE_CHECK(count_field(*r, "knockdowns", name));
  RINGSIDE_CHECK(count_field(*r, "decisions", name));
  RINGSIDE_CHECK(number_field(*r, "apartShare", name, 0, 1));
  RINGSIDE_CHECK(exact_object(*r, "intentionShare", name, intentions,
                              [](const json& o, const std::string& x, const std::string& h) { return number_field(o, x.c_str(), h, 0, 1); }));
  RINGSIDE_CHECK(exact_object(*r, "energy", name, {"min", "mean", "tiredSeconds", "final"},
                              [](const json& o, const std::string& x, const std::string& h) { return number_field(o, x.c_str(), h, -1e9, 1e9); }));
  if (ctx.learn != r->contains("adjustments"))
    return name + (ctx.learn ? " has no adjustments, though config.learn is true" : " has adjustments, though config.learn is false");
  if (ctx.learn) RINGSIDE_CHECK(want_object((*r)["adjustments"], name + ".adjustments"));
  if (ctx.performers != r->contains("performer"))
    return name + (ctx.performers ? ".performer is missing, though config.performers names them" : ".performer is there, though config has no performers");
  if (ctx.performers && (*r)["performer"] != ctx.config["performers"][c])
    return name + ".performer is " + (*r)["performer"].dump() + ", not config.performers." + c + " " + ctx.config["performers"][c].dump();
  const size_t known = 7 + (ctx.learn ? 1 : 0) + (ctx.performers ? 1 : 0);
  if (r->size() != known) return name + " has a key that `ringside sim` does not write";
  return "";
}

// One record of bout `index`: every field the summary reads or the merge writes.
std::string check_record(const json& b, long index, MergeContext& ctx) {
  const std::string where = "bout " + std::to_string(index);
  RINGSIDE_CHECK(want_object(b, where));
  if (!b.contains("index") || b["index"] != index)
    return where + ": perBout holds " + (b.contains("index") ? b["index"].dump() : std::string("a record without an index")) +
           " where bout " + std::to_string(index) + " belongs (bout i is in shard i mod N, in order)";
  if (!b.contains("seed") || !b["seed"].is_number_unsigned() || b["seed"].get<std::uint64_t>() != ctx.seed + static_cast<std::uint64_t>(index))
    return where + ".seed is " + (b.contains("seed") ? b["seed"].dump() : std::string("missing")) + ", not config.seed + " + std::to_string(index);
  RINGSIDE_CHECK(one_of(b, "winner", where, {"red", "blue", "draw"}));
  RINGSIDE_CHECK(one_of(b, "method", where, {"ko", "decision", "draw", "tko"}));
  RINGSIDE_CHECK(number_field(b, "seconds", where, 0, 1e7));
  RINGSIDE_CHECK(count_field(b, "rounds", where, kMaxRounds));
  if (!b.contains("points") || !b["points"].is_array() || b["points"].size() != 2 || !b["points"][0].is_number() || !b["points"][1].is_number())
    return where + ".points is not two numbers";
  for (const char* c : {"red", "blue"}) RINGSIDE_CHECK(check_corner(b, c, ctx, where));
  const int form = (b.contains("motion") ? 1 : 0) | (b.contains("realismData") ? 2 : 0);
  if (ctx.records < 0) ctx.records = form;
  if ((form & 1) != (ctx.records & 1))
    return where + (form & 1 ? " has motion measures and the first bout has none" : " has no motion measures and the first bout has them") +
           ": shards run with and without --motion";
  if ((form & 2) != (ctx.records & 2)) return where + (form & 2 ? " has realismData and the first bout has none" : " has no realismData and the first bout has it");
  if (form & 1) {
    const json& m = b["motion"];
    RINGSIDE_CHECK(want_object(m, where + ".motion"));
    if (m.size() != 2) return where + ".motion is not {red, blue}";
    for (const char* c : {"red", "blue"})
      RINGSIDE_CHECK(exact_object(m, c, where + ".motion",
                                  {"contacts", "contactSeconds", "slidingMetres", "worstContactCm", "jitter", "worstPop", "meanPop", "clipStarts"},
                                  [](const json& o, const std::string& x, const std::string& h) { return number_field(o, x.c_str(), h, 0, 1e12); }));
  }
  if (ctx.realism != b.contains("realism"))
    return where + (ctx.realism ? " has no realism measures, though config.realism is true" : " has realism measures, though config.realism is not set");
  if (ctx.realism) RINGSIDE_CHECK(want_object(b["realism"], where + ".realism"));
  if (form & 2) {
    if (!ctx.realism) return where + " has realismData, though config.realism is not set";
    sim::RealismData data;
    RINGSIDE_CHECK(parse_realism_data(b["realismData"], data, where + ".realismData"));
  }
  const size_t known = 9 + (form & 1) + (form >> 1) + (ctx.realism ? 1 : 0);
  if (b.size() != known) return where + " has a key that `ringside sim` does not write";
  return "";
}

// What the first pass learned of one shard: which it is, and where its records start.
struct ShardFile {
  std::string path;
  int k = 1;
  JsonScanner::Position records;
};

// The first pass over one shard: its form and every record checked, nothing kept but the config.
Status check_shard(const std::string& path, MergeContext& ctx, const std::string& first, ShardFile& shard) {
  JsonScanner in(path);
  if (auto st = in.open(); !st) return st;
  auto bad = [&](const std::string& why) { return Error::input(path, 0, 0, why); };
  if (in.at_end()) return bad("is empty, not the --json output of `ringside sim`");
  if (auto st = in.expect('{'); !st) return st;
  auto key = in.key();
  if (!key) return key.error();
  if (key.value() != "config") return bad("is not the --json output of `ringside sim`: it starts with \"" + printable(key.value()) + "\", not \"config\"");
  auto config = in.value(kMaxConfigBytes);
  if (!config) return config.error();
  int k = 1, n = 1;
  if (auto why = check_config(config.value(), k, n); !why.empty()) return bad(why);
  json c = config.value();
  c.erase("shard");
  if (first.empty()) {
    ctx.config = c, ctx.bouts = c["bouts"].get<long>(), ctx.seed = c["seed"].get<std::uint64_t>(), ctx.n = n;
    ctx.learn = c["learn"].get<bool>(), ctx.realism = c.value("realism", false), ctx.performers = c.contains("performers");
  } else if (c != ctx.config) {
    for (const auto& [key_name, v] : c.items())
      if (!ctx.config.contains(key_name) || ctx.config[key_name] != v)
        return bad("was run with other settings than " + first + ": config." + key_name + " is " + v.dump().substr(0, 80) + " here, " +
                   (ctx.config.contains(key_name) ? ctx.config[key_name].dump().substr(0, 80) : std::string("absent")) + " there");
    return bad("was run with other settings than " + first + ": its config lacks a setting that one has");
  } else if (n != ctx.n) {
    return bad("is shard " + std::to_string(k) + "/" + std::to_string(n) + ", but " + first + " is one of " + std::to_string(ctx.n) + " shards");
  }
  shard.path = path, shard.k = k;
  auto more = in.more('}');
  if (!more) return more.error();
  if (!more.value()) return bad("has no perBout: not the --json output of `ringside sim`");
  if (auto key2 = in.key(); !key2) return key2.error();
  else if (key2.value() != "perBout") return bad("has \"" + printable(key2.value()) + "\" after its config, not \"perBout\"");
  if (auto st = in.expect('['); !st) return st;
  shard.records = in.position();
  const long expected = shard_bouts(ctx.bouts, k, n);
  long count = 0;
  if (!in.consume(']'))
    for (long index = k - 1;; index += n) {
      if (count >= expected)
        return bad("holds more than the " + std::to_string(expected) + " bouts of shard " + std::to_string(k) + "/" + std::to_string(n) + " of " +
                   std::to_string(ctx.bouts));
      auto record = in.value(kMaxRecordBytes);
      if (!record) return record.error();
      if (auto why = check_record(record.value(), index, ctx); !why.empty()) return bad(why);
      ++count;
      auto next = in.more(']');
      if (!next) return next.error();
      if (!next.value()) break;
    }
  if (count != expected)
    return bad("holds " + std::to_string(count) + " bouts; shard " + std::to_string(k) + "/" + std::to_string(n) + " of " + std::to_string(ctx.bouts) +
               " holds " + std::to_string(expected));
  more = in.more('}');
  if (!more) return more.error();
  if (more.value()) {
    auto key3 = in.key();
    if (!key3) return key3.error();
    if (key3.value() != "summary") return bad("has \"" + printable(key3.value()) + "\" after perBout, not \"summary\"");
    if (auto st = in.skip(); !st) return st;
    if (auto st = in.expect('}'); !st) return st;
  }
  if (!in.at_end()) return in.syntax("more follows the report's end");
  return {};
}

}  // namespace

Result<long> merge_shards_streamed(const std::vector<std::string>& paths, const std::function<Status(std::string_view)>& write) {
  if (paths.empty()) return Error::usage("no shard files to merge");
  MergeContext ctx;
  std::vector<ShardFile> shards;
  for (const auto& path : paths) {
    ShardFile s;
    if (auto st = check_shard(path, ctx, shards.empty() ? "" : shards.front().path, s); !st) return st.error();
    for (const auto& o : shards)
      if (o.k == s.k) return Error::input(path, 0, 0, "is shard " + std::to_string(s.k) + "/" + std::to_string(ctx.n) + " again (so is " + o.path + ")");
    shards.push_back(std::move(s));
  }
  if (static_cast<int>(shards.size()) != ctx.n) {
    std::string missing;
    for (int k = 1; k <= ctx.n && missing.size() < 60; ++k)
      if (std::none_of(shards.begin(), shards.end(), [&](const ShardFile& s) { return s.k == k; }))
        missing += (missing.empty() ? "" : ", ") + std::to_string(k) + "/" + std::to_string(ctx.n);
    return Error::input(paths.front(), 0, 0, "is one of " + std::to_string(ctx.n) + " shards, and " + std::to_string(shards.size()) +
                                                 " are given: shard " + missing + " is missing");
  }
  std::sort(shards.begin(), shards.end(), [](const ShardFile& a, const ShardFile& b) { return a.k < b.k; });
  // The second pass: bout i from shard i mod N, each shard read on from where its last record ended.
  if (auto st = write(report_head(ctx.config)); !st) return st.error();
  SummaryBuilder summary(static_cast<size_t>(ctx.bouts));
  std::optional<sim::RealismData> realism;
  ctx.records = -1;
  for (long i = 0; i < ctx.bouts; ++i) {
    ShardFile& s = shards[static_cast<size_t>(i % ctx.n)];
    JsonScanner in(s.path);
    if (auto st = in.open(s.records); !st) return st.error();
    auto record = in.value(kMaxRecordBytes);
    if (!record) return record.error();
    json& b = record.value();
    if (auto why = check_record(b, i, ctx); !why.empty()) return Error::input(s.path, 0, 0, why + " (the file changed while it was merged)");
    if (auto next = in.more(']'); !next) return next.error();
    s.records = in.position();
    if (b.contains("realismData")) {
      sim::RealismData data;
      (void)parse_realism_data(b["realismData"], data, "");
      if (realism) realism->merge(data);
      else realism = std::move(data);
      b.erase("realismData");
    }
    summary.add(b);
    if (auto st = write(report_record(b, i == 0)); !st) return st.error();
  }
  json s = summary.result();
  if (realism) s["realism"] = realism_json(sim::realism_report(*realism));
  if (auto st = write(report_tail(s, ctx.bouts > 0)); !st) return st.error();
  return ctx.bouts;
}

Result<json> merge_shards(const std::vector<std::string>& paths) {
  std::string text;
  auto n = merge_shards_streamed(paths, [&](std::string_view piece) -> Status {
    text += piece;
    return {};
  });
  if (!n) return n.error();
  return json::parse(text);
}

std::string report_text(const json& report) { return report.dump(2, ' ', false, json::error_handler_t::replace) + "\n"; }

}  // namespace ringside::simreport
