#include "cooker/import/gltf_source.h"

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <limits>
#include <system_error>

#include <nlohmann/json.hpp>

namespace glim::cook::detail {
namespace {

using nlohmann::json;

constexpr uint32_t kGlbMagic = 0x46546C67;  // "glTF"
constexpr uint32_t kChunkJson = 0x4E4F534A;
constexpr uint32_t kChunkBin = 0x004E4942;

uint32_t readU32(const uint8_t* p) {
  return uint32_t(p[0]) | uint32_t(p[1]) << 8 | uint32_t(p[2]) << 16 | uint32_t(p[3]) << 24;
}

void writeU32(std::vector<uint8_t>& out, uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(uint8_t(v >> (8 * i)));
}

struct Checker {
  const std::string& file;
  Error fail(const std::string& element, const std::string& what) const {
    return makeError(file + ": " + element + ": " + what);
  }
};

// An optional non-negative integer member; false when present but not one.
bool optionalIndex(const json& obj, const char* key, int64_t& out) {
  auto it = obj.find(key);
  if (it == obj.end()) return true;
  if (!it->is_number_unsigned() && !(it->is_number_integer() && it->get<int64_t>() >= 0)) return false;
  uint64_t v = it->get<uint64_t>();
  if (v > uint64_t(std::numeric_limits<int32_t>::max())) return false;
  out = int64_t(v);
  return true;
}

bool isDataUri(const std::string& uri) { return uri.rfind("data:", 0) == 0; }

Result<GltfSource> splitGlb(const uint8_t* data, size_t size, const Checker& c) {
  if (size < 20) return c.fail("GLB header", "truncated (" + std::to_string(size) + " bytes, a .glb needs at least 20)");
  if (readU32(data) != kGlbMagic) return c.fail("GLB header", "bad magic");
  if (readU32(data + 4) != 2) return c.fail("GLB header", "version " + std::to_string(readU32(data + 4)) + ", expected 2");
  const uint64_t length = readU32(data + 8);
  if (length > size)
    return c.fail("GLB header", "truncated: header says " + std::to_string(length) + " bytes, file has " + std::to_string(size));
  const uint64_t jsonLength = readU32(data + 12);
  if (readU32(data + 16) != kChunkJson) return c.fail("GLB chunk 0", "not a JSON chunk");
  if (20 + jsonLength > length)
    return c.fail("GLB chunk 0", "JSON chunk of " + std::to_string(jsonLength) + " bytes runs past the end of the file (truncated .glb?)");
  GltfSource src;
  src.binary = true;
  src.json.assign(reinterpret_cast<const char*>(data + 20), size_t(jsonLength));
  uint64_t at = (20 + jsonLength + 3) & ~uint64_t(3);
  if (at + 8 <= length) {
    const uint64_t binLength = readU32(data + at);
    if (readU32(data + at + 4) == kChunkBin) {
      if (at + 8 + binLength > length)
        return c.fail("GLB chunk 1", "BIN chunk of " + std::to_string(binLength) + " bytes runs past the end of the file (truncated .glb?)");
      src.bin.assign(data + at + 8, data + at + 8 + binLength);
    }
  }
  return src;
}

Status checkRequiredExtensions(const json& root, GltfSource& src, const Checker& c) {
  if (auto it = root.find("extensionsUsed"); it != root.end() && it->is_array())
    for (const auto& e : *it)
      if (e.is_string()) src.extensionsUsed.push_back(e.get<std::string>());
  auto it = root.find("extensionsRequired");
  if (it == root.end()) return {};
  if (!it->is_array()) return c.fail("/extensionsRequired", "not an array");
  for (size_t i = 0; i < it->size(); ++i) {
    const auto& e = (*it)[i];
    if (!e.is_string()) return c.fail("/extensionsRequired/" + std::to_string(i), "not a string");
    if (!isSupportedExtension(e.get<std::string>()))
      return c.fail("/extensionsRequired/" + std::to_string(i),
                    "required extension '" + e.get<std::string>() + "' is not supported by glim");
  }
  return {};
}

// Buffers: sizes tinygltf will copy, and external files that must exist whole.
Result<std::vector<uint64_t>> checkBuffers(const json& root, const GltfSource& src, const std::string& baseDir,
                                           const Checker& c) {
  std::vector<uint64_t> lengths;
  auto it = root.find("buffers");
  if (it == root.end()) return lengths;
  if (!it->is_array()) return c.fail("/buffers", "not an array");
  for (size_t i = 0; i < it->size(); ++i) {
    const json& b = (*it)[i];
    const std::string el = "buffer " + std::to_string(i);
    if (!b.is_object()) return c.fail(el, "not an object");
    auto len = b.find("byteLength");
    if (len == b.end() || !len->is_number_integer() || len->get<int64_t>() < 1)
      return c.fail(el, "byteLength missing or not a positive integer");
    const uint64_t byteLength = len->get<uint64_t>();
    auto uri = b.find("uri");
    if (uri == b.end()) {
      if (!src.binary) return c.fail(el, "no uri (only a .glb may store a buffer in its BIN chunk)");
      if (byteLength > src.bin.size())
        return c.fail(el, "byteLength " + std::to_string(byteLength) + " exceeds the GLB BIN chunk (" +
                              std::to_string(src.bin.size()) + " bytes; truncated .glb?)");
    } else {
      if (!uri->is_string()) return c.fail(el, "uri is not a string");
      const std::string u = uri->get<std::string>();
      if (!isDataUri(u)) {
        if (baseDir.empty()) return c.fail(el, "external file '" + u + "' not allowed when importing from memory");
        std::error_code ec;
        const auto path = std::filesystem::path(baseDir) / decodeUri(u);
        const auto fileSize = std::filesystem::file_size(path, ec);
        if (ec) return c.fail(el, "cannot read '" + u + "': " + ec.message());
        if (fileSize < byteLength)
          return c.fail(el, "'" + u + "' is truncated: " + std::to_string(fileSize) + " bytes, byteLength says " +
                                std::to_string(byteLength));
      }
    }
    lengths.push_back(byteLength);
  }
  return lengths;
}

Status checkBufferViews(const json& root, const std::vector<uint64_t>& bufferLengths, size_t& count,
                        const Checker& c) {
  auto it = root.find("bufferViews");
  count = 0;
  if (it == root.end()) return {};
  if (!it->is_array()) return c.fail("/bufferViews", "not an array");
  for (size_t i = 0; i < it->size(); ++i) {
    const json& v = (*it)[i];
    const std::string el = "bufferView " + std::to_string(i);
    if (!v.is_object()) return c.fail(el, "not an object");
    int64_t buffer = -1, offset = 0, length = -1, stride = 0;
    if (!optionalIndex(v, "buffer", buffer) || buffer < 0) return c.fail(el, "buffer missing or not an index");
    if (size_t(buffer) >= bufferLengths.size()) return c.fail(el, "buffer " + std::to_string(buffer) + " does not exist");
    if (!optionalIndex(v, "byteOffset", offset)) return c.fail(el, "byteOffset is not a non-negative integer");
    if (!optionalIndex(v, "byteLength", length) || length < 1) return c.fail(el, "byteLength missing or not a positive integer");
    if (!optionalIndex(v, "byteStride", stride) || (v.contains("byteStride") && (stride < 4 || stride > 252 || stride % 4)))
      return c.fail(el, "byteStride must be a multiple of 4 in [4, 252]");
    if (uint64_t(offset) + uint64_t(length) > bufferLengths[size_t(buffer)])
      return c.fail(el, "byteOffset " + std::to_string(offset) + " + byteLength " + std::to_string(length) +
                            " past the end of buffer " + std::to_string(buffer) + " (" +
                            std::to_string(bufferLengths[size_t(buffer)]) + " bytes)");
  }
  count = it->size();
  return {};
}

Status checkImages(const json& root, size_t viewCount, const Checker& c) {
  auto it = root.find("images");
  if (it == root.end() || !it->is_array()) return {};
  for (size_t i = 0; i < it->size(); ++i) {
    const json& im = (*it)[i];
    if (!im.is_object()) continue;  // tinygltf reports it
    int64_t view = -1;
    if (!optionalIndex(im, "bufferView", view)) return c.fail("image " + std::to_string(i), "bufferView is not an index");
    if (view >= 0 && size_t(view) >= viewCount)
      return c.fail("image " + std::to_string(i), "bufferView " + std::to_string(view) + " does not exist");
  }
  return {};
}

// Moves each primitive's Draco object (and its "indices") out of the JSON.
Status takeDracoExtensions(json& root, size_t viewCount, GltfSource& src, const Checker& c) {
  auto meshes = root.find("meshes");
  if (meshes == root.end() || !meshes->is_array()) return {};
  for (size_t m = 0; m < meshes->size(); ++m) {
    json& mesh = (*meshes)[m];
    if (!mesh.is_object() || !mesh.contains("primitives") || !mesh["primitives"].is_array()) continue;
    json& prims = mesh["primitives"];
    for (size_t p = 0; p < prims.size(); ++p) {
      json& prim = prims[p];
      if (!prim.is_object() || !prim.contains("extensions") || !prim["extensions"].is_object()) continue;
      json& exts = prim["extensions"];
      auto d = exts.find("KHR_draco_mesh_compression");
      if (d == exts.end()) continue;
      const std::string el = "mesh " + std::to_string(m) + " primitive " + std::to_string(p) + " KHR_draco_mesh_compression";
      if (!d->is_object()) return c.fail(el, "not an object");
      DracoExtension ext;
      int64_t view = -1;
      if (!optionalIndex(*d, "bufferView", view) || view < 0) return c.fail(el, "bufferView missing or not an index");
      if (size_t(view) >= viewCount) return c.fail(el, "bufferView " + std::to_string(view) + " does not exist");
      ext.bufferView = int(view);
      auto attrs = d->find("attributes");
      if (attrs == d->end() || !attrs->is_object()) return c.fail(el, "attributes missing or not an object");
      for (auto a = attrs->begin(); a != attrs->end(); ++a) {
        if (!a->is_number_integer() || a->get<int64_t>() < 0 || a->get<int64_t>() > std::numeric_limits<int32_t>::max())
          return c.fail(el, "attribute " + a.key() + " is not a Draco attribute id");
        ext.attributes[a.key()] = int(a->get<int64_t>());
      }
      int64_t indices = -1;
      if (!optionalIndex(prim, "indices", indices)) return c.fail("mesh " + std::to_string(m) + " primitive " + std::to_string(p), "indices is not an index");
      ext.indices = int(indices);
      prim.erase("indices");
      exts.erase("KHR_draco_mesh_compression");
      src.draco[{int(m), int(p)}] = std::move(ext);
    }
  }
  return {};
}

}  // namespace

bool isSupportedExtension(const std::string& name) {
  static const char* const kSupported[] = {"KHR_draco_mesh_compression", "KHR_lights_punctual",
                                           "KHR_materials_emissive_strength", "KHR_texture_transform"};
  return std::any_of(std::begin(kSupported), std::end(kSupported), [&](const char* s) { return name == s; });
}

std::string decodeUri(const std::string& uri) {
  auto hex = [](char ch) -> int {
    if (ch >= '0' && ch <= '9') return ch - '0';
    if (ch >= 'a' && ch <= 'f') return ch - 'a' + 10;
    if (ch >= 'A' && ch <= 'F') return ch - 'A' + 10;
    return -1;
  };
  std::string out;
  for (size_t i = 0; i < uri.size(); ++i) {
    if (uri[i] == '%' && i + 2 < uri.size() && hex(uri[i + 1]) >= 0 && hex(uri[i + 2]) >= 0) {
      out.push_back(char(hex(uri[i + 1]) * 16 + hex(uri[i + 2])));
      i += 2;
    } else {
      out.push_back(uri[i]);
    }
  }
  return out;
}

std::vector<uint8_t> makeGlb(const std::string& jsonText, const std::vector<uint8_t>& bin) {
  const size_t jsonPadded = (jsonText.size() + 3) & ~size_t(3);
  const size_t binPadded = (bin.size() + 3) & ~size_t(3);
  std::vector<uint8_t> out;
  out.reserve(28 + jsonPadded + binPadded);
  writeU32(out, kGlbMagic);
  writeU32(out, 2);
  writeU32(out, uint32_t(20 + jsonPadded + (bin.empty() ? 0 : 8 + binPadded)));
  writeU32(out, uint32_t(jsonPadded));
  writeU32(out, kChunkJson);
  out.insert(out.end(), jsonText.begin(), jsonText.end());
  out.resize(20 + jsonPadded, ' ');
  if (!bin.empty()) {
    writeU32(out, uint32_t(binPadded));
    writeU32(out, kChunkBin);
    out.insert(out.end(), bin.begin(), bin.end());
    out.resize(28 + jsonPadded + binPadded, 0);
  }
  return out;
}

Result<GltfSource> readGltfSource(const uint8_t* data, size_t size, const std::string& file,
                                  const std::string& baseDir) {
  const Checker c{file};
  // tinygltf takes lengths as unsigned int; no level comes near this.
  if (size > (size_t(1) << 31)) return c.fail("file", "larger than 2 GiB");
  GltfSource src;
  if (size >= 4 && readU32(data) == kGlbMagic) {
    auto glb = splitGlb(data, size, c);
    if (!glb) return glb.error();
    src = std::move(glb.value());
  } else {
    src.json.assign(reinterpret_cast<const char*>(data), size);
  }
  json root = json::parse(src.json, nullptr, /*allow_exceptions=*/false);
  if (root.is_discarded()) return c.fail("JSON", "not valid JSON");
  if (!root.is_object()) return c.fail("JSON", "the top level is not an object");

  if (auto s = checkRequiredExtensions(root, src, c); !s) return s.error();
  auto lengths = checkBuffers(root, src, baseDir, c);
  if (!lengths) return lengths.error();
  size_t viewCount = 0;
  if (auto s = checkBufferViews(root, lengths.value(), viewCount, c); !s) return s.error();
  if (auto s = checkImages(root, viewCount, c); !s) return s.error();
  if (auto s = takeDracoExtensions(root, viewCount, src, c); !s) return s.error();
  if (!src.draco.empty()) src.json = root.dump(-1, ' ', false, json::error_handler_t::replace);
  return src;
}

}  // namespace glim::cook::detail
