// Option value checks: NaN, infinities and out-of-range values are refused
// with a message that prints numbers the way a person writes them.
#include <gtest/gtest.h>

#include "core/load/cli_checks.h"

namespace pddl::cli {
namespace {

// The message of CLI11 for `--opt VALUE` checked by `check`, or "" if accepted.
std::string message(const CLI::Validator& check, const std::string& value) {
  CLI::App app;
  double d = 0;
  app.add_option("--opt", d)->check(check);
  std::vector<std::string> args = {"--opt", value};
  std::reverse(args.begin(), args.end());
  try {
    app.parse(args);
  } catch (const CLI::ParseError& e) {
    return e.what();
  }
  return "";
}

TEST(CliChecks, PositiveRefusesNanInfinityZeroAndNegative) {
  EXPECT_EQ(message(positive(), "nan"), "--opt: must be a number > 0, not 'nan'");
  EXPECT_EQ(message(positive(), "inf"), "--opt: must be a number > 0, not 'inf'");
  EXPECT_EQ(message(positive(), "0"), "--opt: must be a number > 0, not '0'");
  EXPECT_EQ(message(positive(), "-1"), "--opt: must be a number > 0, not '-1'");
  EXPECT_EQ(message(positive(), "1e-300"), "");
  EXPECT_EQ(message(positive(), "2.5"), "");
}

TEST(CliChecks, NonNegativeAcceptsZero) {
  EXPECT_EQ(message(non_negative(), "0"), "");
  EXPECT_EQ(message(non_negative(), "-0.5"), "--opt: must be a number >= 0, not '-0.5'");
  EXPECT_EQ(message(non_negative(), "1e999"), "--opt: must be a number >= 0, not '1e999'");
}

TEST(CliChecks, RangesPrintReadableNumbers) {
  EXPECT_EQ(message(number_in(1e-9, 1e9), "1e-12"), "--opt: must be a number from 1e-09 to 1e+09, not '1e-12'");
  EXPECT_EQ(message(time_limit(), "nan"), "--opt: must be a number > 0 and <= 1e+09, not 'nan'");
  EXPECT_EQ(readable(1.7976931348623157e308), "1.79769e+308");
}

TEST(CliChecks, CountsAreWholeNumbersInRange) {
  EXPECT_EQ(message(count_in(0, 30), "-1"), "--opt: must be a whole number from 0 to 30, not '-1'");
  EXPECT_EQ(message(count_in(0, 30), "2.5"), "--opt: must be a whole number from 0 to 30, not '2.5'");
  EXPECT_EQ(message(count_in(0, 30), "31"), "--opt: must be a whole number from 0 to 30, not '31'");
  EXPECT_EQ(message(count_in(0, 30), "4"), "");
}

TEST(CliChecks, AHugeValueIsEchoedCut) {
  std::string huge(100000, '9');
  EXPECT_EQ(message(positive(), "x" + huge), "--opt: must be a number > 0, not 'x" + huge.substr(0, 31) + "...'");
}

}  // namespace
}  // namespace pddl::cli
