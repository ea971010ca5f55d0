// Runs every fuzz target over seeded, deterministic mutations of seed files: flipped bits, cut
// tails, duplicated and deleted spans, inserted digits and junk. No crash is the pass condition.
//   fuzz_smoke TARGET ITERATIONS SEED_FILE...
#include <cstdio>
#include <cstring>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "fuzz_targets.hpp"

int main(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(stderr, "usage: fuzz_smoke bvh|asf|gltf|xml|bout|mesh|numbers|merge ITERATIONS SEED_FILE...\n");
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
                                  : nullptr;
  if (!run) {
    std::fprintf(stderr, "fuzz_smoke: error: unknown target %s\n", target.c_str());
    return 2;
  }
  std::mt19937 rng(1234567);
  size_t runs = 0;
  for (int f = 3; f < argc; ++f) {
    std::ifstream in(argv[f], std::ios::binary);
    if (!in) {
      std::fprintf(stderr, "%s: error: cannot read\n", argv[f]);
      return 3;
    }
    std::stringstream ss;
    ss << in.rdbuf();
    const std::string seed = ss.str();
    run(reinterpret_cast<const std::uint8_t*>(seed.data()), seed.size());
    for (int i = 0; i < iterations; ++i) {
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
  }
  std::printf("fuzz_smoke %s: %zu mutated inputs, no crash\n", target.c_str(), runs);
  return 0;
}
