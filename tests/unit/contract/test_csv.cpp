// CsvWriter: header syntax, bit-exact round trip of numbers through strtod, the .partial
// convention and input validation.
#include <gtest/gtest.h>
#include <unistd.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "contract/csv.hpp"
#include "contract/error.hpp"

namespace {

namespace fs = std::filesystem;

std::string read_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> fields;
  std::istringstream in(line);
  for (std::string field; std::getline(in, field, ',');) fields.push_back(field);
  return fields;
}

class CsvWriterTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    folder_ = fs::temp_directory_path() / ("avs_csv_" + std::to_string(::getpid()) + "_" + test);
    fs::remove_all(folder_);
    fs::create_directories(folder_);
  }
  void TearDown() override { fs::remove_all(folder_); }
  fs::path folder_;
};

const std::vector<contract::CsvColumn> pressure_columns{{"time", "s"}, {"pressure", "dyn/cm^2"}, {"ratio", "1"}};

TEST_F(CsvWriterTest, WritesHeaderWithUnits) {
  const fs::path file = folder_ / "series.csv";
  contract::CsvWriter writer(file, pressure_columns);
  EXPECT_EQ(writer.columns().size(), 3u);
  writer.commit();
  EXPECT_EQ(read_text(file), "time [s],pressure [dyn/cm^2],ratio [1]\n");
}

TEST_F(CsvWriterTest, DoublesRoundTripBitExactThroughStrtod) {
  const double values[] = {0.1,
                           1e-300,
                           -0.0,
                           1.0 / 3.0,
                           0.0,
                           -2.5,
                           123456789.123456789,
                           1e22,
                           std::numeric_limits<double>::denorm_min(),
                           std::numeric_limits<double>::min(),
                           std::numeric_limits<double>::max(),
                           -std::numeric_limits<double>::max(),
                           std::nextafter(1.0, 2.0)};
  const fs::path file = folder_ / "numbers.csv";
  contract::CsvWriter writer(file, {{"value", "1"}});
  for (const double value : values) writer.append(std::span<const double>(&value, 1));
  writer.commit();

  const std::vector<std::string> lines = lines_of(read_text(file));
  ASSERT_EQ(lines.size(), std::size(values) + 1);
  for (std::size_t i = 0; i < std::size(values); ++i) {
    const std::string& text = lines[i + 1];
    char* end = nullptr;
    const double parsed = std::strtod(text.c_str(), &end);
    EXPECT_EQ(*end, '\0') << "whole field is the number: " << text;
    // Bit comparison, so that -0.0 must come back negative and no last-digit rounding passes.
    EXPECT_EQ(std::bit_cast<std::uint64_t>(parsed), std::bit_cast<std::uint64_t>(values[i])) << text;
  }
  // Shortest round-trip form, not a fixed 17 digits.
  EXPECT_EQ(lines[1], "0.1");
  EXPECT_EQ(lines[2], "1e-300");
  EXPECT_EQ(lines[3], "-0");
}

TEST_F(CsvWriterTest, NonFiniteValuesAreSpelledForStrtod) {
  const fs::path file = folder_ / "non_finite.csv";
  contract::CsvWriter writer(file, {{"a", "1"}, {"b", "1"}, {"c", "1"}, {"d", "1"}});
  const double row[] = {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
                        -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::quiet_NaN()};
  writer.append(row);
  writer.commit();
  const std::vector<std::string> lines = lines_of(read_text(file));
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[1], "nan,inf,-inf,nan");
  const std::vector<std::string> fields = split(lines[1]);
  EXPECT_TRUE(std::isnan(std::strtod(fields[0].c_str(), nullptr)));
  EXPECT_EQ(std::strtod(fields[1].c_str(), nullptr), std::numeric_limits<double>::infinity());
  EXPECT_EQ(std::strtod(fields[2].c_str(), nullptr), -std::numeric_limits<double>::infinity());
}

