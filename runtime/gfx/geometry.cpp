#include "runtime/gfx/geometry.h"

namespace glim::gfx {
namespace {

GLenum glType(AttribType t) {
  switch (t) {
    case AttribType::Float: return GL_FLOAT;
    case AttribType::Unorm8: return GL_UNSIGNED_BYTE;
    case AttribType::Unorm16: return GL_UNSIGNED_SHORT;
    case AttribType::Snorm16: return GL_SHORT;
  }
  return GL_FLOAT;
}

}  // namespace

Geometry createGeometry(FeatureLevel level, const GeometryDesc& desc) {
  Geometry g;
  g.level_ = level;
  if (level == FeatureLevel::Gl3) {
    GLuint vao = 0;
    glGenVertexArrays(1, &vao);
    g.vao_ = VertexArray(vao);
    glBindVertexArray(vao);
  }
  for (GLuint a = 0; a < kAttrCount; ++a) {
    const VertexStreamDesc& s = desc.streams[a];
    if (!s.data || s.bytes == 0) continue;
    Geometry::Stream& out = g.streams_[a];
    out.buffer = makeBuffer();
    glBindBuffer(GL_ARRAY_BUFFER, out.buffer.get());
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(s.bytes), s.data, GL_STATIC_DRAW);
    out.components = s.components;
    out.type = glType(s.type);
    out.normalized = s.type == AttribType::Float ? GL_FALSE : GL_TRUE;
    out.stride = s.stride;
  }
  if (desc.indices) {
    g.indices_ = makeBuffer();
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.indices_.get());
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(desc.indexCount * (desc.indices32 ? 4 : 2)), desc.indices,
                 GL_STATIC_DRAW);
    g.indexType_ = desc.indices32 ? GL_UNSIGNED_INT : GL_UNSIGNED_SHORT;
    g.count_ = GLsizei(desc.indexCount);
  } else {
    g.count_ = GLsizei(desc.vertexCount);
  }
  if (level == FeatureLevel::Gl3) {
    g.bindAttributes();
    glBindVertexArray(0);
  }
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
  return g;
}

void Geometry::bindAttributes() const {
  for (GLuint a = 0; a < kAttrCount; ++a) {
    const Stream& s = streams_[a];
    if (s.buffer) {
      glBindBuffer(GL_ARRAY_BUFFER, s.buffer.get());
      glEnableVertexAttribArray(a);
      glVertexAttribPointer(a, s.components, s.type, s.normalized, s.stride, nullptr);
    } else {
      glDisableVertexAttribArray(a);
    }
  }
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, indices_.get());
}

void Geometry::draw() const {
  if (vao_)
    glBindVertexArray(vao_.get());
  else
    bindAttributes();
  if (indices_)
    glDrawElements(GL_TRIANGLES, count_, indexType_, nullptr);
  else
    glDrawArrays(GL_TRIANGLES, 0, count_);
  if (vao_) {
    glBindVertexArray(0);
  } else {
    for (GLuint a = 0; a < kAttrCount; ++a)
      if (streams_[a].buffer) glDisableVertexAttribArray(a);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
  }
}

}  // namespace glim::gfx
