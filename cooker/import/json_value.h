// Checked reads from tinygltf::Value (extras and extension objects), whose
// own accessors assert on the wrong type. Each returns an error that names
// the JSON pointer of the offending value.
#pragma once

#include <optional>
#include <string>

#include <glm/glm.hpp>
#include <tiny_gltf.h>

#include "platform/result.h"

namespace glim::cook::detail {

// An extras object as written in the file (tinygltf's own conversion drops
// empty objects and arrays, and `"skin": {}` means something). "" -> null.
tinygltf::Value extrasFromJson(const std::string& json);

// The member `key` of an object, or nullptr when `v` is not an object or lacks it.
const tinygltf::Value* member(const tinygltf::Value& v, const std::string& key);

// A finite number.
Result<double> readNumber(const tinygltf::Value& v, const std::string& pointer);
// [x, y, z] (or [x, y] / [x, y, z, w]) of finite numbers.
Result<glm::vec3> readVec3(const tinygltf::Value& v, const std::string& pointer);
Result<glm::vec2> readVec2(const tinygltf::Value& v, const std::string& pointer);
// A vector<double> from tinygltf's parsed arrays, of exactly n finite numbers.
Status checkNumbers(const std::vector<double>& values, size_t n, const std::string& element);

}  // namespace glim::cook::detail
