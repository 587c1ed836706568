// Readers, writers and round trips of every instance format, and the bad-input messages.
#include <gtest/gtest.h>

#include <filesystem>

#include "instances/base/error.hpp"
#include "instances/formats/instance_io.hpp"
#include "tests/test_support.hpp"

namespace osvp {
namespace {

using testing::TempDir;

void expect_same_instance(const Instance& a, const Instance& b, bool with_extras = true) {
  EXPECT_EQ(a.matrix, b.matrix);
  EXPECT_EQ(a.cost, b.cost);
  EXPECT_EQ(a.demand, b.demand);
  if (!with_extras) return;
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.fixed_columns, b.fixed_columns);
  EXPECT_EQ(a.conflicts, b.conflicts);
  EXPECT_EQ(a.provenance, b.provenance);
  ASSERT_EQ(a.view_positions.size(), b.view_positions.size());
  for (std::size_t k = 0; k < a.view_positions.size(); ++k)
    EXPECT_EQ(a.view_positions[k], b.view_positions[k]);
  ASSERT_EQ(a.view_orientations.size(), b.view_orientations.size());
  for (std::size_t k = 0; k < a.view_orientations.size(); ++k)
    EXPECT_EQ(a.view_orientations[k].coeffs(), b.view_orientations[k].coeffs());
  ASSERT_EQ(a.element_positions.size(), b.element_positions.size());
  for (std::size_t k = 0; k < a.element_positions.size(); ++k)
    EXPECT_EQ(a.element_positions[k], b.element_positions[k]);
}

TEST(NativeFormat, ReadsTheBundledMultiCoverInstance) {
  const Instance in = read_instance(testing::source_path("tests/data/small-multicover.osvp"));
  EXPECT_EQ(in.name, "small-multicover");
  EXPECT_EQ(in.num_rows(), 8);
  EXPECT_EQ(in.num_columns(), 6);
  EXPECT_EQ(in.matrix.num_nonzeros(), 24);
  EXPECT_EQ(in.cost[ColumnIndex(5)], 3.0);
  EXPECT_EQ(in.demand[RowIndex(7)], 2);
  ASSERT_EQ(in.fixed_columns.size(), 1u);
  EXPECT_EQ(in.fixed_columns[0], ColumnIndex(0));
  ASSERT_EQ(in.conflicts.size(), 2u);
  EXPECT_EQ(in.conflicts[1].first, ColumnIndex(4));
  EXPECT_EQ(in.view_positions.size(), 6u);
  EXPECT_EQ(in.element_positions.size(), 8u);
  EXPECT_EQ(in.provenance_value("source"), "hand-made test instance");
  EXPECT_EQ(testing::brute_force_optimum(in), 7.0);
}

TEST(NativeFormat, RoundTripIsLossless) {
  TempDir dir;
  Instance in = read_instance(testing::source_path("tests/data/small-multicover.osvp"));
  in.cost[ColumnIndex(1)] = 0.1;  // not exactly representable: must survive the text round trip
  in.view_positions[2].x() = 1.0 / 3.0;
  in.view_orientations[3] = Eigen::Quaterniond(0.5, -0.5, 0.5, -0.5);
  write_instance(in, dir.file("a.osvp"));
  expect_same_instance(in, read_instance(dir.file("a.osvp")));
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const Instance r = testing::random_instance(seed, {});
    write_instance(r, dir.file("r.osvp"));
    expect_same_instance(r, read_instance(dir.file("r.osvp")));
  }
}

TEST(OrlibFormat, ReadsScp41) {
  const Instance in = read_instance(testing::data_path("benchmarks/orlib/scp41.txt"));
  EXPECT_EQ(in.name, "scp41");
  EXPECT_EQ(in.num_rows(), 200);
  EXPECT_EQ(in.num_columns(), 1000);
  EXPECT_EQ(in.matrix.num_nonzeros(), 4009);
  EXPECT_EQ(in.cost[ColumnIndex(0)], 1.0);
  EXPECT_EQ(in.cost[ColumnIndex(999)], 100.0);
  const auto row0 = in.matrix.columns_of(RowIndex(0));
  ASSERT_EQ(row0.size(), 17u);
  EXPECT_EQ(row0.front(), ColumnIndex(90));  // 1-based 91 in the file
  EXPECT_EQ(row0.back(), ColumnIndex(989));
}

