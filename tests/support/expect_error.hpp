// Asserts both the exception type and its message, as the project's tests must.
#pragma once

#include <gtest/gtest.h>

#include <string>

namespace wctgv::testing {

// `needle` must occur in what(); pass the whole message where it is fully determined.
template <class ErrorType, class Fn>
void expectError(Fn&& fn, const std::string& needle) {
  try {
    fn();
  } catch (const ErrorType& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos)
        << "message was: " << e.what() << "\nexpected it to contain: " << needle;
    return;
  } catch (const std::exception& e) {
    ADD_FAILURE() << "threw the wrong type, message: " << e.what();
    return;
  }
  ADD_FAILURE() << "did not throw; expected: " << needle;
}

}  // namespace wctgv::testing
