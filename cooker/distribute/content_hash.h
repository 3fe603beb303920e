// Content keys of a bake's inputs (docs/distributed.md "Re-bake only what changed"): 64-bit
// XXH3 hashes of what a stage reads, so that a work file made from the same inputs is taken
// as it is and one made from other inputs is recomputed. Each key covers one kind of input;
// a field added to cook::Scene that a stage reads must be added to its key here.
#pragma once

#include <cstdint>
#include <string>
#include <type_traits>
#include <vector>

#include "cooker/import/scene.h"

namespace glim::distribute {

// Streaming XXH3-64.
class Hasher {
 public:
  Hasher();
  ~Hasher();
  Hasher(const Hasher&) = delete;
  Hasher& operator=(const Hasher&) = delete;

  Hasher& bytes(const void* data, size_t size);
  template <class T>
  Hasher& pod(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    return bytes(&v, sizeof(T));
  }
  template <class T>
  Hasher& array(const std::vector<T>& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    pod(uint64_t(v.size()));
    return v.empty() ? *this : bytes(v.data(), v.size() * sizeof(T));
  }
  Hasher& text(const std::string& s) {
    pod(uint64_t(s.size()));
    return bytes(s.data(), s.size());
  }
  uint64_t digest() const;

 private:
  void* state_;
};

// Everything the ray tracer and the texel rasteriser read: meshes (positions, normals,
// tangents, both UV sets, indices, material slots), instances (mesh, transform, dynamic,
// lightmap decisions), shape lights' geometry, and the materials' sidedness.
uint64_t geometryKey(const cook::Scene& scene);
// Every material factor and texture reference, with the pixels of the images they use.
uint64_t materialsKey(const cook::Scene& scene);
// The punctual lights (the sun among them) and the shape lights' radiance.
uint64_t lightsKey(const cook::Scene& scene);
// The sky, with its image.
uint64_t skyKey(const cook::Scene& scene);

}  // namespace glim::distribute