TEST(OrlibFormat, ReadsRailColumnFormat) {
  const Instance in = read_instance(testing::data_path("benchmarks/orlib/rail507.txt"));
  EXPECT_EQ(in.num_rows(), 507);
  EXPECT_EQ(in.num_columns(), 63009);
  EXPECT_EQ(in.matrix.num_nonzeros(), 409349);
  EXPECT_EQ(in.cost[ColumnIndex(0)], 2.0);
  const auto col0 = in.matrix.rows_of(ColumnIndex(0));
  ASSERT_EQ(col0.size(), 7u);
  EXPECT_EQ(col0.front(), RowIndex(41));
  EXPECT_EQ(col0.back(), RowIndex(422));
}

TEST(OrlibFormat, ReadsUnsortedCyclicRows) {
  const Instance in = read_instance(testing::data_path("benchmarks/orlib/scpcyc06.txt"));
  EXPECT_EQ(in.num_rows(), 240);
  EXPECT_EQ(in.num_columns(), 192);
  EXPECT_TRUE(in.is_unicost());
}

TEST(SteinerFormat, ReadsTriples) {
  const Instance in = read_instance(testing::data_path("benchmarks/steiner/data.81"));
  EXPECT_EQ(in.name, "stn81");
  EXPECT_EQ(in.num_columns(), 81);
  EXPECT_EQ(in.num_rows(), 1080);
  for (RowIndex i : index_range<RowIndex>(in.num_rows())) EXPECT_EQ(in.matrix.row_size(i), 3);
  const Instance small = read_instance(testing::data_path("benchmarks/steiner/data.9"));
  EXPECT_EQ(testing::brute_force_optimum(small), 5.0);  // known optimum of stn9
}

TEST(OrlibFormat, RoundTripOfEveryRowFormatBenchmark) {
  TempDir dir;
  for (const auto& k : testing::known_optima()) {
    if (k.kind == "rail" || k.kind == "steiner") continue;
    const Instance in = read_instance(testing::data_path("benchmarks/" + k.file));
    write_instance(in, dir.file("x.txt"));
    expect_same_instance(in, read_instance(dir.file("x.txt")), false);
  }
}

