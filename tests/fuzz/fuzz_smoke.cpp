// Runs every fuzz target over seeded, deterministic mutations of seed files: flipped bits, cut
// tails, duplicated and deleted spans, inserted digits and junk. No crash is the pass condition.
//   fuzz_smoke TARGET ITERATIONS SEED_FILE_OR_FOLDER...
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "fuzz_targets.hpp"

int main(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(stderr, "usage: fuzz_smoke bvh|asf|gltf|xml|bout|mesh|numbers|profile|tree|tuning|merge ITERATIONS SEED_FILE_OR_FOLDER...\n");
    return 2;
  }
  const std::string target = argv[1];
  const int iterations = std::atoi(argv[2]);
  using Target = void (*)(const std::uint8_t*, std::size_t);
  Target run = target == "bvh"    ? &ringside::fuzz::bvh
               : target == "asf"  ? &ringside::fuzz::asf
               : target == "gltf" ? &ringside::fuzz::gltf
               : target == "bout" ? &ringside::fuzz::bout
               : target == "mesh" ? &ringside::fuzz::mesh
               : target == "numbers" ? &ringside::fuzz::numbers
               : target == "merge" ? &ringside::fuzz::merge
               : target == "xml"  ? &ringside::fuzz::xml
               : target == "profile" ? &ringside::fuzz::profile
               : target == "tree" ? &ringside::fuzz::tree
               : target == "tuning" ? &ringside::fuzz::tuning
                                  : nullptr;
  if (!run) {
    std::fprintf(stderr, "fuzz_smoke: error: unknown target %s\n", target.c_str());
    return 2;
  }
  std::mt19937 rng(1234567);
  size_t runs = 0;
  auto mutate = [&](const std::string& seed, int count) {
    run(reinterpret_cast<const std::uint8_t*>(seed.data()), seed.size());
    for (int i = 0; i < count; ++i) {
      std::string s = seed;
      const int edits = 1 + static_cast<int>(rng() % 4);
      for (int e = 0; e < edits && !s.empty(); ++e) {
        const size_t at = rng() % s.size();
        switch (rng() % 6) {
          case 0: s[at] = static_cast<char>(s[at] ^ (1 << (rng() % 8))); break;
          case 1: s.resize(at); break;
          case 2: s.insert(at, s.substr(at, rng() % 64)); break;
          case 3: s.erase(at, rng() % 64); break;
          case 4: s.insert(at, std::to_string(static_cast<int>(rng() % 2000000) - 1000000)); break;
          default: s.insert(at, 1, "\n\r\t {}-.eE+#<>&\"\0"[rng() % 17]); break;
        }
      }
      run(reinterpret_cast<const std::uint8_t*>(s.data()), s.size());
      ++runs;
    }
  };
  for (int f = 3; f < argc; ++f) {
    // A folder (a corpus, the regressions) is one seed: each of its files runs as it is, and the
    // ITERATIONS mutations are spread over them, so a growing corpus does not grow the run time.
    std::vector<std::string> files;
    std::error_code ec;
    if (std::filesystem::is_directory(argv[f], ec)) {
      for (const auto& entry : std::filesystem::directory_iterator(argv[f], ec))
        if (entry.is_regular_file() && entry.path().filename().string()[0] != '.') files.push_back(entry.path().string());
      std::sort(files.begin(), files.end());  // the same mutations on every machine
      if (files.empty()) {
        std::fprintf(stderr, "%s: error: no inputs in the folder\n", argv[f]);
        return 1;
      }
    } else {
      files.push_back(argv[f]);
    }
    const int n = static_cast<int>(files.size());
    for (int k = 0; k < n; ++k) {
      std::ifstream in(files[k], std::ios::binary);
      if (!in) {
        std::fprintf(stderr, "%s: error: cannot read\n", files[k].c_str());
        return 3;
      }
      std::stringstream ss;
      ss << in.rdbuf();
      mutate(ss.str(), iterations / n + (k < iterations % n ? 1 : 0));
      ++runs;
    }
  }
  std::printf("fuzz_smoke %s: %zu inputs, no crash\n", target.c_str(), runs);
  return 0;
}
