// The strict JSON reader, checked against nlohmann/json (an independent parser) on documents it
// must accept, and on what RFC 8259 refuses.
#include "marionette/formats/json_reader.hpp"

#include <gtest/gtest.h>

#include <string>

#include "json.hpp"

namespace marionette {
namespace {

// The reader's tree against nlohmann's, value by value.
void expect_same(const JsonValue& ours, const test::Json& theirs) {
  switch (ours.type) {
    case JsonValue::Type::kNull:
      EXPECT_TRUE(theirs.is_null());
      break;
    case JsonValue::Type::kBool:
      ASSERT_TRUE(theirs.is_boolean());
      EXPECT_EQ(ours.boolean, theirs.get<bool>());
      break;
    case JsonValue::Type::kNumber:
      ASSERT_TRUE(theirs.is_number());
      EXPECT_EQ(ours.number, theirs.get<double>());
      break;
    case JsonValue::Type::kString:
      ASSERT_TRUE(theirs.is_string());
      EXPECT_EQ(ours.string, theirs.get<std::string>());
      break;
    case JsonValue::Type::kArray:
      ASSERT_TRUE(theirs.is_array());
      ASSERT_EQ(ours.items.size(), theirs.size());
      for (std::size_t i = 0; i < ours.items.size(); ++i) expect_same(ours.items[i], theirs[i]);
      break;
    case JsonValue::Type::kObject:
      ASSERT_TRUE(theirs.is_object());
      ASSERT_EQ(ours.members.size(), theirs.size());
      for (const auto& [key, value] : ours.members) expect_same(value, theirs.at(key));
      break;
  }
}

TEST(JsonReader, AgreesWithNlohmannOnValidDocuments) {
  const char* docs[] = {
      "null",
      " true ",
      "false",
      "0",
      "-0.5",
      "1e-320",
      "123456789.125e3",
      "-1.7976931348623157e308",
      R"("a\"b\\c\/d\b\f\n\r\t")",
      R"("\u00e9\u4e2d\ud83d\ude00")",
      "\"caf\xc3\xa9\"",
      "[]",
      "{}",
      R"({"pins": [{"link": "tool0", "point": [0, 0, 0], "target": [0.4, -0.2, 1e-3]}],
          "q0": [0.1, -2, 3.5], "hold": ["a", "b.x"], "tip": "tool0", "nested": {"x": [[], {}]}})",
  };
  for (const char* doc : docs) {
    SCOPED_TRACE(doc);
    Result<JsonValue> ours = parse_json(doc);
    ASSERT_TRUE(ours) << ours.error();
    const auto theirs = test::parse_json(doc);
    ASSERT_TRUE(theirs.has_value());
    expect_same(*ours, *theirs);
  }
}

TEST(JsonReader, RefusesWhatRfc8259Refuses) {
  const std::pair<const char*, const char*> bad[] = {
      {"", "column 1: expected a value, got the end"},
      {"NaN", "column 1: expected a value"},
      {"[1, 2,]", "column 7: expected a value"},
      {"{\"a\": 1,}", "column 9: expected a key in quotes"},
      {"01", "column 2: expected the end of the document"},
      {"1.", "column 3: expected a digit after '.'"},
      {"-", "column 2: expected a digit"},
      {"1e400", "column 1: the number 1e400 is not a finite double"},
      {"\"tab\there\"", "column 5: a control character in a string (escape it)"},
      {"\"\\ud800\"", "column 8: expected the low half of a surrogate pair"},
      {"\"\\x41\"", "column 3: unknown escape \\x"},
      {"\"open", "column 6: the string does not end (expected '\"')"},
      {"[1] [2]", "column 5: expected the end of the document"},
      {"{\"a\" 1}", "column 6: expected ':' after the key"},
      {"// comment\n1", "column 1: expected a value"},
  };
  for (const auto& [doc, message] : bad) {
    SCOPED_TRACE(doc);
    Result<JsonValue> r = parse_json(doc);
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().substr(0, std::string(message).size()), message) << r.error();
    EXPECT_FALSE(test::parse_json(doc).has_value());  // nlohmann refuses them too
  }
  // stricter than RFC 8259 (keys SHOULD be unique) and than nlohmann, which keeps the last:
  // a duplicate key is refused, so a problem cannot say two things at once
  Result<JsonValue> r = parse_json(R"({"a": 1, "a": 2})");
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error(), "column 10: duplicate key 'a'");
}

TEST(JsonReader, NestingIsBounded) {
  // kMaxJsonDepth levels parse; one more is refused (the reader recurses per level)
  const std::string ok = std::string(kMaxJsonDepth, '[') + std::string(kMaxJsonDepth, ']');
  EXPECT_TRUE(parse_json(ok));
  const std::string deep =
      std::string(kMaxJsonDepth + 1, '[') + std::string(kMaxJsonDepth + 1, ']');
  Result<JsonValue> r = parse_json(deep);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().find("nested deeper than 64 levels"), std::string::npos) << r.error();
  // a million brackets do not overflow the stack
  EXPECT_FALSE(parse_json(std::string(1000000, '[')));
}

TEST(JsonReader, FindLooksUpMembers) {
  Result<JsonValue> r = parse_json(R"({"a": 1, "b": [true]})");
  ASSERT_TRUE(r);
  ASSERT_NE(r->find("b"), nullptr);
  EXPECT_EQ(r->find("b")->items.at(0).boolean, true);
  EXPECT_EQ(r->find("c"), nullptr);
  EXPECT_EQ(r->find("a")->find("x"), nullptr);  // not an object
}

}  // namespace
}  // namespace marionette
