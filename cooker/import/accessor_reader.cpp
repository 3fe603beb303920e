#include "cooker/import/accessor_reader.h"

#include <algorithm>
#include <cstring>
#include <limits>
#include <string>

namespace glim::cook::detail {
namespace {

// Accessors with no bufferView are all zeros (or sparse over zeros); their
// size is not bounded by any data, so bound it here (a million elements is
// far beyond any sparse-only accessor a real level has).
constexpr size_t kMaxDatalessElements = size_t(1) << 20;

std::string accessorName(int a) { return "accessor " + std::to_string(a); }

size_t componentBytes(int ct) {
  switch (ct) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
    case TINYGLTF_COMPONENT_TYPE_INT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
    default: return 0;
  }
}

int typeComponents(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR: return 1;
    case TINYGLTF_TYPE_VEC2: return 2;
    case TINYGLTF_TYPE_VEC3: return 3;
    case TINYGLTF_TYPE_VEC4: return 4;
    default: return 0;  // matrices are never vertex attributes glim reads
  }
}

template <class T>
T load(const uint8_t* p) {
  T v;
  std::memcpy(&v, p, sizeof(T));
  return v;
}

// One component as float, with glTF's normalisation rules.
float toFloat(const uint8_t* p, int ct, bool normalized) {
  switch (ct) {
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return load<float>(p);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return normalized ? float(*p) / 255.0f : float(*p);
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
      const float v = float(load<int8_t>(p));
      return normalized ? std::max(v / 127.0f, -1.0f) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      const float v = float(load<uint16_t>(p));
      return normalized ? v / 65535.0f : v;
    }
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
      const float v = float(load<int16_t>(p));
      return normalized ? std::max(v / 32767.0f, -1.0f) : v;
    }
    default: return float(load<uint32_t>(p));
  }
}

uint32_t toIndex(const uint8_t* p, int ct) {
  switch (ct) {
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return *p;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return load<uint16_t>(p);
    default: return load<uint32_t>(p);
  }
}

// Where `count` elements of `elementBytes` start in a bufferView, all checked in range.
struct Located {
  const uint8_t* base = nullptr;
  size_t stride = 0;
};

Result<Located> locate(const ImportContext& ctx, const std::string& element, int viewIndex, size_t offset,
                       size_t count, size_t elementBytes, bool useViewStride) {
  const auto& m = *ctx.model;
  if (viewIndex < 0 || size_t(viewIndex) >= m.bufferViews.size())
    return ctx.error(element, "bufferView " + std::to_string(viewIndex) + " does not exist");
  const auto& view = m.bufferViews[size_t(viewIndex)];
  if (view.buffer < 0 || size_t(view.buffer) >= m.buffers.size())
    return ctx.error(element, "bufferView " + std::to_string(viewIndex) + " names a missing buffer");
  const auto& buffer = m.buffers[size_t(view.buffer)];
  if (view.byteOffset > buffer.data.size() || view.byteLength > buffer.data.size() - view.byteOffset)
    return ctx.error(element, "bufferView " + std::to_string(viewIndex) + " runs past the end of buffer " +
                                  std::to_string(view.buffer));
  const size_t stride = (useViewStride && view.byteStride) ? view.byteStride : elementBytes;
  if (stride < elementBytes)
    return ctx.error(element, "byteStride " + std::to_string(stride) + " is smaller than one element (" +
                                  std::to_string(elementBytes) + " bytes)");
  if (count > 0) {
    if (offset > view.byteLength) return ctx.error(element, "byteOffset past bufferView end");
    const size_t room = view.byteLength - offset;
    // Last element starts at (count-1)*stride and needs elementBytes: check without overflow.
    if (room < elementBytes || (count - 1) > (room - elementBytes) / stride)
      return ctx.error(element, std::to_string(count) + " elements from byteOffset " + std::to_string(offset) +
                                    " run past the end of bufferView " + std::to_string(viewIndex) + " (" +
                                    std::to_string(view.byteLength) + " bytes)");
  }
  return Located{buffer.data.data() + view.byteOffset + offset, stride};
}

