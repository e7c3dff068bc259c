// The JSON writer of summary.json, provenance.json and bench (lib/harness/json.hpp):
// every double reads back bitwise (the hand-written writer before it used
// %.17g, which round-trips; this one must not do worse), non-finite numbers
// are null, members keep the order they were set in, and an invalid UTF-8
// byte does not fail the write.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <random>

#include "lib/harness/json.hpp"

namespace sphconv {
namespace {

TEST(Json, EveryDoubleReadsBackBitwise) {
  std::vector<double> values{0.1, 1.0 / 3.0, -0.0, 5e-324, 2.2250738585072014e-308, 1.7976931348623157e308,
                             0.10000000000000001, 9007199254740993.0, 1e23, 0.3, 2.0 / 3.0 * 1e-10};
  std::mt19937_64 bits(12345);
  while (values.size() < 100000) {  // random bit patterns: every exponent and mantissa
    const double v = std::bit_cast<double>(bits());
    if (std::isfinite(v)) values.push_back(v);
  }
  std::size_t longest = 0;
  for (double v : values) {
    const std::string text = json_text(Json(v), -1);
    // strtod (an independent reader) and nlohmann's own parser.
    const double by_strtod = std::strtod(text.c_str(), nullptr);
    const double by_parse = Json::parse(text).get<double>();
    ASSERT_EQ(std::bit_cast<std::uint64_t>(by_strtod), std::bit_cast<std::uint64_t>(v)) << text;
    ASSERT_EQ(std::bit_cast<std::uint64_t>(by_parse), std::bit_cast<std::uint64_t>(v)) << text;
    // Significant digits: those of the mantissa without leading and trailing zeros.
    std::string digits;
    for (char c : text.substr(0, text.find_first_of("eE")))
      if (c >= '0' && c <= '9') digits += c;
    digits.erase(0, digits.find_first_not_of('0'));
    digits.erase(digits.find_last_not_of('0') + 1);
    longest = std::max(longest, digits.size());
  }
  EXPECT_LE(longest, 17u);
}

TEST(Json, NonFiniteNumbersAreNull) {
  Json o;
  o["nan"] = std::numeric_limits<double>::quiet_NaN();
  o["inf"] = -std::numeric_limits<double>::infinity();
  EXPECT_EQ(json_text(o, -1), "{\"nan\":null,\"inf\":null}");
}

TEST(Json, MembersKeepTheirOrderAndIndentIsTwoSpaces) {
  Json o;
  o["zeta"] = 1;
  o["alpha"] = "a";
  o["mid"] = Json{{"b", true}};
  EXPECT_EQ(json_text(o), "{\n  \"zeta\": 1,\n  \"alpha\": \"a\",\n  \"mid\": {\n    \"b\": true\n  }\n}");
}

TEST(Json, InvalidUtf8IsReplacedNotThrown) {
  Json o;
  o["file"] = std::string("a\xff.toml");
  std::string text;
  ASSERT_NO_THROW(text = json_text(o, -1));
  EXPECT_EQ(text, "{\"file\":\"a\xef\xbf\xbd.toml\"}");
}

}  // namespace
}  // namespace sphconv
