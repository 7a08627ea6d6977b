#include <gtest/gtest.h>
#include <petscsys.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "core/csv_table.hpp"

namespace {

using namespace mpsflume;

// Unique per process so that concurrent test runs never share files.
std::string temp_path(const std::string &tag) {
  return "/tmp/mpsflume_test_" + std::to_string(static_cast<long>(getpid())) + "_" + tag;
}

std::string read_text(const std::string &path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string printf_text(const char *format, double a, double b, double c, long long d) {
  char line[256];
  std::snprintf(line, sizeof line, format, a, b, c, d);
  return line;
}

const std::vector<CsvColumn> kColumns = {{"time", CsvNumber::fixed(6)},
                                         {"eta", CsvNumber::general(6)},
                                         {"volume", CsvNumber::general(9)},
                                         {"cells", CsvNumber::integer()}};

// The errors below are expected: they come back as codes, not as printed tracebacks.
class QuietErrors {
 public:
  QuietErrors() { PetscPushErrorHandler(PetscReturnErrorHandler, nullptr); }
  ~QuietErrors() { PetscPopErrorHandler(); }
};

TEST(CsvTable, HeaderThenOneLinePerRow) {
  const std::string path = temp_path("csv_rows.csv");
  {
    CsvTable t;
    ASSERT_EQ(t.open(path, kColumns), 0);
    EXPECT_TRUE(t.is_open());
    ASSERT_EQ(t.append({0.0, 0.0, 0.0, 0.0}), 0);
    ASSERT_EQ(t.append({0.125, -0.0123456789, 1234.56789012, 17.0}), 0);
  }
  EXPECT_EQ(read_text(path),
            "time,eta,volume,cells\n"
            "0.000000,0,0,0\n"
            "0.125000,-0.0123457,1234.56789,17\n");
  std::remove(path.c_str());
}

// The series were written by hand-made printf formats before this table existed; each column's
// style must print what those did, digit for digit, special values included.
TEST(CsvTable, NumbersPrintAsTheirPrintfFormats) {
  const std::string path = temp_path("csv_format.csv");
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  const std::vector<std::vector<double>> rows = {
      {1.0 / 3.0, 2.0 / 3.0, 1e-300, 1099511627776.0},  // 2^40: a count beyond 32 bits
      {123456.7890123, -1e7 / 3.0, 6.02214076e23, -5.0},
      {-0.0, nan, -nan, 0.0},
      {1e-7, inf, -inf, 3.0},
      {5.9999995, 0.1 + 0.2, 0.1 + 0.2, 12.0}};
  std::string expected = "time,eta,volume,cells\n";
  {
    CsvTable t;
    ASSERT_EQ(t.open(path, kColumns), 0);
    for (const auto &r : rows) {
      ASSERT_EQ(t.append(r), 0);
      expected += printf_text("%.6f,%.6g,%.9g,%lld\n", r[0], r[1], r[2], static_cast<long long>(r[3]));
    }
  }
  EXPECT_EQ(read_text(path), expected);
  std::remove(path.c_str());
}

TEST(CsvTable, ContinuesFromTheCheckpointSizeCuttingLaterRows) {
  const std::string path = temp_path("csv_continue.csv");
  std::int64_t at_checkpoint = -1;
  {
    CsvTable t;
    ASSERT_EQ(t.open(path, kColumns), 0);
    ASSERT_EQ(t.append({0.1, 1.0, 2.0, 3.0}), 0);
    at_checkpoint = t.bytes();
    EXPECT_EQ(at_checkpoint, static_cast<std::int64_t>(std::filesystem::file_size(path)));
    // A row the restarted run writes again: the run went on past its checkpoint.
    ASSERT_EQ(t.append({0.2, 9.0, 9.0, 9.0}), 0);
  }
  {
    CsvTable t;
    ASSERT_EQ(t.open(path, kColumns, at_checkpoint), 0);
    EXPECT_EQ(t.bytes(), at_checkpoint);
    ASSERT_EQ(t.append({0.2, 4.0, 5.0, 6.0}), 0);
  }
  EXPECT_EQ(read_text(path),
            "time,eta,volume,cells\n"
            "0.100000,1,2,3\n"
            "0.200000,4,5,6\n");
  std::remove(path.c_str());
}

// A restart into another directory has no earlier file to continue: it starts one.
TEST(CsvTable, ContinuingAMissingFileStartsIt) {
  const std::string path = temp_path("csv_missing.csv");
  std::remove(path.c_str());
  {
    CsvTable t;
    ASSERT_EQ(t.open(path, {{"time", CsvNumber::fixed(6)}}, 1000), 0);
    ASSERT_EQ(t.append({1.5}), 0);
  }
  EXPECT_EQ(read_text(path), "time\n1.500000\n");
  std::remove(path.c_str());
}

TEST(CsvTable, AFileShorterThanItsCheckpointSizeIsAnError) {
  const std::string path = temp_path("csv_short.csv");
  {
    CsvTable t;
    ASSERT_EQ(t.open(path, kColumns), 0);
  }
  const std::string before = read_text(path);
  QuietErrors quiet;
  CsvTable t;
  EXPECT_EQ(t.open(path, kColumns, static_cast<std::int64_t>(before.size()) + 10), PETSC_ERR_FILE_UNEXPECTED);
  EXPECT_FALSE(t.is_open());
  EXPECT_EQ(read_text(path), before);  // left as it was
  std::remove(path.c_str());
}

TEST(CsvTable, ARowOfTheWrongWidthIsAnError) {
  const std::string path = temp_path("csv_width.csv");
  CsvTable t;
  ASSERT_EQ(t.open(path, kColumns), 0);
  QuietErrors quiet;
  EXPECT_EQ(t.append({1.0, 2.0}), PETSC_ERR_PLIB);
  t.close();
  EXPECT_EQ(read_text(path), "time,eta,volume,cells\n");
  std::remove(path.c_str());
}

// The ranks that do not write hold a table that was never opened.
TEST(CsvTable, ATableNotOpenTakesRowsAsNoOps) {
  CsvTable t;
  EXPECT_FALSE(t.is_open());
  EXPECT_EQ(t.append({1.0, 2.0, 3.0}), 0);
  t.flush();
  EXPECT_EQ(t.bytes(), -1);
}

TEST(CsvTable, MovesKeepTheOpenFile) {
  const std::string path = temp_path("csv_move.csv");
  CsvTable a;
  ASSERT_EQ(a.open(path, {{"n", CsvNumber::integer()}}), 0);
  CsvTable b(std::move(a));
  EXPECT_FALSE(a.is_open());
  ASSERT_EQ(b.append({7.0}), 0);
  CsvTable c;
  c = std::move(b);
  ASSERT_EQ(c.append({8.0}), 0);
  c.close();
  EXPECT_EQ(read_text(path), "n\n7\n8\n");
  std::remove(path.c_str());
}

}  // namespace
