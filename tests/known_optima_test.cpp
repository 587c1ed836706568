// instances/formats/known_optima: the table the tests and the benchmarks read their optima from.
#include <gtest/gtest.h>

#include <string>

#include "instances/base/error.hpp"
#include "instances/formats/known_optima.hpp"
#include "tests/test_support.hpp"

namespace osvp {
namespace {

std::string error_of(const std::string& text) {
  try {
    parse_known_optima("t.tsv", text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(KnownOptima, ReadsTheRepositoryTable) {
  const std::vector<KnownOptimum> table = testing::known_optima();
  ASSERT_FALSE(table.empty());
  EXPECT_EQ(table.front().name, "scp41");
  EXPECT_EQ(table.front().file, "orlib/scp41.txt");
  EXPECT_EQ(table.front().kind, "weighted");
  EXPECT_EQ(table.front().best, 429);  // OR-Library's published optimum of scp41
  EXPECT_TRUE(table.front().proven);
}

TEST(KnownOptima, ParsesFieldsAndRefusesMalformedLines) {
  const auto t = parse_known_optima(
      "t.tsv",
      "instance\tfile\tkind\tbest\tstatus\na\tx/a.txt\tunicost\t12.5\tBEST\n\nb f k 3 OPT\n");
  ASSERT_EQ(t.size(), 2U);
  EXPECT_EQ(t[0].best, 12.5);
  EXPECT_FALSE(t[0].proven);
  EXPECT_EQ(t[1].name, "b");
  EXPECT_TRUE(t[1].proven);
  EXPECT_EQ(error_of("header\na f k 3\n"),
            "t.tsv:2: expected 5 fields (instance, file, format_and_costs, best_objective, "
            "status), got 4");
  EXPECT_EQ(error_of("header\na f k 3 OPT\nb f k nan OPT\n"),
            "t.tsv:3: best_objective 'nan' is not a finite number");
  const testing::TempDir dir;
  EXPECT_THROW(read_known_optima(dir.file("known-optima.tsv")), InputError);  // no such file
}

}  // namespace
}  // namespace osvp
