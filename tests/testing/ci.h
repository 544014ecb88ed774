// Tests that need a part the machine may lack (matplotlib for the figures): on a developer's
// machine they skip with the reason; in CI (the CI environment variable set, as .ci/run does)
// the part must be there, so the test fails instead of hiding it.
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>

/// GTEST_SKIP() << reason, or a failure naming the missing part when CI is set.
#define HANDY_SKIP_OR_FAIL_IN_CI(reason)                                        \
  do {                                                                          \
    if (std::getenv("CI") != nullptr) {                                         \
      FAIL() << (reason) << " (CI is set: every part must be installed there)"; \
    }                                                                           \
    GTEST_SKIP() << (reason);                                                   \
  } while (0)
