// The glTF writer's buffer and packing (gltf_container.hpp).
#include "gltf_container.hpp"

#include <algorithm>
#include <cstring>
#include <limits>

namespace marionette::gltf {
namespace {

void pad(std::string& s, std::size_t alignment, char with) {
  while (s.size() % alignment) s.push_back(with);
}

void put_u32(std::string& s, std::uint32_t v) {
  for (int b = 0; b < 4; ++b) s.push_back(static_cast<char>((v >> (8 * b)) & 0xff));
}

}  // namespace

int Buffer::add_view(const void* data, std::size_t bytes, int target) {
  pad(bytes_, 4, '\0');
  View v{bytes_.size(), bytes, target};
  bytes_.append(static_cast<const char*>(data), bytes);
  views_.push_back(v);
  return static_cast<int>(views_.size() - 1);
}

int Buffer::add_floats(const std::vector<float>& values, int width, const char* type, int target,
                       bool with_bounds) {
  Accessor a;
  a.view = add_view(values.data(), values.size() * sizeof(float), target);
  a.component = kFloat;
  a.count = values.size() / static_cast<std::size_t>(width);
  a.type = type;
  if (with_bounds && a.count > 0) {
    a.min.assign(static_cast<std::size_t>(width), std::numeric_limits<double>::infinity());
    a.max.assign(static_cast<std::size_t>(width), -std::numeric_limits<double>::infinity());
    for (std::size_t i = 0; i < values.size(); ++i) {
      const std::size_t c = i % static_cast<std::size_t>(width);
      a.min[c] = std::min(a.min[c], static_cast<double>(values[i]));
      a.max[c] = std::max(a.max[c], static_cast<double>(values[i]));
    }
  }
  accessors_.push_back(a);
  return static_cast<int>(accessors_.size() - 1);
}

int Buffer::add_indices(const std::vector<std::uint32_t>& values, int target, int width,
                        const char* type, bool allow_bytes) {
  const std::uint32_t largest =
      values.empty() ? 0 : *std::max_element(values.begin(), values.end());
  Accessor a;
  a.count = values.size() / static_cast<std::size_t>(width);
  a.type = type;
  if (allow_bytes && largest <= 0xff) {
    std::vector<std::uint8_t> v(values.begin(), values.end());
    a.component = kUnsignedByte;
    a.view = add_view(v.data(), v.size(), target);
  } else if (largest < 0xffff) {
    std::vector<std::uint16_t> v(values.begin(), values.end());
    a.component = kUnsignedShort;
    a.view = add_view(v.data(), v.size() * sizeof(std::uint16_t), target);
  } else {
    a.component = kUnsignedInt;
    a.view = add_view(values.data(), values.size() * sizeof(std::uint32_t), target);
  }
  accessors_.push_back(a);
  return static_cast<int>(accessors_.size() - 1);
}

void Buffer::write_views_and_accessors(JsonWriter& json) const {
  json.key("bufferViews").begin_array();
  for (const View& v : views_) {
    json.begin_object().key("buffer").value(0);
    json.key("byteOffset").value(static_cast<double>(v.offset));
    json.key("byteLength").value(static_cast<double>(v.length));
    if (v.target != kNoTarget) json.key("target").value(v.target);
    json.end_object();
  }
  json.end_array().key("accessors").begin_array();
  for (const Accessor& a : accessors_) {
    json.begin_object().key("bufferView").value(a.view).key("componentType").value(a.component);
    json.key("count").value(static_cast<double>(a.count)).key("type").value(a.type);
    if (!a.min.empty()) json.key("min").numbers(a.min).key("max").numbers(a.max);
    json.end_object();
  }
  json.end_array();
}

std::string pack_glb(const std::string& json, const std::string& bin) {
  std::string j = json, b = bin;
  pad(j, 4, ' ');
  pad(b, 4, '\0');
  std::string out;
  const std::size_t total = 12 + 8 + j.size() + (b.empty() ? 0 : 8 + b.size());
  out.reserve(total);
  put_u32(out, 0x46546C67);  // "glTF"
  put_u32(out, 2);
  put_u32(out, static_cast<std::uint32_t>(total));
  put_u32(out, static_cast<std::uint32_t>(j.size()));
  put_u32(out, 0x4E4F534A);  // "JSON"
  out += j;
  if (!b.empty()) {
    put_u32(out, static_cast<std::uint32_t>(b.size()));
    put_u32(out, 0x004E4942);  // "BIN\0"
    out += b;
  }
  return out;
}

std::string data_uri(const std::string& bin) {
  static const char* const kAlphabet =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out = "data:application/octet-stream;base64,";
  out.reserve(out.size() + 4 * ((bin.size() + 2) / 3));
  for (std::size_t i = 0; i < bin.size(); i += 3) {
    const std::uint32_t b0 = static_cast<unsigned char>(bin[i]);
    const std::uint32_t b1 = i + 1 < bin.size() ? static_cast<unsigned char>(bin[i + 1]) : 0;
    const std::uint32_t b2 = i + 2 < bin.size() ? static_cast<unsigned char>(bin[i + 2]) : 0;
    const std::uint32_t v = (b0 << 16) | (b1 << 8) | b2;
    out.push_back(kAlphabet[(v >> 18) & 63]);
    out.push_back(kAlphabet[(v >> 12) & 63]);
    out.push_back(i + 1 < bin.size() ? kAlphabet[(v >> 6) & 63] : '=');
    out.push_back(i + 2 < bin.size() ? kAlphabet[v & 63] : '=');
  }
  return out;
}

}  // namespace marionette::gltf
