// The thesis's Tables 2.1 and 2.2 as data/thesis_tables.csv holds them.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "flexfly/core/error.hpp"
#include "thesis_tables.hpp"

using namespace flexfly::cli;

TEST(ThesisTables, FourAnglesPerPhase) {
  const ThesisTables t = read_thesis_tables();
  ASSERT_EQ(t.unsteady.size(), 4u);
  ASSERT_EQ(t.steady.size(), 4u);
  const auto u40 = thesis_row(t.unsteady, 40), s10 = thesis_row(t.steady, 10);
  ASSERT_TRUE(u40 && s10);
  EXPECT_EQ(u40->cv_rigid, 1.56);  // Table 2.1, AoA 40, rigid
  EXPECT_EQ(u40->ch_flexible, 1.12);
  EXPECT_EQ(s10->ch_flexible, 0.075);  // Table 2.2, AoA 10, flexible
  EXPECT_FALSE(thesis_row(t.unsteady, 30));
}

TEST(ThesisTables, UnknownTableIsAnInputError) {
  const auto path = std::filesystem::temp_directory_path() / "flexfly_thesis_tables_bad.csv";
  std::ofstream(path) << "table,aoa_deg,cv_flexible,cv_rigid,ch_flexible,ch_rigid\n2.3,10,1,1,1,1\n";
  EXPECT_THROW(read_thesis_tables(path.string()), flexfly::InputError);
  std::filesystem::remove(path);
}
