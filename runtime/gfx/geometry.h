// Vertex and index buffers of one draw, and how they are bound: a vertex array
// object on GL3 (core requires one), the attribute pointers set per draw on
// GLES2 (ES 2.0 has no VAOs without OES_vertex_array_object).
#pragma once

#include <cstddef>
#include <cstdint>

#include "platform/gl.h"
#include "runtime/gfx/feature_level.h"
#include "runtime/gfx/gl_objects.h"

namespace glim::gfx {

// Vertex attribute locations, bound before linking (same in both dialects).
enum AttributeLocation : GLuint {
  kAttrPosition = 0,
  kAttrNormal = 1,
  kAttrTangent = 2,
  kAttrUv0 = 3,
  kAttrUv1 = 4,
  kAttrCurvature = 5,
  kAttrCount = 6,
};

enum class AttribType { Float, Unorm8, Unorm16, Snorm16 };

struct VertexStreamDesc {
  const void* data = nullptr;  // null or bytes == 0: the attribute is absent
  size_t bytes = 0;
  int components = 0;
  AttribType type = AttribType::Float;
  int stride = 0;
};

struct GeometryDesc {
  VertexStreamDesc streams[kAttrCount];
  const void* indices = nullptr;  // null: drawn as a non-indexed triangle list of vertexCount
  size_t indexCount = 0;
  bool indices32 = false;
  size_t vertexCount = 0;          // non-indexed draws only
};

class Geometry {
 public:
  Geometry() = default;
  // Binds, draws triangles, unbinds (GLES2: disables the attributes again, so the
  // next draw starts from none enabled).
  void draw() const;

 private:
  friend Geometry createGeometry(FeatureLevel, const GeometryDesc&);
  struct Stream {
    Buffer buffer;
    GLint components = 0;
    GLenum type = 0;
    GLboolean normalized = GL_FALSE;
    GLsizei stride = 0;
  };
  void bindAttributes() const;
  FeatureLevel level_ = FeatureLevel::Gles2;
  Stream streams_[kAttrCount];
  Buffer indices_;
  GLenum indexType_ = GL_UNSIGNED_SHORT;
  GLsizei count_ = 0;
  VertexArray vao_;  // GL3 only
};

Geometry createGeometry(FeatureLevel level, const GeometryDesc& desc);

}  // namespace glim::gfx
