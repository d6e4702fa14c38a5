#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <fstream>
#include <sstream>

#include "flexfly/core/error.hpp"
#include "flexfly/io/csv.hpp"
#include "flexfly/io/input_file.hpp"
#include "flexfly/io/output_file.hpp"
#include "flexfly/io/output_folder.hpp"

using namespace flexfly;
using namespace flexfly::io;
namespace fs = std::filesystem;

namespace {
fs::path fresh(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("flexfly_output_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}
std::string text_of(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(OutputFile, AppearsOnlyWhenCommitted) {
  const fs::path d = fresh("commit");
  {
    OutputFile f((d / "a.txt").string());
    f << "n = " << 42 << '\n';
    f.flush();
    EXPECT_FALSE(fs::exists(d / "a.txt"));
    EXPECT_EQ(text_of(d / "a.txt.part"), "n = 42\n");
    f.commit();
  }
  EXPECT_EQ(text_of(d / "a.txt"), "n = 42\n");
  EXPECT_FALSE(fs::exists(d / "a.txt.part"));
  { OutputFile g((d / "b.txt").string()); g << "never committed"; }
  EXPECT_FALSE(fs::exists(d / "b.txt"));
  EXPECT_FALSE(fs::exists(d / "b.txt.part"));
}

TEST(OutputFile, FailuresNameTheFileAndTheReason) {
  const fs::path d = fresh("fail");
  std::ofstream(d / "plain") << "x";
  const std::string under = (d / "plain" / "x.csv").string();
  const std::string m = error_of([&] { write_file_atomically(under, "data"); });
  EXPECT_NE(m.find(under), std::string::npos) << m;
  EXPECT_NE(m.find("Not a directory"), std::string::npos) << m;
  // A folder in the way of the rename: the old content stays, the part is removed.
  fs::create_directories(d / "taken.json" / "inside");
  const std::string r = error_of([&] { write_file_atomically((d / "taken.json").string(), "{}"); });
  EXPECT_NE(r.find("cannot rename"), std::string::npos) << r;
  EXPECT_FALSE(fs::exists(d / "taken.json.part"));
  EXPECT_THROW(write_file_atomically(under, "data"), OutputError);
}

TEST(OutputFile, CsvRowsAreWholeOrTheFileIsAbsent) {
  const fs::path d = fresh("csv");
  {
    CsvWriter w((d / "f.csv").string(), {"t", "x"});
    w.row({0, 1});
    w.row({1, 2});
    w.close();
  }
  EXPECT_EQ(read_csv((d / "f.csv").string()).rows.size(), 2u);
  // A writer that an exception destroys keeps its whole rows.
  try {
    CsvWriter w((d / "g.csv").string(), {"t", "x"});
    w.row({0, 1});
    throw std::runtime_error("stop");
  } catch (const std::runtime_error&) {
  }
  EXPECT_EQ(read_csv((d / "g.csv").string()).rows.size(), 1u);
}

// A time series grows in place: the rows written so far are in the file while the run goes on,
// as a process killed at that moment leaves them for the restart.
TEST(OutputFile, CsvRowsReachTheFileAsTheyAreWritten) {
  const fs::path d = fresh("growing");
  CsvWriter w((d / "f.csv").string(), {"t", "x"});
  w.row({0, 1});
  w.row({1, 2});
  EXPECT_EQ(read_csv((d / "f.csv").string()).rows.size(), 2u);
  EXPECT_FALSE(fs::exists(d / "f.csv.part"));
}

TEST(OutputFolder, RefusesFilesAndCleansParts) {
  const fs::path d = fresh("folder");
  std::ofstream(d / "file") << "x";
  const std::string m = error_of([&] { prepare_output_folder((d / "file" / "sub").string()); });
  EXPECT_NE(m.find("cannot create output folder"), std::string::npos) << m;
  EXPECT_NE(m.find("is a file"), std::string::npos) << m;
  EXPECT_THROW(prepare_output_folder((d / "file").string()), InputError);
  EXPECT_THROW(prepare_output_folder("/proc/flexfly_test"), InputError);
  fs::create_directories(d / "out" / "flow");
  std::ofstream(d / "out" / "flow" / "a.vts.part") << "<";
  std::ofstream(d / "out" / "keep.part") << "?";
  prepare_output_folder((d / "out").string());
  EXPECT_FALSE(fs::exists(d / "out" / "flow" / "a.vts.part"));
  EXPECT_TRUE(fs::exists(d / "out" / "keep.part"));
}

TEST(InputFile, OnlyBoundedRegularFiles) {
  const std::string dir = error_of([] { read_input_file("/tmp"); });
  EXPECT_NE(dir.find("a folder"), std::string::npos) << dir;
  const std::string dev = error_of([] { read_input_file("/dev/zero"); });
  EXPECT_NE(dev.find("character device"), std::string::npos) << dev;
  const fs::path d = fresh("input");
  std::ofstream(d / "big") << std::string(2048, 'x');
  const std::string big = error_of([&] { read_input_file((d / "big").string(), 1024); });
  EXPECT_NE(big.find("at most"), std::string::npos) << big;
  EXPECT_EQ(read_input_file((d / "big").string()).size(), 2048u);
}
