#include "ringside/mocap/take_files.hpp"

#include <optional>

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

Result<Take> ingest_take_files(const std::vector<std::string>& paths, const TakeFileOptions& options, IngestReport* report) {
  if (paths.empty() || paths.size() > 2)
    return Error::usage("expected a BVH file, or an ASF skeleton and its AMC motion");
  std::vector<MappedFile> files;
  std::vector<MocapFormat> formats;
  for (const auto& p : paths) {
    auto f = MappedFile::open(p);
    if (!f) return f.error();
    formats.push_back(detect_mocap_format(f->bytes()));
    if (formats.back() == MocapFormat::Unknown)
      return Error::input(p, 1, 1, "not a BVH, ASF or AMC file (its first line is none of theirs)");
    files.push_back(std::move(f).value());
  }
  IngestOptions io = options.ingest;
  if (formats.size() == 1) {
    if (formats[0] == MocapFormat::Asf) return Error::usage(paths[0], "an ASF skeleton needs its AMC motion: ingest SKELETON.asf MOTION.amc");
    if (formats[0] == MocapFormat::Amc) return Error::usage(paths[0], "an AMC motion needs its ASF skeleton: ingest SKELETON.asf MOTION.amc");
    auto bvh = parse_bvh(files[0].bytes(), paths[0], {.strict = options.strict});
    if (!bvh) return bvh.error();
    if (options.hash) io.source_sha256 = sha256_hex(files[0].bytes());
    return ingest_bvh(bvh.value(), io, report);
  }
  int asf = formats[0] == MocapFormat::Asf ? 0 : formats[1] == MocapFormat::Asf ? 1 : -1;
  int amc = formats[0] == MocapFormat::Amc ? 0 : formats[1] == MocapFormat::Amc ? 1 : -1;
  if (asf < 0 || amc < 0 || asf == amc)
    return Error::usage(paths[0] + " and " + paths[1] + " are " + to_string(formats[0]) + " and " + to_string(formats[1]) +
                        ": two files must be an ASF skeleton and its AMC motion");
  auto skeleton = parse_asf(files[asf].bytes(), paths[asf]);
  if (!skeleton) return skeleton.error();
  auto motion = parse_amc(files[amc].bytes(), paths[amc], skeleton.value());
  if (!motion) return motion.error();
  std::string skeleton_sha;
  if (options.hash) {
    io.source_sha256 = sha256_hex(files[amc].bytes());
    skeleton_sha = sha256_hex(files[asf].bytes());
  }
  return ingest_asf_amc(skeleton.value(), motion.value(), options.amc_rate, io, report, skeleton_sha);
}

}  // namespace ringside::pipeline
