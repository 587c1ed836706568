// The data root of the optional data (analysis/environment/data_root.hpp) and the repository's own
// test data.
#include "analysis/environment/data_root.hpp"

#include <gtest/gtest.h>
#include <stdlib.h>

#include <string>

#include "instances/base/error.hpp"
#include "tests/test_support.hpp"

namespace osvp {
namespace {

TEST(DataRoot, MissingFileNamesItAndWhereToGetIt) {
  testing::TempDir dir;
  ASSERT_EQ(::setenv("OSVP_DATA", dir.path().c_str(), 1), 0);
  EXPECT_EQ(data_root(), dir.path());
  try {
    (void)data_file("reference/hemisphere/144.txt");
    FAIL() << "expected an error";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(dir.path() + "/reference/hemisphere/144.txt"), std::string::npos) << m;
    EXPECT_NE(m.find("DM-OSVP"), std::string::npos) << m;
    EXPECT_NE(m.find("--views N"), std::string::npos) << m;
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
  }
  EXPECT_THROW((void)data_file("benchmarks/orlib/scp41.txt"), InputError);
  testing::write_text(dir.file("present.txt"), "x");
  EXPECT_EQ(data_file("present.txt"), dir.file("present.txt"));
  ::unsetenv("OSVP_DATA");
}

TEST(DataRoot, TestDataIsInTheRepository) {
  // Every instance of the tests' known-optima table is vendored, and a missing one fails at once.
  for (const auto& k : testing::known_optima())
    EXPECT_NO_THROW((void)testing::data_path("benchmarks/" + k.file)) << k.name;
  EXPECT_GE(testing::known_optima().size(), 20u);
  EXPECT_THROW((void)testing::data_path("benchmarks/orlib/scpnrh5.txt"), std::runtime_error);
}

}  // namespace
}  // namespace osvp
