#include "marionette/formats/text.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "marionette/numerics/math.hpp"

namespace marionette {
namespace {

TEST(Text, ParseNumberIsStrict) {
  EXPECT_EQ(parse_number("1.5"), 1.5);
  EXPECT_EQ(parse_number("-2e-3"), -2e-3);
  EXPECT_EQ(parse_number("+4"), 4.0);
  for (const char* bad :
       {"", "abc", "1.5x", " 1", "1 ", "nan", "inf", "-inf", "1e400", "+-1", "--1", "0x10", "1,5"})
    EXPECT_FALSE(parse_number(bad).has_value()) << "'" << bad << "'";
}

TEST(Text, AnglesTakeDegrees) {
  EXPECT_DOUBLE_EQ(*parse_angle("90deg"), kPi / 2);
  EXPECT_DOUBLE_EQ(*parse_angle("-0.5"), -0.5);
  EXPECT_FALSE(parse_angle("deg").has_value());
  EXPECT_FALSE(parse_angle("90 deg").has_value());
}

TEST(Text, Counts) {
  EXPECT_EQ(parse_count("42"), 42);
  EXPECT_FALSE(parse_count("-1").has_value());
  EXPECT_FALSE(parse_count("1.0").has_value());
  EXPECT_FALSE(parse_count("99999999999").has_value());
}

TEST(Text, Lists) {
  EXPECT_EQ(*parse_number_list("1,2,3"), (std::vector<double>{1, 2, 3}));
  EXPECT_TRUE(parse_number_list("")->empty());
  EXPECT_FALSE(parse_number_list("1,,3").has_value());
  EXPECT_FALSE(parse_number_list("1,2,").has_value());
  EXPECT_FALSE(parse_number_list("1;2").has_value());
}

TEST(Text, Tokens) {
  const auto t = split_tokens("  center 0 1\t2  # a comment\r");
  ASSERT_EQ(t.size(), 4u);
  EXPECT_EQ(t[0], "center");
  EXPECT_EQ(t[3], "2");
  EXPECT_TRUE(split_tokens("# only a comment").empty());
}

TEST(Text, Utf8) {
  EXPECT_TRUE(is_valid_utf8("plain"));
  EXPECT_TRUE(is_valid_utf8("h\xc3\xa4nd"));  // "händ"
  EXPECT_FALSE(is_valid_utf8("bad\xff"));
  EXPECT_FALSE(is_valid_utf8("\xc3"));          // truncated
  EXPECT_FALSE(is_valid_utf8("\xc0\x80"));      // overlong NUL
  EXPECT_FALSE(is_valid_utf8("\xed\xa0\x80"));  // a UTF-16 surrogate
}

TEST(Text, FormatNumberRoundTrips) {
  for (double v : {0.1, 1.0 / 3.0, -2.5e-300, 1e300, kPi, 0.0, 123456789.125})
    EXPECT_EQ(*parse_number(format_number(v)), v) << format_number(v);
  EXPECT_EQ(format_number(0.5), "0.5");
}

}  // namespace
}  // namespace marionette