// Reads the accessor's elements with `convert(bytes) -> T` per component, then applies sparse values.
template <class T, class Convert>
Result<std::vector<T>> readElements(const ImportContext& ctx, int a, int components, Convert convert) {
  const auto& acc = ctx.model->accessors[size_t(a)];
  const std::string el = accessorName(a);
  const size_t cbytes = componentBytes(acc.componentType);
  const size_t ebytes = cbytes * size_t(components);
  std::vector<T> out;
  if (acc.bufferView < 0) {
    if (acc.count > kMaxDatalessElements) return ctx.error(el, "too many elements for an accessor without data");
    out.assign(acc.count * size_t(components), T(0));
  } else {
    auto at = locate(ctx, el, acc.bufferView, acc.byteOffset, acc.count, ebytes, true);
    if (!at) return at.error();
    out.resize(acc.count * size_t(components));
    for (size_t i = 0; i < acc.count; ++i)
      for (int c = 0; c < components; ++c)
        out[i * size_t(components) + size_t(c)] = convert(at->base + i * at->stride + size_t(c) * cbytes);
  }
  if (!acc.sparse.isSparse) return out;

  const auto& sp = acc.sparse;
  const std::string sel = el + " sparse";
  if (sp.count < 1 || size_t(sp.count) > acc.count) return ctx.error(sel, "count must be in [1, accessor count]");
  const int ict = sp.indices.componentType;
  if (ict != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && ict != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
      ict != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
    return ctx.error(sel, "indices componentType must be an unsigned integer type");
  if (sp.indices.byteOffset < 0 || sp.values.byteOffset < 0) return ctx.error(sel, "negative byteOffset");
  const size_t n = size_t(sp.count);
  auto idx = locate(ctx, sel + " indices", sp.indices.bufferView, size_t(sp.indices.byteOffset), n, componentBytes(ict), false);
  if (!idx) return idx.error();
  auto val = locate(ctx, sel + " values", sp.values.bufferView, size_t(sp.values.byteOffset), n, ebytes, false);
  if (!val) return val.error();
  for (size_t k = 0; k < n; ++k) {
    const uint32_t target = toIndex(idx->base + k * idx->stride, ict);
    if (target >= acc.count)
      return ctx.error(sel, "index " + std::to_string(target) + " at " + std::to_string(k) + " is past the accessor count " +
                                std::to_string(acc.count));
    for (int c = 0; c < components; ++c)
      out[size_t(target) * size_t(components) + size_t(c)] = convert(val->base + k * val->stride + size_t(c) * cbytes);
  }
  return out;
}

Status checkIndex(const ImportContext& ctx, int a, const char* use) {
  if (a < 0 || size_t(a) >= ctx.model->accessors.size())
    return ctx.error(accessorName(a), std::string("does not exist (used as ") + use + ")");
  return {};
}

}  // namespace

Result<size_t> accessorCount(const ImportContext& ctx, int a) {
  if (auto s = checkIndex(ctx, a, "attribute"); !s) return s.error();
  return ctx.model->accessors[size_t(a)].count;
}

Result<std::vector<float>> readFloatAccessor(const ImportContext& ctx, int a, int components, ComponentRule rule,
                                             const char* semantic) {
  if (auto s = checkIndex(ctx, a, semantic); !s) return s.error();
  const auto& acc = ctx.model->accessors[size_t(a)];
  const std::string el = accessorName(a);
  if (typeComponents(acc.type) != components)
    return ctx.error(el, std::string(semantic) + " needs " + std::to_string(components) + " components per element");
  const int ct = acc.componentType;
  const bool isFloat = ct == TINYGLTF_COMPONENT_TYPE_FLOAT;
  const bool normalizedUnsigned = acc.normalized && (ct == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
                                                     ct == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT);
  if (!isFloat && !(rule == ComponentRule::FloatOrNormalized && normalizedUnsigned))
    return ctx.error(el, std::string(semantic) + ": component type " + std::to_string(ct) + " not allowed (" +
                             (rule == ComponentRule::FloatOnly ? "FLOAT" : "FLOAT or normalized UNSIGNED_BYTE/SHORT") + ")");
  const bool normalized = acc.normalized;
  return readElements<float>(ctx, a, components, [&](const uint8_t* p) { return toFloat(p, ct, normalized); });
}

Result<std::vector<uint32_t>> readIndexAccessor(const ImportContext& ctx, int a) {
  if (auto s = checkIndex(ctx, a, "indices"); !s) return s.error();
  const auto& acc = ctx.model->accessors[size_t(a)];
  const std::string el = accessorName(a);
  if (acc.type != TINYGLTF_TYPE_SCALAR) return ctx.error(el, "indices must be SCALAR");
  const int ct = acc.componentType;
  if (ct != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && ct != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
      ct != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
    return ctx.error(el, "indices: component type " + std::to_string(ct) +
                             " not allowed (UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT)");
  return readElements<uint32_t>(ctx, a, 1, [&](const uint8_t* p) { return toIndex(p, ct); });
}

}  // namespace glim::cook::detail
