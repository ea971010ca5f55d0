#include "fuzz_targets.hpp"

#include <unistd.h>

#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <string>
#include <string_view>
#include <vector>

#include "cli_numbers.hpp"
#include "ringside/mesh/mesh.hpp"

#include "ringside/assets/bout_asset.hpp"
#include "ringside/annotations/annotations.hpp"
#include "ringside/mocap/asf_amc.hpp"
#include "ringside/mocap/bvh.hpp"
#include "ringside/mocap/ingest.hpp"
#include "ringside/mocap/take_gltf.hpp"
#include "ringside/simreport/report.hpp"
#include "ringside/simreport/profiles.hpp"

namespace ringside::fuzz {

using namespace ringside::pipeline;

void bvh(const std::uint8_t* data, std::size_t size) {
  std::string_view text(reinterpret_cast<const char*>(data), size);
  auto parsed = parse_bvh(text, "fuzz.bvh");
  if (!parsed) return;
  // No cap of its own: the reader's limits (kMaxBvhJoints, frames sized from the bytes) are what
  // bound ingest, and the fuzzer must meet them as a user's file would.
  IngestOptions opt;
  opt.units.metres_per_unit = 0.01;  // skip unit detection failures: exercise the conversion
  opt.units.name = "cm";
  (void)ingest_bvh(parsed.value(), opt);
  (void)ingest_bvh(parsed.value(), {});
}

void asf(const std::uint8_t* data, std::size_t size) {
  std::string_view text(reinterpret_cast<const char*>(data), size);
  const size_t split = text.find('\0');
  auto skeleton = parse_asf(text.substr(0, split), "fuzz.asf");
  if (!skeleton || split == std::string_view::npos) return;
  auto motion = parse_amc(text.substr(split + 1), "fuzz.amc", skeleton.value());
  if (!motion) return;
  IngestOptions opt;
  (void)ingest_asf_amc(skeleton.value(), motion.value(), kDefaultAmcRate, opt);
  opt.units = {1.0, "m"};  // given units: past unit checks into the conversion
  opt.up = Axis::PosY;
  (void)ingest_asf_amc(skeleton.value(), motion.value(), 30, opt);
}

void gltf(const std::uint8_t* data, std::size_t size) {
  (void)read_take_gltf_memory(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.glb");
}

void bout(const std::uint8_t* data, std::size_t size) {
  // The runtime's loader, then a few frames of an actor over whatever loaded.
  auto asset = assets::load_bout_memory(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.glb");
  if (!asset) return;
  auto actor = assets::make_actor(asset.value().performers[0]);
  if (!actor) return;
  for (int i = 0; i < 5; ++i) {
    actor->step(0.05f);
    (void)actor->world(anim::BodyPart::RightFist);
  }
  (void)actor->model();
}

void xml(const std::uint8_t* data, std::size_t size) {
  auto doc = XmlDocument::parse(std::string(reinterpret_cast<const char*>(data), size), "fuzz.xml");
  if (!doc.root()) return;
  const std::string kind = xml_name(doc.root());
  std::vector<Diagnostic> findings;
  doc.validate(schema_for(kind), "fuzz", findings);
  if (!findings.empty()) return;
  if (kind == "repertoire") (void)read_repertoire(doc);
  else if (kind == "profile") (void)read_profile(doc);
  else if (kind == "intentionTree") (void)read_intention_tree(doc);
  else if (kind == "takes") (void)read_manifest(doc);
}

void mesh(const std::uint8_t* data, std::size_t size) {
  // OpenMesh reads files, and picks the reader by extension: the input's first byte picks one.
  if (size < 1) return;
  static const char* exts[] = {".obj", ".ply", ".off", ".stl"};
  const std::string path = "/tmp/ringside_fuzz_mesh_" + std::to_string(::getpid()) + exts[data[0] % 4];
  if (FILE* f = std::fopen(path.c_str(), "wb")) {
    std::fwrite(data + 1, 1, size - 1, f);
    std::fclose(f);
  }
  auto m = read_mesh_file(path);
  std::remove(path.c_str());
  if (!m) return;
  // What the mesh stages rely on: every triangle names vertices that exist.
  for (const auto& t : m->triangles)
    for (auto i : t)
      if (i >= m->vertices.size()) __builtin_trap();
}

void numbers(const std::uint8_t* data, std::size_t size) {
  // Each line is one option value: through our parsers and through CLI11 with the CLI's checks.
  std::string_view all(reinterpret_cast<const char*>(data), size);
  for (int lines = 0; !all.empty() && lines < 16; ++lines) {
    const size_t nl = std::min(all.find('\n'), all.size());
    const std::string v(all.substr(0, nl));
    all.remove_prefix(std::min(nl + 1, all.size()));
    (void)parse_units(v);
    (void)parse_up(v);
    (void)parse_clip_time(v);
    CLI::App app{"fuzz"};
    auto* sub = app.add_subcommand("cmd");
    double x = 0, y = 0;
    int n = 0;
    std::uint64_t u = 7;
    sub->add_option("--x", x)->check(CLI::PositiveNumber);
    sub->add_option("--y", y)->check(CLI::Range(2.0, 50.0));
    sub->add_option("--n", n)->check(CLI::Range(1, 100));
    sub->add_option("--u", u);  // issue 24: strict integers
    cli::require_finite_numbers(app);
    const char* argv[] = {"fuzz", "cmd", "--x", v.c_str(), "--y", v.c_str(), "--n", v.c_str(), "--u", v.c_str()};
    try {
      app.parse(10, const_cast<char**>(argv));
      // An unsigned option takes decimal digits only, read as decimal (no wrap, no octal or hex);
      // (the argument ends at a NUL byte, as for a real command line).
      const std::string arg = v.c_str();
      if (arg.empty() || arg.find_first_not_of("0123456789") != std::string::npos || u != std::strtoull(arg.c_str(), nullptr, 10))
        __builtin_trap();
      // What passes must be what the commands may rely on.
      if (!std::isfinite(x) || !(x > 0) || !(y >= 2 && y <= 50) || n < 1 || n > 100) __builtin_trap();
    } catch (const CLI::ParseError&) {
    }
  }
}

// ---- sim merge ----
void merge(const std::uint8_t* data, std::size_t size) {
  const std::string_view all(reinterpret_cast<const char*>(data), size);
  const size_t nul = all.find('\0');
  std::vector<std::string> paths;
  const std::string base = "/dev/shm/ringside_fuzz_merge." + std::to_string(::getpid());
  for (std::string_view part : {all.substr(0, nul), nul == std::string_view::npos ? std::string_view() : all.substr(nul + 1)}) {
    if (!paths.empty() && nul == std::string_view::npos) break;
    paths.push_back(base + "." + std::to_string(paths.size() + 1) + ".json");
    if (FILE* f = std::fopen(paths.back().c_str(), "wb")) {
      if (!part.empty()) std::fwrite(part.data(), 1, part.size(), f);
      std::fclose(f);
    }
  }
  size_t written = 0;
  (void)simreport::merge_shards_streamed(paths, [&](std::string_view text) -> Status {
    written += text.size();
    return {};
  });
  for (const auto& p : paths) std::remove(p.c_str());
}

// The simreport loaders take a path (lint_file reads it): the input becomes a file in memory where
// /dev/shm exists, named per process so that parallel fuzzers do not share it.
namespace {
template <class Load>
void through_file(const std::uint8_t* data, std::size_t size, const char* name, Load load) {
  static const std::string dir = ::access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp";
  const std::string path = dir + "/ringside_fuzz_" + name + "_" + std::to_string(::getpid()) + ".xml";
  if (FILE* f = std::fopen(path.c_str(), "wb")) {
    std::fwrite(data, 1, size, f);
    std::fclose(f);
  } else {
    __builtin_trap();  // a fuzzer that cannot write its input tests nothing
  }
  load(path);
  std::remove(path.c_str());
}
}  // namespace

void profile(const std::uint8_t* data, std::size_t size) {
  through_file(data, size, "profile", [](const std::string& path) {
    pipeline::Profile source;
    auto p = simreport::load_profile(path, &source);
    // What the sim relies on once a profile loads: it validated, and its own form saves back.
    if (p && !p->validate()) __builtin_trap();
    if (p) (void)simreport::with_learned_adjustments(source, p.value());
  });
}

void tree(const std::uint8_t* data, std::size_t size) {
  through_file(data, size, "tree", [](const std::string& path) {
    auto t = simreport::load_tree(path);
    if (t && !t->validate()) __builtin_trap();
  });
}

void tuning(const std::uint8_t* data, std::size_t size) {
  through_file(data, size, "tuning", [](const std::string& path) {
    auto t = simreport::load_tuning(path);
    if (t && (!t->behaviour.validate() || !t->rules.validate())) __builtin_trap();
  });
}

}  // namespace ringside::fuzz