TEST_F(CsvWriterTest, PartialFileUntilCommit) {
  const fs::path file = folder_ / "series.csv";
  const fs::path partial = folder_ / "series.csv.partial";
  contract::CsvWriter writer(file, pressure_columns);
  const double row[] = {0.0, 80.0, 0.5};
  writer.append(row);
  EXPECT_TRUE(fs::exists(partial));
  EXPECT_FALSE(fs::exists(file));
  writer.commit();
  EXPECT_FALSE(fs::exists(partial));
  ASSERT_TRUE(fs::exists(file));
  EXPECT_EQ(read_text(file), "time [s],pressure [dyn/cm^2],ratio [1]\n0,80,0.5\n");
}

TEST_F(CsvWriterTest, UncommittedSeriesStaysPartial) {
  const fs::path file = folder_ / "series.csv";
  {
    contract::CsvWriter writer(file, pressure_columns);
    const double row[] = {0.25, 1.0, 2.0};
    writer.append(row);
  }
  EXPECT_FALSE(fs::exists(file));
  EXPECT_EQ(read_text(folder_ / "series.csv.partial"), "time [s],pressure [dyn/cm^2],ratio [1]\n0.25,1,2\n");
}

TEST_F(CsvWriterTest, CommitReplacesAnOlderSeries) {
  const fs::path file = folder_ / "series.csv";
  std::ofstream(file) << "old\n";
  contract::CsvWriter writer(file, {{"t", "s"}});
  EXPECT_EQ(read_text(file), "old\n") << "the committed file is untouched until commit()";
  writer.commit();
  EXPECT_EQ(read_text(file), "t [s]\n");
}

TEST_F(CsvWriterTest, WrongRowLengthIsInvalidInput) {
  const fs::path file = folder_ / "series.csv";
  contract::CsvWriter writer(file, pressure_columns);
  const double short_row[] = {1.0, 2.0};
  const double long_row[] = {1.0, 2.0, 3.0, 4.0};
  EXPECT_THROW(writer.append(short_row), contract::Error);
  EXPECT_THROW(writer.append(long_row), contract::Error);
  writer.commit();
  EXPECT_EQ(lines_of(read_text(file)).size(), 1u) << "a rejected row writes nothing";
}

TEST_F(CsvWriterTest, AppendOrCommitAfterCommitIsAnError) {
  const fs::path file = folder_ / "series.csv";
  contract::CsvWriter writer(file, {{"t", "s"}});
  writer.commit();
  const double row[] = {1.0};
  EXPECT_THROW(writer.append(row), contract::Error);
  EXPECT_THROW(writer.commit(), contract::Error);
  EXPECT_EQ(read_text(file), "t [s]\n");
}

TEST_F(CsvWriterTest, RejectsBadColumns) {
  const fs::path file = folder_ / "series.csv";
  const std::vector<std::vector<contract::CsvColumn>> bad{
      {},                                   // no column
      {{"", "s"}},                          // empty name
      {{"wall shear", "dyn/cm^2"}},         // space
      {{"p,q", "1"}},                       // separator
      {{"d\xc3\xa9" "bit", "ml/s"}},       // non-ASCII letter
      {{"t", ""}},                          // missing unit
      {{"t", "s,ms"}},                      // unit that would split the field
      {{"t", "s]"}},                        // unit that would end the bracket
      {{"t", "s"}, {"t", "ms"}},            // repeated name
  };
  for (const auto& columns : bad) {
    EXPECT_THROW((void)contract::CsvWriter(file, columns), contract::Error)
        << (columns.empty() ? std::string("(none)") : columns.front().name);
  }
  EXPECT_FALSE(fs::exists(folder_ / "series.csv.partial")) << "validation happens before any file is made";
  EXPECT_NO_THROW((void)contract::CsvWriter(file, {{"Q_2", "ml/s"}, {"x9", "1"}}));
}

