// Quick verification of the coupling suite: every row must pass.
#include <gtest/gtest.h>

#include "flexfly/coupling/verify.hpp"

TEST(CouplingVerify, QuickChecksPass) {
  const auto rows = flexfly::verify_coupling({});
  ASSERT_FALSE(rows.empty());
  for (const auto& r : rows) EXPECT_TRUE(r.pass) << r.name << ": " << r.value << " (reference "
                                                 << r.reference << ") " << r.note;
}
