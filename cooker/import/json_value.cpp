#include "cooker/import/json_value.h"

#include <cmath>

#include <nlohmann/json.hpp>

namespace glim::cook::detail {

namespace {

// Deeper nesting than any glim extras needs is cut off, keeping the recursion bounded.
constexpr int kMaxExtrasDepth = 32;

tinygltf::Value toValue(const nlohmann::json& j, int depth) {
  if (depth > kMaxExtrasDepth) return tinygltf::Value();
  switch (j.type()) {
    case nlohmann::json::value_t::boolean: return tinygltf::Value(j.get<bool>());
    case nlohmann::json::value_t::number_integer:
    case nlohmann::json::value_t::number_unsigned: {
      const double d = j.get<double>();
      if (d >= -2147483648.0 && d <= 2147483647.0) return tinygltf::Value(int(j.get<int64_t>()));
      return tinygltf::Value(d);
    }
    case nlohmann::json::value_t::number_float: return tinygltf::Value(j.get<double>());
    case nlohmann::json::value_t::string: return tinygltf::Value(j.get<std::string>());
    case nlohmann::json::value_t::array: {
      tinygltf::Value::Array a;
      for (const auto& e : j) a.push_back(toValue(e, depth + 1));
      return tinygltf::Value(std::move(a));
    }
    case nlohmann::json::value_t::object: {
      tinygltf::Value::Object o;
      for (auto it = j.begin(); it != j.end(); ++it) o[it.key()] = toValue(it.value(), depth + 1);
      return tinygltf::Value(std::move(o));
    }
    default: return tinygltf::Value();
  }
}

}  // namespace

tinygltf::Value extrasFromJson(const std::string& json) {
  if (json.empty()) return tinygltf::Value();
  const auto j = nlohmann::json::parse(json, nullptr, /*allow_exceptions=*/false);
  return j.is_discarded() ? tinygltf::Value() : toValue(j, 0);
}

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
