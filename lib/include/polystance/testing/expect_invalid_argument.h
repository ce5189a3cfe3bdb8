// Tests only: the contract "bad input gets std::invalid_argument naming the field" in one place.
#pragma once

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace polystance::testing {

/// f() must throw std::invalid_argument whose message starts with "argument:".
template <typename F>
void ExpectInvalidArgument(F&& f, const std::string& argument) {
  try {
    f();
    ADD_FAILURE() << "no exception, expected one naming " << argument;
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()).rfind(argument + ":", 0), 0u) << e.what();
  }
}

}  // namespace polystance::testing
