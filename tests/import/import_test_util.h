// Helpers for the importer tests: a temporary folder per test, small glTF
// documents built as JSON, and running glimcook.
#pragma once

#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "cooker/import/import.h"

namespace glim::test {

using nlohmann::json;

inline std::string sharedAsset(const std::string& rel) { return std::string(GLIM_SHARED_DIR) + "/assets/" + rel; }

#define GLIM_REQUIRE_ASSET(path)                                                       \
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "shared asset not found: " << (path)

// A folder under the system temp dir, removed when the test ends.
class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = std::filesystem::temp_directory_path() /
            ("glim-import-" + std::string(info->test_suite_name()) + "-" + info->name() + "-" + std::to_string(::getpid()));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() { std::filesystem::remove_all(path_); }
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(file(name), std::ios::binary) << text;
    return file(name);
  }
  std::string write(const std::string& name, const std::vector<uint8_t>& bytes) const {
    std::ofstream(file(name), std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
    return file(name);
  }
  std::string writeJson(const std::string& name, const json& doc) const { return write(name, doc.dump()); }

 private:
  std::filesystem::path path_;
};

template <class T>
void append(std::vector<uint8_t>& out, const std::vector<T>& values) {
  const size_t at = out.size();
  out.resize(at + values.size() * sizeof(T));
  std::memcpy(out.data() + at, values.data(), values.size() * sizeof(T));
}

// A unit quad (4 vertices, 2 triangles) in the XY plane with TEXCOORD_0/1,
// in "quad.bin": positions at 0 (48 bytes), uvs at 48 (32 bytes), indices at 80 (12 bytes).
struct QuadFiles {
  std::vector<uint8_t> bin;
  json doc;
};

inline QuadFiles makeQuad() {
  QuadFiles q;
  append(q.bin, std::vector<float>{0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0});
  append(q.bin, std::vector<float>{0, 0, 1, 0, 0, 1, 1, 1});
  append(q.bin, std::vector<uint16_t>{0, 1, 2, 2, 1, 3});
  q.doc = json::parse(R"({
    "asset": {"version": "2.0"},
    "scene": 0,
    "scenes": [{"nodes": [0]}],
    "nodes": [{"name": "quad", "mesh": 0}],
    "meshes": [{"name": "quad", "primitives": [{"attributes": {"POSITION": 0, "TEXCOORD_0": 1, "TEXCOORD_1": 1}, "indices": 2}]}],
    "accessors": [
      {"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3"},
      {"bufferView": 1, "componentType": 5126, "count": 4, "type": "VEC2"},
      {"bufferView": 2, "componentType": 5123, "count": 6, "type": "SCALAR"}],
    "bufferViews": [
      {"buffer": 0, "byteOffset": 0, "byteLength": 48},
      {"buffer": 0, "byteOffset": 48, "byteLength": 32},
      {"buffer": 0, "byteOffset": 80, "byteLength": 12}],
    "buffers": [{"byteLength": 92, "uri": "quad.bin"}]
  })");
  return q;
}

// Writes quad.bin and NAME.gltf into dir; returns the .gltf path.
inline std::string writeQuad(const TempDir& dir, const QuadFiles& q, const std::string& name = "quad.gltf") {
  dir.write("quad.bin", q.bin);
  return dir.writeJson(name, q.doc);
}

struct CliResult {
  int exitCode = -1;
  std::string output;  // stdout and stderr
};

inline CliResult runGlimcook(const std::string& args) {
  CliResult r;
  const std::string cmd = std::string(GLIM_BIN_DIR) + "/glimcook " + args + " 2>&1";
  FILE* p = ::popen(cmd.c_str(), "r");
  if (!p) return r;
  char buf[4096];
  size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) r.output.append(buf, n);
  const int status = ::pclose(p);
  r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

}  // namespace glim::test
