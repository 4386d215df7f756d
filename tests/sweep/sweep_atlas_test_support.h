#pragma once
// Shared by the core atlas tests.
#include <string>

#include <gtest/gtest.h>

#include "gaitscope/sweep/atlas.h"

namespace gaitscope {

/// The message of the AtlasUsageError `f` throws (fails the test when it does not throw).
template <typename F> std::string usageError(F&& f) {
  try {
    f();
  } catch (const sweep::AtlasUsageError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no AtlasUsageError";
  return {};
}

} // namespace gaitscope