TEST(OrlibFormat, RefusesWhatItCannotRepresent) {
  TempDir dir;
  const Instance in = read_instance(testing::source_path("tests/data/small-multicover.osvp"));
  try {
    write_instance(in, dir.file("x.txt"));
    FAIL() << "expected an error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("not representable"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(dir.file("x.txt")));
}

TEST(MatrixMarket, RoundTripThroughCholmod) {
  TempDir dir;
  const Instance in = read_instance(testing::data_path("benchmarks/orlib/scp41.txt"));
  write_instance(in, dir.file("a.mtx"));
  const std::string text = testing::read_text(dir.file("a.mtx"));
  EXPECT_EQ(text.rfind("%%MatrixMarket matrix coordinate pattern general", 0), 0u)
      << text.substr(0, 80);
  const Instance back = read_instance(dir.file("a.mtx"));
  EXPECT_EQ(back.matrix, in.matrix);
  EXPECT_TRUE(back.is_unicost());
}

TEST(FormatDetection, ByContentAndName) {
  EXPECT_EQ(detect_input_format(testing::source_path("tests/data/small-multicover.osvp")),
            InstanceFormat::kNative);
  EXPECT_EQ(detect_input_format(testing::data_path("benchmarks/steiner/data.27")),
            InstanceFormat::kSteiner);
  EXPECT_EQ(detect_input_format(testing::data_path("benchmarks/orlib/rail507.txt")),
            InstanceFormat::kOrlibRail);
  EXPECT_EQ(detect_input_format(testing::data_path("benchmarks/orlib/scpe1.txt")),
            InstanceFormat::kOrlibRows);
  EXPECT_EQ(detect_output_format("a/b.lp"), InstanceFormat::kLp);
  EXPECT_THROW(detect_output_format("a/b.docx"), InputError);
}

struct BadInput {
  const char* name;
  const char* file_name;
  const char* content;
  std::int64_t line;         // expected line in the message (0: none)
  const char* message_part;  // expected substring
};

void PrintTo(const BadInput& c, std::ostream* os) {
  *os << c.name;
}

class BadInputTest : public ::testing::TestWithParam<BadInput> {};

TEST_P(BadInputTest, OneLineErrorWithFileAndLine) {
  const BadInput& c = GetParam();
  TempDir dir;
  const std::string path = dir.file(c.file_name);
  testing::write_text(path, c.content);
  try {
    (void)read_instance(path);
    FAIL() << "no error for " << c.name;
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    EXPECT_EQ(e.source(), path);
    if (c.line > 0) {
      EXPECT_EQ(e.line(), c.line) << what;
      EXPECT_EQ(what.rfind(path + ":" + std::to_string(c.line) + ": ", 0), 0u) << what;
    }
    EXPECT_NE(what.find(c.message_part), std::string::npos) << what;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Readers, BadInputTest,
    ::testing::Values(
        BadInput{"empty", "scp.txt", "", 0, "file is empty"},
        BadInput{"whitespace only", "scp.txt", "  \n\n", 0, "file is empty"},
        BadInput{"index zero", "scp.txt", "2 3\n1 1 1\n2 1 2\n1 0\n", 4,
                 "column index 0 is out of range [1, 3]"},
        BadInput{"index above n", "scp.txt", "2 3\n1 1 1\n2 1 2\n1 4\n", 4,
                 "column index 4 is out of range [1, 3]"},
        BadInput{"negative cost", "scp.txt", "1 2\n1 -1\n1 1\n", 2, "negative column cost"},
        BadInput{"non-numeric", "scp.txt", "1 2\n1 x1\n1 1\n", 2,
                 "expected a finite number for column cost, found 'x1'"},
        BadInput{"nan cost", "scp.txt", "1 2\n1 nan\n1 1\n", 2, "expected a finite number"},
        BadInput{"truncated", "scp.txt", "2 3\n1 1 1\n2 1", 3, "unexpected end of file"},
        BadInput{"huge header", "scp.txt", "1000000000000 5\n1 1 1 1 1\n", 1,
                 "header claims 1000000000000 rows"},
        BadInput{"negative count", "scp.txt", "-3 5\n", 1, "negative rows"},
        BadInput{"too many entries", "scp.txt", "1 2\n1 1\n1 1\n2\n", 4, "trailing data"},
        BadInput{"repeated index", "scp.txt", "1 3\n1 1 1\n3 1 2 1\n", 3, "column 1 listed twice"},
        BadInput{"rail row out of range", "rail9.txt", "2 2\n1 1 1\n1 1 3\n", 3,
                 "row index 3 is out of range [1, 2]"},
        BadInput{"rail uncovered row", "rail9.txt", "2 1\n1 1 1\n", 0,
                 "row 2 is covered by no column"},
        BadInput{"steiner index", "data.3", "3 1\n1 2 4\n", 2,
                 "column index 4 is out of range [1, 3]"},
        BadInput{"steiner short", "data.3", "3 2\n1 2 3\n1 2\n", 3, "unexpected end of file"},
        BadInput{"native version", "x.osvp", "osvp-instance 7\n", 1,
                 "unsupported format version 7"},
        BadInput{
            "native nonzero count", "x.osvp",
            "osvp-instance 1\nname t\nrows 2\ncolumns 3\nnonzeros 4\ncoverage\n1 0\n2 1 2\nend\n",
            8, "the rows hold 3 nonzeros but the header says 4"},
        BadInput{"native nan", "x.osvp",
                 "osvp-instance 1\nname t\nrows 1\ncolumns 1\nnonzeros 1\nview_positions\n0 nan "
                 "0\ncoverage\n1 0\nend\n",
                 7, "expected a finite number for view position, found 'nan'"},
        BadInput{"native inf", "x.osvp",
                 "osvp-instance 1\nname t\nrows 1\ncolumns 1\nnonzeros 1\nelement_positions\n0 0 "
                 "inf\ncoverage\n1 0\nend\n",
                 7, "found 'inf'"},
        BadInput{"native unknown section", "x.osvp",
                 "osvp-instance 1\nname t\nrows 0\ncolumns 0\nnonzeros 0\nweights\nend\n", 6,
                 "unknown section 'weights'"},
        BadInput{"native missing end", "x.osvp",
                 "osvp-instance 1\nname t\nrows 1\ncolumns 1\nnonzeros 1\ncoverage\n1 0\n", 7,
                 "unexpected end of file"},
        BadInput{"native column out of range", "x.osvp",
                 "osvp-instance 1\nname t\nrows 1\ncolumns 2\nnonzeros 1\ncoverage\n1 2\nend\n", 7,
                 "column index 2 is out of range [0, 1]"},
        BadInput{"native unachievable demand", "x.osvp",
                 "osvp-instance 1\nname t\nrows 1\ncolumns 2\nnonzeros 1\ndemands\n2\ncoverage\n1 "
                 "0\nend\n",
                 0, "demands 2 but only 1 columns cover it"},
        BadInput{"native conflict with itself", "x.osvp",
                 "osvp-instance 1\nname t\nrows 0\ncolumns 2\nnonzeros 0\nconflicts 1\n1 1\nend\n",
                 7, "conflict of column 1 with itself"},
        BadInput{"native huge rows", "x.osvp", "osvp-instance 1\nname t\nrows 999999999999\n", 3,
                 "header claims"},
        BadInput{"mtx huge", "m.mtx",
                 "%%MatrixMarket matrix coordinate pattern general\n3 3 100000000\n1 1\n", 2,
                 "header claims 100000000 nonzeros"},
        // Memory guards: a header claiming 10^12 entries is rejected before any allocation.
        BadInput{
            "rail huge rows", "rail9.txt", "1000000000000 3\n1 1 1\n", 1,
            "header claims 1000000000000 rows, more than the rest of the file (9 bytes) can hold"},
        BadInput{"rail huge columns", "rail9.txt", "2 1000000000000\n1 1 1\n", 1,
                 "header claims 1000000000000 columns, more than the rest of the file (7 bytes) "
                 "can hold"},
        BadInput{
            "steiner huge rows", "data.9", "9 1000000000000\n1 2 3\n", 1,
            "header claims 1000000000000 rows, more than the rest of the file (7 bytes) can hold"},
        BadInput{"orlib huge columns", "scp.txt", "2 1000000000000\n1 1 1\n", 1,
                 "header claims 1000000000000 columns"},
        BadInput{"native huge nonzeros", "x.osvp",
                 "osvp-instance 1\nname t\nrows 1\ncolumns 1\nnonzeros 1000000000000\ncoverage\n1 "
                 "0\nend\n",
                 5,
                 "header claims 1000000000000 nonzeros, more than the rest of the file (18 bytes) "
                 "can hold"},
        BadInput{"native huge conflicts", "x.osvp",
                 "osvp-instance 1\nname t\nrows 0\ncolumns 2\nnonzeros 0\nconflicts "
                 "1000000000000\n0 1\nend\n",
                 6, "header claims 1000000000000 conflicts"},
        BadInput{"mtx huge rows", "m.mtx",
                 "%%MatrixMarket matrix coordinate pattern general\n1000000000000 3 1\n1 1\n", 2,
                 "the size line claims 1000000000000 rows, more than the limit"},
        BadInput{"mtx garbage", "m.mtx",
                 "%%MatrixMarket matrix coordinate pattern general\n2 2 1\nx y\n", 3,
                 "expected an integer for row index, found 'x'"},
        BadInput{
            "mtx truncated", "m.mtx",
            "%%MatrixMarket matrix coordinate pattern symmetric\n8 3 3\n2 1\n3 2\n", 4,
            "the size line claims 3 nonzeros but the file ends after 2 entries (truncated file?)"},
        BadInput{"mtx non-ascii", "m.mtx",
                 "%%MatrixMarket matrix coordinate pattern general\n2 2 1\n1 \xf6\n", 3,
                 "byte 0xF6 is not printable ASCII text"}),
    [](const ::testing::TestParamInfo<BadInput>& info) {
      std::string s = info.param.name;
      for (char& ch : s)
        if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
      return s;
    });

TEST(Readers, MissingFileAndDirectory) {
  TempDir dir;
  EXPECT_THROW(read_instance(dir.file("nope.txt")), InputError);
  try {
    read_instance(dir.path());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("is a directory"), std::string::npos);
  }
}

}  // namespace
}  // namespace osvp
