#include "ringside/mocap/take_files.hpp"

#include <chrono>
#include <optional>
#include <thread>

#include "ringside/infra/file_io.hpp"
#include "ringside/mocap/asf_amc.hpp"
#include "ringside/mocap/bvh.hpp"

namespace ringside::pipeline {

const char* to_string(MocapFormat f) {
  switch (f) {
    case MocapFormat::Bvh: return "bvh";
    case MocapFormat::Asf: return "asf";
    case MocapFormat::Amc: return "amc";
    case MocapFormat::Unknown: break;
  }
  return "unknown";
}

namespace {

bool istarts(std::string_view s, std::string_view prefix) {
  if (s.size() < prefix.size()) return false;
  for (size_t i = 0; i < prefix.size(); ++i) {
    char a = s[i], b = prefix[i];
    if (a >= 'a' && a <= 'z') a = static_cast<char>(a - 'a' + 'A');
    if (b >= 'a' && b <= 'z') b = static_cast<char>(b - 'a' + 'A');
    if (a != b) return false;
  }
  return true;
}

}  // namespace

MocapFormat detect_mocap_format(std::string_view text) {
  if (text.size() >= 3 && text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
  // The first 64 KiB decide: a header longer than that is not one of these formats.
  size_t pos = 0;
  const size_t limit = std::min<size_t>(text.size(), 64 << 10);
  while (pos < limit) {
    size_t end = text.find_first_of("\r\n", pos);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(pos, end - pos);
    pos = end + 1;
    size_t b = line.find_first_not_of(" \t\f\v");
    if (b == std::string_view::npos) continue;
    line.remove_prefix(b);
    if (line[0] == '#') continue;
    if (istarts(line, "HIERARCHY")) return MocapFormat::Bvh;
    for (const char* s : {":version", ":name", ":units", ":documentation", ":root", ":bonedata", ":hierarchy"})
      if (istarts(line, s)) return MocapFormat::Asf;
    for (const char* s : {":fully-specified", ":degrees", ":radians"})
      if (istarts(line, s)) return MocapFormat::Amc;
    size_t e = line.find_last_not_of(" \t\f\v");
    std::string_view word = line.substr(0, e + 1);
    if (!word.empty() && word.find_first_not_of("0123456789") == std::string_view::npos) return MocapFormat::Amc;
    return MocapFormat::Unknown;
  }
  return MocapFormat::Unknown;
}

namespace {

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point& t0) {
  const auto t = Clock::now();
  const double ms = std::chrono::duration<double, std::milli>(t - t0).count();
  t0 = t;
  return ms;
}

// Hashes files on a second thread while the caller parses (both take about as long).
class BackgroundHash {
 public:
  BackgroundHash(bool on, std::vector<std::string_view> texts) : out_(texts.size()) {
    if (on) worker_ = std::thread([this, texts] {
      for (size_t i = 0; i < texts.size(); ++i) out_[i] = sha256_hex(texts[i]);
    });
  }
  ~BackgroundHash() { join(); }
  void join() {
    if (worker_.joinable()) worker_.join();
  }
  const std::string& operator[](size_t i) {
    join();
    return out_[i];
  }

 private:
  std::vector<std::string> out_;
  std::thread worker_;
};

}  // namespace

Result<Take> ingest_take_files(const std::vector<std::string>& paths, const TakeFileOptions& options, IngestReport* report) {
  if (paths.empty() || paths.size() > 2)
    return Error::usage("expected a BVH file, or an ASF skeleton and its AMC motion");
  auto t0 = Clock::now();
  IngestStageTimes scratch;
  IngestStageTimes& times = options.times ? *options.times : scratch;
  std::vector<MappedFile> files;
  std::vector<MocapFormat> formats;
  for (const auto& p : paths) {
    auto f = MappedFile::open(p);
    if (!f) return f.error();
    formats.push_back(detect_mocap_format(f->bytes()));
    const bool lone_bvh = paths.size() == 1 && options.unknown_as_bvh;
    if (formats.back() == MocapFormat::Unknown && !lone_bvh)
      return Error::input(p, 1, 1, "not a BVH, ASF or AMC file (its first line is none of theirs)");
    files.push_back(std::move(f).value());
  }
  IngestOptions io = options.ingest;
  if (formats.size() == 1) {
    if (formats[0] == MocapFormat::Asf) return Error::usage(paths[0], "an ASF skeleton needs its AMC motion: ingest SKELETON.asf MOTION.amc");
    if (formats[0] == MocapFormat::Amc) return Error::usage(paths[0], "an AMC motion needs its ASF skeleton: ingest SKELETON.asf MOTION.amc");
    BackgroundHash hash(options.hash, {files[0].bytes()});
    auto bvh = parse_bvh(files[0].bytes(), paths[0], {.strict = options.strict});
    times.parse = ms_since(t0);
    if (options.hash) io.source_sha256 = hash[0];
    times.hash = ms_since(t0);
    if (!bvh) return bvh.error();
    auto take = ingest_bvh(bvh.value(), io, report);
    times.convert = ms_since(t0);
    return take;
  }
  int asf = formats[0] == MocapFormat::Asf ? 0 : formats[1] == MocapFormat::Asf ? 1 : -1;
  int amc = formats[0] == MocapFormat::Amc ? 0 : formats[1] == MocapFormat::Amc ? 1 : -1;
  if (asf < 0 || amc < 0 || asf == amc)
    return Error::usage(paths[0] + " and " + paths[1] + " are " + to_string(formats[0]) + " and " + to_string(formats[1]) +
                        ": two files must be an ASF skeleton and its AMC motion");
  BackgroundHash hash(options.hash, {files[amc].bytes(), files[asf].bytes()});
  auto skeleton = parse_asf(files[asf].bytes(), paths[asf]);
  if (!skeleton) return skeleton.error();
  auto motion = parse_amc(files[amc].bytes(), paths[amc], skeleton.value());
  times.parse = ms_since(t0);
  if (!motion) return motion.error();
  std::string skeleton_sha;
  if (options.hash) {
    io.source_sha256 = hash[0];
    skeleton_sha = hash[1];
  }
  times.hash = ms_since(t0);
  auto take = ingest_asf_amc(skeleton.value(), motion.value(), options.amc_rate, io, report, skeleton_sha);
  times.convert = ms_since(t0);
  return take;
}

}  // namespace ringside::pipeline
