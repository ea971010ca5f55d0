// Paths shared by the tests: the raw takes (installed by scripts/setup; real tests only) and the
// output folder whose .glb files the validator test checks afterwards.
#pragma once

#include <filesystem>
#include <string>

#ifndef RINGSIDE_SOURCE_DIR
#define RINGSIDE_SOURCE_DIR "."
#endif
#ifndef RINGSIDE_TEST_OUT
#define RINGSIDE_TEST_OUT "test_out"
#endif

// Only the real-data executables (tests/LIB/*_real.cpp) are given the raw takes' folder: in a unit
// test, take_path does not exist, so a unit test cannot come to depend on the raw takes.
#ifdef RINGSIDE_TAKES_DIR
inline std::string take_path(const std::string& file) { return std::string(RINGSIDE_TAKES_DIR) + "/" + file; }
#endif

inline std::string source_path(const std::string& relative) { return std::string(RINGSIDE_SOURCE_DIR) + "/" + relative; }

inline std::string test_out(const std::string& file) {
  std::filesystem::path dir = std::filesystem::path(RINGSIDE_TEST_OUT) / "unit";
  std::filesystem::create_directories(dir);
  return (dir / file).string();
}
