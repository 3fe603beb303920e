#include "tests/samples/generated_sample.h"

#include <cstdlib>
#include <cstring>
#include <memory>
#include <utility>

#include <sys/wait.h>

#include <glm/gtc/quaternion.hpp>
#include <gtest/gtest.h>

namespace glim::sample::test {

namespace fs = std::filesystem;

namespace {

struct TempDirs {
  std::vector<fs::path> dirs;
  ~TempDirs() {
    for (const fs::path& d : dirs) {
      std::error_code ec;
      fs::remove_all(d, ec);
    }
  }
};

TempDirs& tempDirs() {
  static TempDirs dirs;
  return dirs;
}

const unsigned char* viewData(const tinygltf::Model& model, const tinygltf::Accessor& a, size_t elementSize,
                              size_t* stride) {
  const tinygltf::BufferView& view = model.bufferViews.at(static_cast<size_t>(a.bufferView));
  const tinygltf::Buffer& buffer = model.buffers.at(static_cast<size_t>(view.buffer));
  *stride = view.byteStride ? view.byteStride : elementSize;
  const size_t begin = view.byteOffset + a.byteOffset;
  if (a.count > 0 && begin + (a.count - 1) * *stride + elementSize > buffer.data.size()) {
    throw std::runtime_error("accessor runs past its buffer");
  }
  return buffer.data.data() + begin;
}

template <class Vec>
std::vector<Vec> readFloats(const tinygltf::Model& model, int index) {
  const tinygltf::Accessor& a = model.accessors.at(static_cast<size_t>(index));
  if (a.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT) throw std::runtime_error("accessor is not float");
  size_t stride = 0;
  const unsigned char* data = viewData(model, a, sizeof(Vec), &stride);
  std::vector<Vec> out(a.count);
  for (size_t i = 0; i < a.count; ++i) std::memcpy(&out[i], data + i * stride, sizeof(Vec));
  return out;
}

}  // namespace

std::string shellQuote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

fs::path makeTempDir(const std::string& tag) {
  std::string pattern = (fs::temp_directory_path() / ("glim-" + tag + "-XXXXXX")).string();
  std::vector<char> buffer(pattern.begin(), pattern.end());
  buffer.push_back('\0');
  if (mkdtemp(buffer.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
  fs::path dir(buffer.data());
  tempDirs().dirs.push_back(dir);
  return dir;
}

int runGenerator(const std::string& args, const fs::path& stderrPath) {
  std::string command = shellQuote(GLIM_BIN_DIR "/glim-make-sample") + " " + args + " > /dev/null";
  command += stderrPath.empty() ? " 2>/dev/null" : " 2>" + shellQuote(stderrPath.string());
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

const GeneratedCourtyard& generatedCourtyard() {
  static const std::unique_ptr<GeneratedCourtyard> sample = [] {
    auto s = std::make_unique<GeneratedCourtyard>();
    s->dir = makeTempDir("courtyard");
    if (const int rc = runGenerator("courtyard -o " + shellQuote(s->dir.string())); rc != 0) {
      s->error = "glim-make-sample exited with " + std::to_string(rc);
      return s;
    }
    tinygltf::TinyGLTF loader;
    std::string err, warn;
    if (!loader.LoadASCIIFromFile(&s->plain, &err, &warn, (s->dir / "courtyard.gltf").string())) {
      s->error = "courtyard.gltf: " + err;
    } else if (!loader.LoadASCIIFromFile(&s->draco, &err, &warn, (s->dir / "courtyard-draco.gltf").string())) {
      s->error = "courtyard-draco.gltf: " + err;
    }
    return s;
  }();
  return *sample;
}

std::vector<glm::vec3> readVec3(const tinygltf::Model& model, int accessor) {
  return readFloats<glm::vec3>(model, accessor);
}

std::vector<glm::vec2> readVec2(const tinygltf::Model& model, int accessor) {
  return readFloats<glm::vec2>(model, accessor);
}

std::vector<uint32_t> readIndices(const tinygltf::Model& model, int index) {
  const tinygltf::Accessor& a = model.accessors.at(static_cast<size_t>(index));
  const size_t size = tinygltf::GetComponentSizeInBytes(static_cast<uint32_t>(a.componentType));
  size_t stride = 0;
  const unsigned char* data = viewData(model, a, size, &stride);
  std::vector<uint32_t> out(a.count);
  for (size_t i = 0; i < a.count; ++i) {
    const unsigned char* p = data + i * stride;
    if (size == 1) out[i] = p[0];
    else if (size == 2) { uint16_t v; std::memcpy(&v, p, 2); out[i] = v; }
    else std::memcpy(&out[i], p, 4);
  }
  return out;
}

std::vector<glm::mat4> worldTransforms(const tinygltf::Model& model) {
  std::vector<glm::mat4> world(model.nodes.size(), glm::mat4(1.0f));
  auto local = [&](const tinygltf::Node& n) {
    glm::mat4 m(1.0f);
    if (n.matrix.size() == 16) {
      for (int i = 0; i < 16; ++i) m[i / 4][i % 4] = static_cast<float>(n.matrix[static_cast<size_t>(i)]);
      return m;
    }
    glm::vec3 t(0.0f), s(1.0f);
    glm::quat r(1, 0, 0, 0);
    if (n.translation.size() == 3) t = glm::vec3(n.translation[0], n.translation[1], n.translation[2]);
    if (n.rotation.size() == 4) r = glm::quat(float(n.rotation[3]), float(n.rotation[0]), float(n.rotation[1]), float(n.rotation[2]));
    if (n.scale.size() == 3) s = glm::vec3(n.scale[0], n.scale[1], n.scale[2]);
    return glm::translate(glm::mat4(1.0f), t) * glm::mat4_cast(r) * glm::scale(glm::mat4(1.0f), s);
  };
  std::vector<std::pair<int, glm::mat4>> stack;
  const int sceneIndex = model.defaultScene >= 0 ? model.defaultScene : 0;
  for (int root : model.scenes.at(static_cast<size_t>(sceneIndex)).nodes) stack.emplace_back(root, glm::mat4(1.0f));
  while (!stack.empty()) {
    auto [index, parent] = stack.back();
    stack.pop_back();
    const tinygltf::Node& n = model.nodes.at(static_cast<size_t>(index));
    world[static_cast<size_t>(index)] = parent * local(n);
    for (int child : n.children) stack.emplace_back(child, world[static_cast<size_t>(index)]);
  }
  return world;
}

const tinygltf::Value& glimExtras(const tinygltf::Value& extras) {
  static const tinygltf::Value kNull;
  if (!extras.IsObject() || !extras.Has("glim")) return kNull;
  return extras.Get("glim");
}

bool isDynamic(const tinygltf::Node& node) {
  const tinygltf::Value& glim = glimExtras(node.extras);
  return glim.IsObject() && glim.Has("dynamic") && glim.Get("dynamic").IsBool() && glim.Get("dynamic").Get<bool>();
}

std::vector<bool> dynamicNodes(const tinygltf::Model& model) {
  std::vector<bool> dynamic(model.nodes.size(), false);
  std::vector<std::pair<int, bool>> stack;
  const int sceneIndex = model.defaultScene >= 0 ? model.defaultScene : 0;
  for (int root : model.scenes.at(static_cast<size_t>(sceneIndex)).nodes) stack.emplace_back(root, false);
  while (!stack.empty()) {
    const auto [index, parentDynamic] = stack.back();
    stack.pop_back();
    const tinygltf::Node& n = model.nodes.at(static_cast<size_t>(index));
    dynamic[static_cast<size_t>(index)] = parentDynamic || isDynamic(n);
    for (int child : n.children) stack.emplace_back(child, dynamic[static_cast<size_t>(index)]);
  }
  return dynamic;
}

}  // namespace glim::sample::test
