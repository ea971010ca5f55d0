// Paths shared by the tests: the raw takes (installed by scripts/setup) and the output folder whose
// .glb files the validator test checks afterwards.
#pragma once

#include <filesystem>
#include <string>

#ifndef RINGSIDE_TAKES_DIR
#define RINGSIDE_TAKES_DIR "/usr/share/assimp/models/BVH"
#endif
#ifndef RINGSIDE_SOURCE_DIR
#define RINGSIDE_SOURCE_DIR "."
#endif
#ifndef RINGSIDE_TEST_OUT
#define RINGSIDE_TEST_OUT "test_out"
#endif

inline std::string take_path(const std::string& file) { return std::string(RINGSIDE_TAKES_DIR) + "/" + file; }

inline std::string source_path(const std::string& relative) { return std::string(RINGSIDE_SOURCE_DIR) + "/" + relative; }

inline std::string test_out(const std::string& file) {
  std::filesystem::path dir = std::filesystem::path(RINGSIDE_TEST_OUT) / "unit";
  std::filesystem::create_directories(dir);
  return (dir / file).string();
}
