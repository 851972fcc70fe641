// SPDX-License-Identifier: MIT
#include "io/probe_writer.hpp"

#include "unit/io/temp_dir.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <vector>

using namespace mpsfsi;
using Cols = std::vector<ProbeTable::Column>;

// Fact: the CSV is a units comment line, a header of plain names starting with time_s, and one
// row per sample with round-trip numbers.
TEST(ProbeWriter, CsvFormatIsUnitsLineHeaderAndRows) {
  ProbeTable t(Cols{{"p_A", "Pa"}, {"w_B", "m"}});
  t.add_row(0.0, std::vector<Real>{0.0, 0.0});
  t.add_row(0.001, std::vector<Real>{98.1, -3.2e-06});
  t.add_row(0.002, std::vector<Real>{0.1, std::numeric_limits<Real>::quiet_NaN()});
  EXPECT_EQ(t.to_csv(),
            "# units: s,Pa,m\n"
            "time_s,p_A,w_B\n"
            "0,0,0\n"
            "0.001,98.1,-3.2e-06\n"
            "0.002,0.1,nan\n");
}

// Fact: a written file reads back to identical doubles (bit-exact), so a restart continues it
// without drift; drop_rows_after removes exactly the rows later than the restart time.
TEST(ProbeWriter, FileRoundTripsAndTruncatesForRestart) {
  mpsfsi::test::TempDir dir;
  ProbeTable t(Cols{{"p_A", "Pa"}, {"u_B", "m/s"}});
  for (int i = 0; i < 5; ++i) t.add_row(0.1 * i, std::vector<Real>{1.0 / (i + 3), std::sqrt(2.0) * i});
  const auto path = dir.path() / "probes.csv";
  t.write_atomically(path);
  ProbeTable back = ProbeTable::read(path);
  ASSERT_EQ(back.columns().size(), 2u);
  EXPECT_EQ(back.columns()[1].name, "u_B");
  EXPECT_EQ(back.columns()[1].unit, "m/s");
  ASSERT_EQ(back.row_count(), 5u);
  for (std::size_t r = 0; r < 5; ++r) {
    EXPECT_EQ(back.time(r), t.time(r));
    for (std::size_t c = 0; c < 2; ++c) EXPECT_EQ(back.row(r)[c], t.row(r)[c]);
  }
  back.drop_rows_after(t.time(2));
  EXPECT_EQ(back.row_count(), 3u);
  EXPECT_EQ(back.time(2), t.time(2));
}

// Fact: bad names, wrong row widths and time going backwards are rejected.
TEST(ProbeWriter, InvalidInputIsRejected) {
  EXPECT_THROW(ProbeTable(Cols{{"a,b", "Pa"}}), std::invalid_argument);
  EXPECT_THROW(ProbeTable(Cols{{"a b", "Pa"}}), std::invalid_argument);
  EXPECT_THROW(ProbeTable(Cols{{"time_s", "s"}}), std::invalid_argument);
  EXPECT_THROW(ProbeTable(Cols{{"p", "Pa"}, {"p", "Pa"}}), std::invalid_argument);
  EXPECT_THROW(ProbeTable(Cols{{"p", ""}}), std::invalid_argument);
  ProbeTable t(Cols{{"p", "Pa"}});
  EXPECT_THROW(t.add_row(0.0, std::vector<Real>{1.0, 2.0}), std::invalid_argument);
  t.add_row(1.0, std::vector<Real>{1.0});
  EXPECT_THROW(t.add_row(0.5, std::vector<Real>{1.0}), std::invalid_argument);
}

// Fact: a table with no probes still has a valid time column.
TEST(ProbeWriter, NoProbesGivesTimeColumnOnly) {
  ProbeTable t;
  t.add_row(0.5, std::vector<Real>{});
  EXPECT_EQ(t.to_csv(), "# units: s\ntime_s\n0.5\n");
}

// Fact: reading a malformed file names the file and line.
TEST(ProbeWriter, MalformedFileNamesFileAndLine) {
  mpsfsi::test::TempDir dir;
  const auto path = dir.path() / "bad.csv";
  std::ofstream(path) << "# units: s,Pa\ntime_s,p\n0,1\n0.1,oops\n";
  try {
    (void)ProbeTable::read(path);
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("bad.csv:4"), std::string::npos) << e.what();
  }
}
