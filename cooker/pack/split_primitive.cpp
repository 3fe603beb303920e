#include "cooker/pack/split_primitive.h"

namespace glim::pack {

namespace {

// Copies vertex `v` of every present stream of `src` onto the end of `dst`.
void copyVertex(const cook::Primitive& src, uint32_t v, cook::Primitive& dst) {
  dst.positions.push_back(src.positions[v]);
  if (!src.normals.empty()) dst.normals.push_back(src.normals[v]);
  if (!src.tangents.empty()) dst.tangents.push_back(src.tangents[v]);
  if (!src.uv0.empty()) dst.uv0.push_back(src.uv0[v]);
  if (!src.uv1.empty()) dst.uv1.push_back(src.uv1[v]);
  dst.bounds.extend(src.positions[v]);
}

cook::Primitive emptyLike(const cook::Primitive& p) {
  cook::Primitive out;
  out.material = p.material;
  out.draco = p.draco;
  return out;
}

}  // namespace

std::vector<PrimitivePart> splitPrimitive(const cook::Primitive& p, uint32_t maxVertices) {
  if (p.positions.size() <= maxVertices) {
    PrimitivePart whole{p, std::vector<uint32_t>(p.positions.size())};
    for (size_t i = 0; i < whole.sourceVertex.size(); ++i) whole.sourceVertex[i] = static_cast<uint32_t>(i);
    return {whole};
  }
  std::vector<PrimitivePart> parts;
  std::vector<uint32_t> local(p.positions.size(), 0);  // local index + 1 within the current part
  std::vector<uint32_t> stamp(p.positions.size(), 0);  // part number + 1 that `local` belongs to
  PrimitivePart cur{emptyLike(p), {}};
  uint32_t part = 1;
  for (size_t t = 0; t + 2 < p.indices.size(); t += 3) {
    // Distinct vertices of this triangle not yet in the current part.
    uint32_t fresh[3];
    uint32_t freshCount = 0;
    for (size_t k = 0; k < 3; ++k) {
      const uint32_t v = p.indices[t + k];
      bool seen = stamp[v] == part;
      for (uint32_t j = 0; j < freshCount; ++j) seen = seen || fresh[j] == v;
      if (!seen) fresh[freshCount++] = v;
    }
    if (cur.primitive.positions.size() + freshCount > maxVertices) {
      parts.push_back(std::move(cur));
      cur = PrimitivePart{emptyLike(p), {}};
      ++part;
    }
    for (size_t k = 0; k < 3; ++k) {
      const uint32_t v = p.indices[t + k];
      if (stamp[v] != part) {
        stamp[v] = part;
        local[v] = static_cast<uint32_t>(cur.primitive.positions.size());
        copyVertex(p, v, cur.primitive);
        cur.sourceVertex.push_back(v);
      }
      cur.primitive.indices.push_back(local[v]);
    }
  }
  if (!cur.primitive.indices.empty()) parts.push_back(std::move(cur));
  return parts;
}

}  // namespace glim::pack
