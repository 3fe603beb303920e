// Reads glTF accessors after checking them against their bufferView and
// buffer (tinygltf does not): type, component type, stride, every byte in
// range, sparse substitution in range. Values come out as float or uint32.
#pragma once

#include <cstdint>
#include <vector>

#include "cooker/import/import_context.h"

namespace glim::cook::detail {

// Which component types an attribute may use (glTF 2.0 core, section 3.7.2.1).
enum class ComponentRule {
  FloatOnly,          // POSITION, NORMAL, TANGENT
  FloatOrNormalized,  // TEXCOORD_n: float, or normalized unsigned byte/short
};

// `components` values per element (SCALAR=1 ... VEC4=4), flattened.
Result<std::vector<float>> readFloatAccessor(const ImportContext& ctx, int accessor, int components,
                                             ComponentRule rule, const char* semantic);

// Scalar unsigned byte/short/int indices.
Result<std::vector<uint32_t>> readIndexAccessor(const ImportContext& ctx, int accessor);

// An accessor's element count, after checking the index.
Result<size_t> accessorCount(const ImportContext& ctx, int accessor);

}  // namespace glim::cook::detail
