// The regression label: every study of set.toml is run afresh and each of its
// errors and fitted rates compared with tests/baselines/ (regression_check.hpp).
// A failure prints every value, expected against observed.
#include <gtest/gtest.h>

#include <string>

#include "tests/regression/regression_check.hpp"

namespace {

using namespace sphconv::regression;

const std::string source_dir = SPHCONV_SOURCE_DIR;

class Regression : public ::testing::TestWithParam<Entry> {};

TEST_P(Regression, ErrorsAndRatesMatchTheBaseline) {
  const Entry& e = GetParam();
  Provenance p;
  const Measurement expected = read_baseline(source_dir + "/tests/baselines/" + e.name + ".toml", &p);
  const Tolerance tol = load_tolerance(source_dir + "/tests/baselines/tolerances.toml", e.name);
  const Comparison c = compare(expected, measure(source_dir, e), tol);
  EXPECT_EQ(c.failures, 0) << e.name << " (" << e.covers << "), baseline of commit " << p.commit << ", " << p.compiler
                           << ", " << p.date << "\n"
                           << c.report();
  EXPECT_GT(c.values, 10);  // the comparison saw the points and rates
}

std::string test_name(const ::testing::TestParamInfo<Entry>& info) {
  std::string n = info.param.name;
  for (char& ch : n)
    if (ch == '-') ch = '_';
  return n;
}

INSTANTIATE_TEST_SUITE_P(Set, Regression, ::testing::ValuesIn(load_set(source_dir + "/tests/regression/set.toml")),
                         test_name);

}  // namespace
