// Quick verification of the freeflight suite: every row must pass.
#include <gtest/gtest.h>

#include "flexfly/coupling/verify.hpp"

TEST(FreeflightVerify, QuickChecksPass) {
  const auto rows = flexfly::coupling::verify_freeflight({});
  ASSERT_EQ(rows.size(), 5u);
  for (const auto& r : rows) EXPECT_TRUE(r.pass) << r.name << ": " << r.value << " (reference "
                                                 << r.reference << ") " << r.note;
}
