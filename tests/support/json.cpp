#include "json.hpp"

namespace marionette::test {

std::optional<Json> parse_json(std::string_view text) {
  Json doc = Json::parse(text.begin(), text.end(), nullptr, /*allow_exceptions=*/false);
  if (doc.is_discarded()) return std::nullopt;
  return doc;
}

}  // namespace marionette::test
