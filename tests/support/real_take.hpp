// A raw take ingested with the default options, for the tests that read the raw takes (the
// *_real.cpp files, whose executables alone are given RINGSIDE_TAKES_DIR).
#pragma once

#include <gtest/gtest.h>

#include <string>
#include <utility>

#include "ringside/mocap/bvh.hpp"
#include "ringside/mocap/ingest.hpp"
#include "test_support.hpp"

inline ringside::pipeline::Take ingested_take(const std::string& file) {
  auto bvh = ringside::pipeline::read_bvh(take_path(file));
  EXPECT_TRUE(bvh.ok()) << file;
  if (!bvh.ok()) return {};
  auto take = ringside::pipeline::ingest_bvh(bvh.value(), {});
  EXPECT_TRUE(take.ok()) << file;
  if (!take.ok()) return {};
  return std::move(take).value();
}