TEST_F(CsvWriterTest, CreatesParentFolders) {
  const fs::path file = folder_ / "run" / "series" / "flow.csv";
  contract::CsvWriter writer(file, {{"t", "s"}});
  writer.commit();
  EXPECT_EQ(read_text(file), "t [s]\n");
}

TEST_F(CsvWriterTest, UnwritableLocationIsAnError) {
  std::ofstream(folder_ / "blocker") << "x";
  EXPECT_THROW((void)contract::CsvWriter(folder_ / "blocker" / "flow.csv", {{"t", "s"}}), contract::Error);
}

// --- resume after a restart (CsvMode::resume) ---

const std::vector<contract::CsvColumn> step_columns{{"step", "1"}, {"t", "s"}, {"value", "1"}};

// Steps 1..last of a series whose values are not round in decimal.
void append_steps(contract::CsvWriter& writer, long first, long last) {
  for (long n = first; n <= last; ++n) {
    const double row[] = {static_cast<double>(n), n * 1e-3, 1.0 / (3.0 + n)};
    writer.append(row);
  }
}

TEST_F(CsvWriterTest, ResumeKeepsRowsUpToTheRestartStepAndEqualsAnUninterruptedSeries) {
  const fs::path reference = folder_ / "reference.csv", file = folder_ / "series.csv";
  {
    contract::CsvWriter writer(reference, step_columns);
    append_steps(writer, 1, 10);
    writer.commit();
  }
  {
    contract::CsvWriter killed(file, step_columns);
    append_steps(killed, 1, 7);  // the checkpoint was written after step 4, the kill came after 7
  }
  // Each appended row reaches the file at once: nothing is lost in a stream buffer.
  EXPECT_EQ(lines_of(read_text(folder_ / "series.csv.partial")).size(), 8u);
  {
    std::ofstream torn(folder_ / "series.csv.partial", std::ios::app | std::ios::binary);
    torn << "8,0.008,0.09";  // the kill came while writing the row of step 8
  }
  {
    contract::CsvWriter resumed(file, step_columns, contract::CsvMode::resume, 4);
    EXPECT_EQ(lines_of(read_text(folder_ / "series.csv.partial")).size(), 5u);  // header + steps 1..4
    append_steps(resumed, 5, 10);
    resumed.commit();
  }
  EXPECT_EQ(read_text(file), read_text(reference));
}

TEST_F(CsvWriterTest, ResumeRefusesAnotherHeader) {
  const fs::path file = folder_ / "series.csv";
  {
    contract::CsvWriter killed(file, step_columns);
    append_steps(killed, 1, 3);
  }
  try {
    contract::CsvWriter resumed(file, {{"step", "1"}, {"t", "ms"}, {"value", "1"}}, contract::CsvMode::resume, 2);
    FAIL() << "accepted";
  } catch (const contract::Error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("header"), std::string::npos) << message;
    EXPECT_NE(message.find("series.csv.partial"), std::string::npos) << message;
  }
  // The refused resume left the partial series alone.
  EXPECT_EQ(lines_of(read_text(folder_ / "series.csv.partial")).size(), 4u);
}

TEST_F(CsvWriterTest, ResumeNeedsThePartialFileAndTheRestartRow) {
  const fs::path file = folder_ / "series.csv";
  EXPECT_THROW(contract::CsvWriter(file, step_columns, contract::CsvMode::resume, 1), contract::Error);  // no .partial
  {
    contract::CsvWriter killed(file, step_columns);
    append_steps(killed, 1, 3);
  }
  try {
    contract::CsvWriter resumed(file, step_columns, contract::CsvMode::resume, 5);  // rows end at step 3
    FAIL() << "accepted";
  } catch (const contract::Error& e) {
    EXPECT_NE(std::string(e.what()).find("has no record at 5"), std::string::npos) << e.what();
  }
  std::ofstream(folder_ / "series.csv.partial", std::ios::app) << "x,1,2\n";
  EXPECT_THROW(contract::CsvWriter(file, step_columns, contract::CsvMode::resume, 3), contract::Error);  // "x": not a number
}

}  // namespace
