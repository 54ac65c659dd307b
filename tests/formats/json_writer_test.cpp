#include "marionette/formats/json_writer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "json.hpp"

namespace marionette {
namespace {

TEST(JsonWriter, NumbersReadBackExactlyThroughAnIndependentParser) {
  const double values[] = {0.0, -0.0, 1.0, -2.5e-3, 0.1, 1.0 / 3.0, 1e9, -1e9, 5e-324, 1.7e308};
  JsonWriter j;
  j.begin_object().key("values").numbers(values).key("n").value(7).key("ok").value(true);
  j.key("name").value("a \"quoted\"\tname\n").key("parent").null().end_object();
  const Result<std::string> text = j.text();
  ASSERT_TRUE(text.ok()) << text.error();
  const std::optional<test::Json> doc = test::parse_json(*text);
  ASSERT_TRUE(doc) << *text;
  const std::vector<double> back = doc->at("values").get<std::vector<double>>();
  ASSERT_EQ(back.size(), std::size(values));
  for (std::size_t i = 0; i < back.size(); ++i) EXPECT_EQ(back[i], values[i]) << i;
  EXPECT_EQ(doc->at("n").get<int>(), 7);
  EXPECT_TRUE(doc->at("ok").get<bool>());
  EXPECT_EQ(doc->at("name").get<std::string>(), "a \"quoted\"\tname\n");
  EXPECT_TRUE(doc->at("parent").is_null());  // null only where asked for
}

TEST(JsonWriter, ANonFiniteNumberIsAnErrorNeverNull) {
  // JSON has no infinity or NaN: the writer used to print null, which read as "no residual"
  for (const double bad : {std::numeric_limits<double>::infinity(),
                           -std::numeric_limits<double>::infinity(), std::nan("")}) {
    JsonWriter j;
    j.begin_object().key("q").numbers(std::vector<double>{1.0, 2.0});
    j.key("residual").value(bad).key("time_us").value(3.0).end_object();
    EXPECT_FALSE(j.finite());
    const Result<std::string> text = j.text();
    ASSERT_FALSE(text.ok());
    const std::string shown = std::isnan(bad) ? "nan" : bad > 0 ? "inf" : "-inf";
    EXPECT_EQ(text.error(), "JSON: 'residual' is " + shown + ", not a finite number");
    EXPECT_EQ(j.str().find("null"), std::string::npos) << j.str();
    // and what was written so far is not JSON either, so it cannot pass for a document
    EXPECT_FALSE(test::parse_json(j.str()).has_value()) << j.str();
  }
  // in an array, the error names the array's key
  JsonWriter a;
  a.begin_object().key("target").numbers(std::vector<double>{0.0, NAN, 0.0}).end_object();
  EXPECT_EQ(a.text().error(), "JSON: 'target' is nan, not a finite number");
}

}  // namespace
}  // namespace marionette
