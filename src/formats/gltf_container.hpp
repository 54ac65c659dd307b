// Inside the glTF writer (gltf_export.hpp): the binary buffer its accessors point into, and the
// two ways of packing a document with its buffer (a .glb container, a .gltf with a data: URI).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "marionette/formats/json_writer.hpp"

namespace marionette::gltf {

// glTF's numbers for component types and buffer view targets.
constexpr int kUnsignedByte = 5121, kUnsignedShort = 5123, kUnsignedInt = 5125, kFloat = 5126;
constexpr int kArrayBuffer = 34962, kElementArrayBuffer = 34963, kNoTarget = 0;

struct Accessor {
  int view = 0;
  int component = kFloat;
  std::size_t count = 0;
  const char* type = "SCALAR";   // SCALAR, VEC3, VEC4, MAT4
  std::vector<double> min, max;  // written when not empty
};

// The buffer, its views and the accessors on them, in the order added.
class Buffer {
 public:
  // Appends `bytes` bytes on a 4-byte boundary as a new view; returns the view's index.
  int add_view(const void* data, std::size_t bytes, int target);
  // A view and an accessor over floats (`width` per element); returns the accessor's index.
  int add_floats(const std::vector<float>& values, int width, const char* type, int target,
                 bool with_bounds);
  // An accessor of unsigned integers (the smallest of byte/short/int that holds them for
  // joints; short or int for indices).
  int add_indices(const std::vector<std::uint32_t>& values, int target, int width, const char* type,
                  bool allow_bytes);

  const std::string& bytes() const { return bytes_; }
  // "bufferViews" and "accessors", written into an open object.
  void write_views_and_accessors(JsonWriter& json) const;

 private:
  struct View {
    std::size_t offset = 0, length = 0;
    int target = kNoTarget;
  };
  std::string bytes_;
  std::vector<View> views_;
  std::vector<Accessor> accessors_;
};

// A .glb: the 12-byte header, the JSON chunk (padded with spaces) and the BIN chunk (zeros).
std::string pack_glb(const std::string& json, const std::string& bin);

// The buffer as a data: URI (base64).
std::string data_uri(const std::string& bin);

}  // namespace marionette::gltf
