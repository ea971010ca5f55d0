// Checks on what the runtime returns: a Status or Result<T> that is an error fails the test with
// the error's message.
#pragma once

#include <gtest/gtest.h>

#include <optional>
#include <string_view>

#include "ringside/core/vocabulary.hpp"

namespace ringside_test {

template <class R>
::testing::AssertionResult is_ok(const R& r) {
  if (r.ok()) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << r.error().format();
}

// An action's name for a test's message ("none" for no action).
inline std::string_view name_of(std::optional<ringside::vocabulary::ActionId> action) {
  return action ? ringside::vocabulary::action_name(*action) : std::string_view("none");
}

}  // namespace ringside_test

#define EXPECT_OK(expr) EXPECT_TRUE(::ringside_test::is_ok(expr))
#define ASSERT_OK(expr) ASSERT_TRUE(::ringside_test::is_ok(expr))
