#include "cooker/import/json_value.h"

#include <cmath>

namespace glim::cook::detail {

const tinygltf::Value* member(const tinygltf::Value& v, const std::string& key) {
  if (!v.IsObject() || !v.Has(key)) return nullptr;
  return &v.Get(key);
}

Result<double> readNumber(const tinygltf::Value& v, const std::string& pointer) {
  if (!v.IsNumber()) return makeError(pointer + ": not a number");
  const double d = v.GetNumberAsDouble();
  if (!std::isfinite(d)) return makeError(pointer + ": not a finite number");
  return d;
}

namespace {
template <int N>
Result<glm::vec<N, float>> readVec(const tinygltf::Value& v, const std::string& pointer) {
  if (!v.IsArray() || v.ArrayLen() != size_t(N))
    return makeError(pointer + ": expected an array of " + std::to_string(N) + " numbers");
  glm::vec<N, float> out{0.0f};
  for (int i = 0; i < N; ++i) {
    auto n = readNumber(v.Get(i), pointer + "/" + std::to_string(i));
    if (!n) return n.error();
    out[i] = float(n.value());
  }
  return out;
}
}  // namespace

Result<glm::vec3> readVec3(const tinygltf::Value& v, const std::string& pointer) { return readVec<3>(v, pointer); }
Result<glm::vec2> readVec2(const tinygltf::Value& v, const std::string& pointer) { return readVec<2>(v, pointer); }

Status checkNumbers(const std::vector<double>& values, size_t n, const std::string& element) {
  if (values.size() != n) return makeError(element + ": expected " + std::to_string(n) + " numbers, got " + std::to_string(values.size()));
  for (double d : values)
    if (!std::isfinite(d)) return makeError(element + ": not a finite number");
  return {};
}

}  // namespace glim::cook::detail
