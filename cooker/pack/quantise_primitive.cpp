#include "cooker/pack/quantise_primitive.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "cooker/pack/target_profile.h"
#include "runtime/math/octahedral.h"
#include "runtime/math/unorm.h"

namespace glim::pack {

using namespace format;

namespace {

template <class T>
void append(std::vector<uint8_t>& out, const T& v) {
  const auto* p = reinterpret_cast<const uint8_t*>(&v);
  out.insert(out.end(), p, p + sizeof v);
}

// Range of each UV axis; decides unorm16 (false) or float (true).
bool quantiseUvs(const std::vector<glm::vec2>& uv, float bound, std::array<float, 2>& origin,
                 std::array<float, 2>& extent, std::vector<uint8_t>& out) {
  glm::vec2 lo = uv[0], hi = uv[0];
  for (const auto& t : uv) { lo = glm::min(lo, t); hi = glm::max(hi, t); }
  const glm::vec2 ext = hi - lo;
  const bool useFloat = math::rangeError16(std::max(ext.x, ext.y)) > bound || !std::isfinite(ext.x + ext.y);
  if (useFloat) {
    for (const auto& t : uv) { append(out, t.x); append(out, t.y); }
    return true;
  }
  origin = {lo.x, lo.y};
  extent = {ext.x, ext.y};
  for (const auto& t : uv) {
    append(out, math::encodeInRange16(t.x, lo.x, ext.x));
    append(out, math::encodeInRange16(t.y, lo.y, ext.y));
  }
  return false;
}

}  // namespace

Primitive quantisePrimitive(const cook::Primitive& src, uint32_t material, const QuantiseOptions& opts,
                            const std::vector<float>& curvature) {
  Primitive p;
  const size_t n = src.positions.size();
  p.vertexCount = static_cast<uint32_t>(n);
  p.material = material;

  glm::vec3 lo = src.positions[0], hi = src.positions[0];
  for (const auto& v : src.positions) { lo = glm::min(lo, v); hi = glm::max(hi, v); }
  const glm::vec3 ext = hi - lo;
  const float largest = std::max({ext.x, ext.y, ext.z});
  if (math::rangeError16(largest) > opts.positionErrorBound) {
    p.flags |= kPrimFloatPositions;
    for (const auto& v : src.positions) { append(p.positions, v.x); append(p.positions, v.y); append(p.positions, v.z); }
  } else {
    p.positionOrigin = {lo.x, lo.y, lo.z};
    p.positionExtent = {ext.x, ext.y, ext.z};
    for (const auto& v : src.positions) {
      for (int a = 0; a < 3; ++a) append(p.positions, math::encodeInRange16(v[a], lo[a], ext[a]));
      append(p.positions, uint16_t{0});
    }
  }
  if (src.normals.size() == n) {
    p.flags |= kPrimHasNormals;
    for (const auto& nv : src.normals) {
      const auto q = math::encodeOctSnorm16(nv);
      append(p.normals, q.x);
      append(p.normals, q.y);
    }
  }
  if (src.tangents.size() == n) {
    p.flags |= kPrimHasTangents;
    for (const auto& t : src.tangents) {
      const auto q = math::encodeOctSnorm16(glm::vec3(t));
      append(p.tangents, q.x);
      append(p.tangents, q.y);
      append(p.tangents, static_cast<int16_t>(t.w < 0.0f ? -32767 : 32767));
      append(p.tangents, int16_t{0});
    }
  }
  if (src.uv0.size() == n) {
    p.flags |= kPrimHasUv0;
    if (quantiseUvs(src.uv0, opts.uv0ErrorBound, p.uv0Origin, p.uv0Extent, p.uv0)) p.flags |= kPrimFloatUv0;
  }
  if (src.uv1.size() == n) {
    p.flags |= kPrimHasUv1;
    if (quantiseUvs(src.uv1, opts.uv1ErrorBound, p.uv1Origin, p.uv1Extent, p.uv1)) p.flags |= kPrimFloatUv1;
  }
  if (curvature.size() == n) {
    p.flags |= kPrimHasCurvature;
    for (float c : curvature) p.curvature.push_back(math::encodeUnorm8(c));
  }
  if (n <= kMaxVertices16 || !opts.allowIndices32) {
    p.indices16.assign(src.indices.begin(), src.indices.end());
  } else {
    p.flags |= kPrimIndices32;
    p.indices32 = src.indices;
  }
  return p;
}

std::vector<float> decodePositions(const Primitive& p) {
  std::vector<float> out(size_t{p.vertexCount} * 3);
  if (p.flags & kPrimFloatPositions) {
    std::memcpy(out.data(), p.positions.data(), out.size() * sizeof(float));
    return out;
  }
  for (size_t v = 0; v < p.vertexCount; ++v) {
    for (size_t a = 0; a < 3; ++a) {
      uint16_t q;
      std::memcpy(&q, p.positions.data() + v * 8 + a * 2, 2);
      out[v * 3 + a] = math::decodeInRange16(q, p.positionOrigin[a], p.positionExtent[a]);
    }
  }
  return out;
}

}  // namespace glim::pack
