// The GL raster capture (gl_capture.h). Three stages per batch of points:
//  1. Render: each point's tile of the atlas is N wide and 6N tall (face f in rows f·N ..
//     f·N + N − 1, texel (i, j) of face f at the tile's pixel (i, f·N + j): cube_sh.h's
//     CubeLayout order). Per face one draw of the whole static scene into that N×N viewport,
//     through a projection whose pixel centres are exactly the CubeLayout texel centres
//     (cubeDirection(f, s, t) = A + s·U + t·V: clip = (v·U, v·V, z(v·A), v·A) for v = p − eye),
//     so the GL capture looks along the same directions as the Embree Cube sampler. The colour
//     target (RGBA32F) holds the radiance the surface sends and in alpha what the texel saw:
//     0 = nothing (sky), 1 = a front face, 2 = a back face.
//  2. Project and sum rows: one fragment per tile column and atlas row loops over the row's N
//     texels: sky radiance for alpha 0 (evaluated at the texel centre), the texel's radiance
//     otherwise, times the four weights Y_i × solid angle (formed from a N×6N RGBA32F texture of
//     the texel centres and CubeLayout::solidAngles, or fetched from one of CubeLayout::weights),
//     masked to the point's hemisphere (dot(centre, normal) > 0, as the Embree capture drops those
//     rays) unless fullSphere. Four colour targets: target c holds coefficient c's RGB; alpha of
//     target 0 counts back-face texels, of target 1 the texels kept.
//  3. Sum N rows per face, then the 6 faces: one pixel per point in each of the four targets,
//     read back (16 floats per point).
// Every sum is a fixed-order loop in one fragment: the same bytes on every run of a driver.
//
// Per point the CPU picks, for each face, the triangles that can cover one of its kept texels (a
// per-vertex outcode against the face pyramid's side planes, the eye plane and the surface plane;
// a triangle whose three codes share a bit is left out) and writes all the batch's face lists into
// one index buffer; each face is then one draw, scissored to its kept texels (GlCaptureSetup::
// cullClusters). The atlas is cleared once per batch (or, clearPerFace, each face's rectangle).
//
// Back faces: the Embree capture reports back-face hits to its RadianceFn, and the radiosity
// pass returns no light from the back of a single-sided material (cooker/radiosity/radiosity.cpp)
// and counts the hits for its back-face test. Here a back face (from gl_FrontFacing, with the
// sign of each face projection's handedness) likewise occludes, sends nothing unless its
// material is doubleSided, and is counted in backFaceFraction. No face is culled.
#include "cooker/capture/gl_capture.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "cooker/capture/cube_sh.h"
#include "platform/context.h"
#include "platform/gl.h"
#include "runtime/gfx/gl_objects.h"
#include "runtime/gfx/program.h"
#include "runtime/gfx/texture.h"

namespace glim::cook {

namespace {

constexpr const char* kRenderVs = R"(#version 330 core
layout(location = 0) in vec3 a_position;  // world
layout(location = 1) in vec2 a_uv;        // stacked-page texture coordinate
layout(location = 2) in vec3 a_instance;  // instance index, material index, flags (1: has page, 2: double-sided)
layout(location = 3) in vec3 a_radiance;  // per-vertex radiance (vertex-lit meshes), 0 elsewhere
uniform mat4 u_clip;
uniform vec3 u_eye;
out vec3 v_rel;
out vec2 v_uv;
out vec3 v_radiance;
flat out ivec3 v_ids;
void main() {
  v_rel = a_position - u_eye;
  v_uv = a_uv;
  v_radiance = a_radiance;
  v_ids = ivec3(floor(a_instance + 0.5));
  gl_Position = u_clip * vec4(v_rel, 1.0);
}
)";

constexpr const char* kRenderFs = R"(#version 330 core
in vec3 v_rel;
in vec2 v_uv;
in vec3 v_radiance;
flat in ivec3 v_ids;
uniform sampler2D u_field;      // stacked lightmap pages, RGBA32F, nearest or bilinear
uniform sampler2D u_instances;  // texel (instance, 0): uniform radiance; shape lights after the instances
uniform sampler2D u_materials;  // texel (material, 0): emissive
uniform float u_invFar;
uniform int u_frontIsCcw;       // 1 where the face projection keeps the winding, 0 where it mirrors it
layout(location = 0) out vec4 o_radiance;
void main() {
  bool front = (u_frontIsCcw == 1) == gl_FrontFacing;
  vec3 L = texelFetch(u_instances, ivec2(v_ids.x, 0), 0).rgb + v_radiance;
  if (v_ids.y >= 0) L += texelFetch(u_materials, ivec2(v_ids.y, 0), 0).rgb;
  if ((v_ids.z & 1) != 0) L += texture(u_field, v_uv).rgb;
  if (!front && (v_ids.z & 2) == 0) L = vec3(0.0);
  // A triangle seen almost edge-on can cover a pixel centre just outside itself (the
  // rasteriser's fixed-point edges), where the perspective-correct interpolation divides by a
  // 1/w near 0 and gives inf or NaN. It covers no solid angle: such a fragment gets the cleared
  // depth, 1, and fails the depth test (GL_LESS), so the pixel shows what lies behind. (Cheaper
  // than discard on llvmpipe; the scene's far plane puts every real fragment below 0.99.)
  float depth = length(v_rel) * u_invFar;
  bool finite = !(any(isnan(L)) || any(isinf(L)) || isnan(depth) || isinf(depth));
  o_radiance = vec4(L, front ? 1.0 : 2.0);
  gl_FragDepth = finite ? clamp(depth, 0.0, 1.0) : 1.0;
}
)";

constexpr const char* kQuadVs = R"(#version 330 core
void main() {
  vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
  gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0);
}
)";

constexpr const char* kProjectFs = R"(#version 330 core
uniform sampler2D u_radiance;  // the atlas
uniform sampler2D u_weights;   // N x 6N: Y_i x solid angle
uniform sampler2D u_centres;   // N x 6N: texel centre direction, solid angle
uniform int u_fromSolidAngle;  // 1: the weights from the centre and solid angle, 0: from u_weights
uniform sampler2D u_points;    // tile grid: normal in the cube's frame, w = 1 full sphere, 0 hemisphere, 2 a turned
                               // cube's hemisphere (+Z, face 5 wholly below), -1 no point
uniform sampler2D u_frameX;    // tile grid: the world direction of the point's cube +X (CubeFrame)
uniform sampler2D u_frameY;    // and of its +Y; +Z = X × Y
uniform sampler2D u_sky;       // equirect sky (u_skyImage = 1)
uniform int u_n;
uniform int u_skyImage;
uniform vec3 u_skyColor;
uniform float u_skyScale;
layout(location = 0) out vec4 o0;
layout(location = 1) out vec4 o1;
layout(location = 2) out vec4 o2;
layout(location = 3) out vec4 o3;
vec3 sky(vec3 d) {
  if (u_skyImage == 0) return u_skyColor;
  ivec2 size = textureSize(u_sky, 0);
  float u = 0.5 + atan(d.x, -d.z) / (2.0 * 3.14159265358979);
  float v = acos(clamp(d.y, -1.0, 1.0)) / 3.14159265358979;
  ivec2 t = clamp(ivec2(int(u * float(size.x)), int(v * float(size.y))), ivec2(0), size - 1);
  return texelFetch(u_sky, t, 0).rgb * u_skyScale;
}
void main() {
  int tx = int(gl_FragCoord.x);
  int y = int(gl_FragCoord.y);
  int tileRows = 6 * u_n;
  int ly = y - (y / tileRows) * tileRows;
  vec4 point = texelFetch(u_points, ivec2(tx, y / tileRows), 0);
  vec3 fx = texelFetch(u_frameX, ivec2(tx, y / tileRows), 0).xyz;
  vec3 fy = texelFetch(u_frameY, ivec2(tx, y / tileRows), 0).xyz;
  mat3 frame = mat3(fx, fy, cross(fx, fy));
  vec4 a0 = vec4(0.0), a1 = vec4(0.0), a2 = vec4(0.0), a3 = vec4(0.0);
  if (point.w >= 0.0 && !(point.w == 2.0 && ly >= 5 * u_n)) {
    for (int i = 0; i < u_n; ++i) {
      vec4 cw = texelFetch(u_centres, ivec2(i, ly), 0);
      vec3 dir = cw.xyz;
      if (point.w == 0.0 && !(dot(dir, point.xyz) > 0.0)) continue;
      if (point.w == 2.0 && !(dir.z > 0.0)) continue;
      vec4 t = texelFetch(u_radiance, ivec2(tx * u_n + i, y), 0);
      vec4 w = u_fromSolidAngle == 1 ? cw.w * vec4(0.28209479177387814, 0.4886025119029199 * dir.yzx)
                                     : texelFetch(u_weights, ivec2(i, ly), 0);
      vec3 L = t.a == 0.0 ? sky(frame * dir) : t.rgb;
      a0 += vec4(w.x * L, t.a == 2.0 ? 1.0 : 0.0);
      a1 += vec4(w.y * L, 1.0);
      a2 += vec4(w.z * L, 0.0);
      a3 += vec4(w.w * L, 0.0);
    }
  }
  o0 = a0; o1 = a1; o2 = a2; o3 = a3;
}
)";

constexpr const char* kSumFs = R"(#version 330 core
uniform sampler2D u_in0;
uniform sampler2D u_in1;
uniform sampler2D u_in2;
uniform sampler2D u_in3;
uniform int u_count;  // output row y sums input rows y*count .. y*count + count - 1
layout(location = 0) out vec4 o0;
layout(location = 1) out vec4 o1;
layout(location = 2) out vec4 o2;
layout(location = 3) out vec4 o3;
void main() {
  int x = int(gl_FragCoord.x);
  int y = int(gl_FragCoord.y);
  vec4 a0 = vec4(0.0), a1 = vec4(0.0), a2 = vec4(0.0), a3 = vec4(0.0);
  for (int k = 0; k < u_count; ++k) {
    ivec2 p = ivec2(x, y * u_count + k);
    a0 += texelFetch(u_in0, p, 0);
    a1 += texelFetch(u_in1, p, 0);
    a2 += texelFetch(u_in2, p, 0);
    a3 += texelFetch(u_in3, p, 0);
  }
  o0 = a0; o1 = a1; o2 = a2; o3 = a3;
}
)";

struct Vertex {
  float position[3];
  float uv[2];
  float ids[3];       // instance (shape lights: instance count + light), material, flags
  float radiance[3];  // GlRadianceScene::Instance::vertexRadiance
};

gfx::Texture floatTexture(int width, int height, const float* rgba, GLenum format = GL_RGBA32F) {
  gfx::Texture t = gfx::makeTexture();
  glBindTexture(GL_TEXTURE_2D, t.get());
  glTexImage2D(GL_TEXTURE_2D, 0, GLint(format), width, height, 0, GL_RGBA, GL_FLOAT, rgba);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glBindTexture(GL_TEXTURE_2D, 0);
  return t;
}

std::vector<float> rgbToRgba(const float* rgb, size_t count) {
  std::vector<float> out(count * 4, 0.0f);
  for (size_t i = 0; i < count; ++i)
    for (int c = 0; c < 3; ++c) out[i * 4 + size_t(c)] = rgb[i * 3 + size_t(c)];
  return out;
}

// A framebuffer with `count` RGBA32F colour targets of width×height (and a depth buffer where asked).
struct Target {
  int width = 0, height = 0;
  gfx::Texture colour[4];
  gfx::Renderbuffer depth;
  gfx::Framebuffer fbo;
};

Result<Target> makeTarget(int width, int height, int count, bool depth, const char* what, GLenum format = GL_RGBA32F) {
  Target t;
  t.width = width;
  t.height = height;
  GLuint fbo = 0;
  glGenFramebuffers(1, &fbo);
  t.fbo = gfx::Framebuffer(fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  GLenum buffers[4];
  for (int i = 0; i < count; ++i) {
    t.colour[i] = floatTexture(width, height, nullptr, format);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GLenum(GL_COLOR_ATTACHMENT0 + i), GL_TEXTURE_2D, t.colour[i].get(), 0);
    buffers[i] = GLenum(GL_COLOR_ATTACHMENT0 + i);
  }
  glDrawBuffers(count, buffers);
  if (depth) {
    t.depth = gfx::createDepthRenderbuffer(width, height, /*depth24=*/true);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, t.depth.get());
  }
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    char b[16];
    std::snprintf(b, sizeof b, "%04X", status);
    return makeError(std::string("GL capture: ") + what + " (" + std::to_string(count) +
                     (format == GL_RGBA16F ? " RGBA16F" : " RGBA32F") + " targets) is not renderable on this context: framebuffer status 0x" + b +
                     "; the GL capture needs float render targets");
  }
  return t;
}

// The face projection of cube face f (cubeDirection's axes): rows U, V, depth, A.
struct FaceAxes {
  glm::vec3 u, v, a;
};
FaceAxes faceAxes(int face) {
  switch (face) {
    case 0: return {{0, 0, -1}, {0, -1, 0}, {1, 0, 0}};
    case 1: return {{0, 0, 1}, {0, -1, 0}, {-1, 0, 0}};
    case 2: return {{1, 0, 0}, {0, 0, 1}, {0, 1, 0}};
    case 3: return {{1, 0, 0}, {0, 0, -1}, {0, -1, 0}};
    case 4: return {{1, 0, 0}, {0, -1, 0}, {0, 0, 1}};
    default: return {{-1, 0, 0}, {0, -1, 0}, {0, 0, -1}};
  }
}

// A sphere shape light as a UV sphere of `segments` × segments/2 quads, outward counter-clockwise.
// Its vertices lie at r·k with k² = 2π / (segments · sin(2π / segments)): the regular polygon of
// `segments` vertices at that radius has the area of the circle of radius r, so the mesh's
// silhouette neither shrinks (vertices on the sphere: every chord inside it) nor grows on average.
void tessellateSphere(const glm::vec3& centre, float radius, int segments, std::vector<glm::vec3>& pos,
                      std::vector<uint32_t>& tri) {
  const int m = std::max(8, segments + (segments & 1)), rings = m / 2;
  const double pi = 3.14159265358979323846;
  const double k = std::sqrt(2.0 * pi / (double(m) * std::sin(2.0 * pi / double(m))));
  const float r = float(double(radius) * k);
  for (int i = 0; i <= rings; ++i) {
    const double theta = pi * double(i) / double(rings);  // from +Y
    for (int j = 0; j <= m; ++j) {
      const double phi = 2.0 * pi * double(j % m) / double(m);
      const glm::vec3 d(float(std::sin(theta) * std::cos(phi)), float(std::cos(theta)), float(-std::sin(theta) * std::sin(phi)));
      pos.push_back(centre + r * d);
    }
  }
  const uint32_t row = uint32_t(m + 1);
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < m; ++j) {
      const uint32_t a = uint32_t(i) * row + uint32_t(j), b = a + 1, c = a + row, d = c + 1;
      // Seen from outside with +Y up, going round in +phi (towards −Z from +X) is counter-clockwise.
      if (i > 0) tri.insert(tri.end(), {a, c, b});
      if (i + 1 < rings) tri.insert(tri.end(), {b, c, d});
    }
}

// A box shape light as the Embree capture builds it: the unit cube's corners × size through the
// transform, outward counter-clockwise.
void tessellateBox(const glm::mat4& transform, const glm::vec3& size, std::vector<glm::vec3>& pos,
                   std::vector<uint32_t>& tri) {
  static const glm::vec3 corners[8] = {{-0.5f, -0.5f, -0.5f}, {0.5f, -0.5f, -0.5f}, {0.5f, 0.5f, -0.5f},
                                       {-0.5f, 0.5f, -0.5f},  {-0.5f, -0.5f, 0.5f}, {0.5f, -0.5f, 0.5f},
                                       {0.5f, 0.5f, 0.5f},    {-0.5f, 0.5f, 0.5f}};
  static const uint32_t triangles[36] = {0, 2, 1, 0, 3, 2, 4, 5, 6, 4, 6, 7, 0, 1, 5, 0, 5, 4,
                                         3, 6, 2, 3, 7, 6, 0, 4, 7, 0, 7, 3, 1, 2, 6, 1, 6, 5};
  for (const glm::vec3& c : corners) pos.push_back(glm::vec3(transform * glm::vec4(c * size, 1.0f)));
  tri.assign(std::begin(triangles), std::end(triangles));
}

}  // namespace

struct GlCapture::Impl {
  std::unique_ptr<platform::HeadlessContext> context;
  GlCaptureSetup setup;
  Bounds bounds;
  gfx::Buffer vbo, ibo, faceIbo;  // ibo: every triangle; faceIbo: a batch's face lists (culling)
  gfx::VertexArray vao, emptyVao;
  GLsizei indexCount = 0;
  std::vector<Vertex> vertices;  // before the field's uv mapping
  std::vector<glm::vec2> uv1;    // per vertex, as imported
  std::vector<uint32_t> indices;
  std::unique_ptr<gfx::Program> render, project, sum;
  gfx::Texture field, instanceTex, materialTex, skyTex;
  bool skyImage = false;
  glm::vec3 skyColor{0.0f};
  float skyScale = 1.0f;
  int instanceCount = 0, materialCount = 0, shapeLightCount = 0;
  GLsizei meshIndexCount = 0;       // indices of the meshes; the shape lights' follow
  std::vector<int> vertexInstance;  // Scene instance of each vertex (-1: a shape light)
  std::vector<int> vertexPrimitive; // primitive within the instance's mesh
  std::vector<uint32_t> vertexLocal; // vertex within that primitive
  std::vector<uint8_t> vertexHasUv;
  // Per cube resolution: weights and centres.
  int layoutN = 0;
  gfx::Texture weightTex, centreTex;
  CubeLayout layout;
  std::string info;
  // Runs of kClusterTriangles consecutive triangles of the index buffer with their world bounds:
  // each face first skips the clusters wholly outside its frustum or below the point's surface,
  // then tests the triangles of the rest one by one.
  struct Cluster {
    glm::vec3 lo, hi;
    GLsizei first = 0, count = 0;  // indices
  };
  static constexpr size_t kClusterTriangles = 32;
  std::vector<Cluster> clusters;
  struct Targets {
    Target atlas, rowSums, faceSums, pointSums;
  };
  std::unique_ptr<Targets> targets;
  glm::ivec3 targetsKey{0};

  Status build(const Scene& scene);
  Status uploadLayout(int n);
};

Status GlCapture::Impl::build(const Scene& scene) {
  for (size_t ii = 0; ii < scene.instances.size(); ++ii) {
    const Instance& inst = scene.instances[ii];
    if (inst.dynamic && !setup.includeDynamic) continue;
    if (inst.mesh < 0 || size_t(inst.mesh) >= scene.meshes.size()) continue;
    for (const Primitive& prim : scene.meshes[size_t(inst.mesh)].primitives) {
      const uint32_t base = uint32_t(vertices.size());
      int flags = 0;
      if (prim.material >= 0 && size_t(prim.material) < scene.materials.size() &&
          scene.materials[size_t(prim.material)].doubleSided)
        flags |= 2;
      for (size_t k = 0; k < prim.positions.size(); ++k) {
        glm::vec3 p = glm::vec3(inst.transform * glm::vec4(prim.positions[k], 1.0f));
        bounds.extend(p);
        Vertex v{{p.x, p.y, p.z}, {0.0f, 0.0f}, {float(ii), float(prim.material), float(flags)}, {0.0f, 0.0f, 0.0f}};
        vertices.push_back(v);
        uv1.push_back(k < prim.uv1.size() ? prim.uv1[k] : glm::vec2(0.0f));
        vertexInstance.push_back(int(ii));
        vertexPrimitive.push_back(int(&prim - scene.meshes[size_t(inst.mesh)].primitives.data()));
        vertexLocal.push_back(uint32_t(k));
        vertexHasUv.push_back(k < prim.uv1.size() ? 1 : 0);
      }
      for (uint32_t i : prim.indices) indices.push_back(base + i);
    }
  }
  instanceCount = int(scene.instances.size());
  materialCount = int(scene.materials.size());
  meshIndexCount = GLsizei(indices.size());
  // Shape lights after the meshes: instance id instanceCount + light (their radiance follows the
  // instances' in u_instances), no material, double-sided (they send from both sides).
  shapeLightCount = int(scene.shapeLights.size());
  for (size_t li = 0; li < scene.shapeLights.size(); ++li) {
    const ShapeLight& light = scene.shapeLights[li];
    std::vector<glm::vec3> pos;
    std::vector<uint32_t> tri;
    if (light.type == ShapeType::Sphere) {
      tessellateSphere(glm::vec3(light.transform[3]), light.radius, setup.sphereSegments, pos, tri);
    } else {
      tessellateBox(light.transform, light.size, pos, tri);
    }
    const uint32_t base = uint32_t(vertices.size());
    for (const glm::vec3& p : pos) {
      bounds.extend(p);
      vertices.push_back(Vertex{{p.x, p.y, p.z}, {0.0f, 0.0f}, {float(instanceCount + int(li)), -1.0f, 2.0f}, {0.0f, 0.0f, 0.0f}});
      uv1.push_back(glm::vec2(0.0f));
      vertexInstance.push_back(-1);
      vertexPrimitive.push_back(-1);
      vertexLocal.push_back(0);
      vertexHasUv.push_back(0);
    }
    for (uint32_t i : tri) indices.push_back(base + i);
  }

  auto r = gfx::linkProgram(gfx::FeatureLevel::Gl3, {}, "gl_capture.vert", "gl_capture_render.frag", kRenderVs, kRenderFs);
  if (!r) return r.error();
  render = std::move(*r);
  auto p = gfx::linkProgram(gfx::FeatureLevel::Gl3, {}, "gl_capture_quad.vert", "gl_capture_project.frag", kQuadVs, kProjectFs);
  if (!p) return p.error();
  project = std::move(*p);
  auto s = gfx::linkProgram(gfx::FeatureLevel::Gl3, {}, "gl_capture_quad.vert", "gl_capture_sum.frag", kQuadVs, kSumFs);
  if (!s) return s.error();
  sum = std::move(*s);

  GLuint vaos[2] = {0, 0};
  glGenVertexArrays(2, vaos);
  vao = gfx::VertexArray(vaos[0]);
  // Clusters of the meshes, then of the shape lights (an occlusionOnly capture skips the latter).
  for (size_t t = 0; t < indices.size() / 3;) {
    const size_t end = t < size_t(meshIndexCount) / 3 ? size_t(meshIndexCount) / 3 : indices.size() / 3;
    Cluster c;
    c.first = GLsizei(t * 3);
    c.count = GLsizei(std::min(kClusterTriangles, end - t) * 3);
    c.lo = c.hi = glm::vec3(vertices[indices[t * 3]].position[0], vertices[indices[t * 3]].position[1],
                            vertices[indices[t * 3]].position[2]);
    t += size_t(c.count) / 3;
    for (GLsizei k = 0; k < c.count; ++k) {
      const float* q = vertices[indices[size_t(c.first + k)]].position;
      c.lo = glm::min(c.lo, glm::vec3(q[0], q[1], q[2]));
      c.hi = glm::max(c.hi, glm::vec3(q[0], q[1], q[2]));
    }
    clusters.push_back(c);
  }
  emptyVao = gfx::VertexArray(vaos[1]);
  vbo = gfx::makeBuffer();
  ibo = gfx::makeBuffer();
  faceIbo = gfx::makeBuffer();
  glBindVertexArray(vao.get());
  glBindBuffer(GL_ARRAY_BUFFER, vbo.get());
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(vertices.size() * sizeof(Vertex)), vertices.data(), GL_STATIC_DRAW);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ibo.get());
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(indices.size() * sizeof(uint32_t)), indices.data(), GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex), reinterpret_cast<void*>(offsetof(Vertex, position)));
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, sizeof(Vertex), reinterpret_cast<void*>(offsetof(Vertex, uv)));
  glEnableVertexAttribArray(2);
  glVertexAttribPointer(2, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex), reinterpret_cast<void*>(offsetof(Vertex, ids)));
  glEnableVertexAttribArray(3);
  glVertexAttribPointer(3, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex), reinterpret_cast<void*>(offsetof(Vertex, radiance)));
  glBindVertexArray(0);
  indexCount = GLsizei(indices.size());

  if (GLenum e = glGetError(); e != GL_NO_ERROR) return makeError("GL capture: GL error " + std::to_string(e) + " uploading the scene");
  return {};
}

Status GlCapture::Impl::uploadLayout(int n) {
  if (layoutN == n) return {};
  layout = makeCubeLayout(n);
  std::vector<float> w(size_t(n) * size_t(6 * n) * 4), c(w.size());
  for (int f = 0; f < 6; ++f)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const size_t k = layout.index(f, i, j);  // = row (f·n + j) of the N×6N texture, column i
        for (int q = 0; q < 4; ++q) w[k * 4 + size_t(q)] = float(layout.weights[k][size_t(q)]);
        for (int q = 0; q < 3; ++q) c[k * 4 + size_t(q)] = layout.centres[k][q];
        c[k * 4 + 3] = float(layout.solidAngles[k]);
      }
  weightTex = floatTexture(n, 6 * n, w.data());
  centreTex = floatTexture(n, 6 * n, c.data());
  layoutN = n;
  return {};
}

GlCapture::GlCapture(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

GlCapture::~GlCapture() {
  if (impl_ && impl_->context) {
    impl_->context->makeCurrent();
    Impl& m = *impl_;
    m.render.reset();
    m.project.reset();
    m.sum.reset();
    m.vbo.reset(); m.ibo.reset(); m.faceIbo.reset(); m.vao.reset(); m.emptyVao.reset();
    m.field.reset(); m.instanceTex.reset(); m.materialTex.reset(); m.skyTex.reset();
    m.weightTex.reset(); m.centreTex.reset();
    m.targets.reset();
    m.context->releaseCurrent();
  }
}

Result<std::unique_ptr<GlCapture>> GlCapture::create(const Scene& scene, const GlCaptureSetup& setup) {
  platform::ContextOptions co;
  co.debug = setup.debugContext;
  auto context = platform::createHeadlessContext(platform::Api::GL3, co);
  if (!context)
    return makeError("GL capture: no GL 3.3 core context (it needs float render targets and texelFetch): " +
                     context.error().message);
  auto impl = std::make_unique<Impl>();
  impl->context = std::move(*context);
  impl->setup = setup;
  const char* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  const char* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  impl->info = std::string("GL ") + (version ? version : "?") + ", " + (renderer ? renderer : "?") + ", " +
               impl->context->providerName();
  Status s = impl->build(scene);
  if (!s) return s.error();
  auto capture = std::unique_ptr<GlCapture>(new GlCapture(std::move(impl)));
  GlRadianceScene black;
  Status f = capture->setRadiance(black);
  if (!f) return f.error();
  return capture;
}

std::string GlCapture::deviceInfo() const { return impl_->info; }

Status GlCapture::setRadiance(const GlRadianceScene& field) {
  Impl& m = *impl_;
  if (!m.context->makeCurrent()) return makeError("GL capture: cannot make its context current");
  GLint maxSize = 0;
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxSize);
  // Pages stacked vertically into one texture, each with a one-texel border that repeats its edge,
  // so that a bilinear read (field.bilinear) clamps at the page's edge as the radiosity's CPU
  // shader does instead of blending in the next page.
  int width = 1, height = 0;
  std::vector<int> pageY;
  for (const GlRadiancePage& p : field.pages) {
    if (p.width <= 0 || p.height <= 0 || p.rgb.size() < size_t(p.width) * size_t(p.height) * 3)
      return makeError("GL capture: a radiance page has no data for its size");
    pageY.push_back(height + 1);
    width = std::max(width, p.width + 2);
    height += p.height + 2;
  }
  height = std::max(height, 1);
  if (width > maxSize || height > maxSize)
    return makeError("GL capture: the stacked radiance pages (" + std::to_string(width) + "x" + std::to_string(height) +
                     ") exceed GL_MAX_TEXTURE_SIZE " + std::to_string(maxSize));
  std::vector<float> stacked(size_t(width) * size_t(height) * 4, 0.0f);
  for (size_t pi = 0; pi < field.pages.size(); ++pi) {
    const GlRadiancePage& p = field.pages[pi];
    for (int y = -1; y <= p.height; ++y)
      for (int x = -1; x <= p.width; ++x) {
        const size_t from = size_t(std::clamp(y, 0, p.height - 1)) * size_t(p.width) + size_t(std::clamp(x, 0, p.width - 1));
        for (int c = 0; c < 3; ++c)
          stacked[(size_t(pageY[pi] + y) * size_t(width) + size_t(x + 1)) * 4 + size_t(c)] = p.rgb[from * 3 + size_t(c)];
      }
  }
  m.field = floatTexture(width, height, stacked.data());
  if (field.bilinear) {
    glBindTexture(GL_TEXTURE_2D, m.field.get());
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glBindTexture(GL_TEXTURE_2D, 0);
  }

  // Vertex uvs into the stacked texture, and the has-page flag.
  std::vector<Vertex> v = m.vertices;
  for (size_t k = 0; k < v.size(); ++k) {
    const int ii = m.vertexInstance[k];
    int flags = int(v[k].ids[2] + 0.5f) & 2;
    if (size_t(ii) < field.instances.size()) {
      const auto& vr = field.instances[size_t(ii)].vertexRadiance;
      const size_t pi = size_t(m.vertexPrimitive[k]);
      if (pi < vr.size() && m.vertexLocal[k] < vr[pi].size())
        for (int c = 0; c < 3; ++c) v[k].radiance[c] = vr[pi][m.vertexLocal[k]][c];
    }
    if (size_t(ii) < field.instances.size() && m.vertexHasUv[k]) {
      const GlRadianceScene::Instance& fi = field.instances[size_t(ii)];
      if (fi.page >= 0 && size_t(fi.page) < field.pages.size()) {
        const GlRadiancePage& p = field.pages[size_t(fi.page)];
        const glm::vec2 uv = m.uv1[k] * fi.uvScale + fi.uvOffset;
        v[k].uv[0] = (1.0f + uv.x * float(p.width)) / float(width);
        v[k].uv[1] = (float(pageY[size_t(fi.page)]) + uv.y * float(p.height)) / float(height);
        flags |= 1;
      }
    }
    v[k].ids[2] = float(flags);
  }
  glBindBuffer(GL_ARRAY_BUFFER, m.vbo.get());
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(v.size() * sizeof(Vertex)), v.data(), GL_STATIC_DRAW);
  glBindBuffer(GL_ARRAY_BUFFER, 0);

  // The instances' uniform radiance, then the shape lights'.
  const int instanceTexels = std::max(1, m.instanceCount + m.shapeLightCount);
  std::vector<float> inst(size_t(instanceTexels) * 4, 0.0f);
  for (size_t i = 0; i < field.instances.size() && i < size_t(m.instanceCount); ++i)
    for (int c = 0; c < 3; ++c) inst[i * 4 + size_t(c)] = field.instances[i].radiance[c];
  for (size_t i = 0; i < field.shapeLightRadiance.size() && i < size_t(m.shapeLightCount); ++i)
    for (int c = 0; c < 3; ++c) inst[(size_t(m.instanceCount) + i) * 4 + size_t(c)] = field.shapeLightRadiance[i][c];
  if (instanceTexels > maxSize) return makeError("GL capture: more instances and shape lights than GL_MAX_TEXTURE_SIZE");
  m.instanceTex = floatTexture(instanceTexels, 1, inst.data());
  std::vector<float> mat(size_t(std::max(1, m.materialCount)) * 4, 0.0f);
  for (size_t i = 0; i < field.materialEmissive.size() && i < size_t(m.materialCount); ++i)
    for (int c = 0; c < 3; ++c) mat[i * 4 + size_t(c)] = field.materialEmissive[i][c];
  m.materialTex = floatTexture(std::max(1, m.materialCount), 1, mat.data());
  if (std::max(m.instanceCount, m.materialCount) > maxSize)
    return makeError("GL capture: more instances or materials than GL_MAX_TEXTURE_SIZE");

  m.skyColor = field.sky;
  m.skyScale = field.skyScale;
  m.skyImage = field.skyWidth > 0 && field.skyHeight > 0 &&
               field.skyRgb.size() >= size_t(field.skyWidth) * size_t(field.skyHeight) * 3;
  if (m.skyImage) {
    if (field.skyWidth > maxSize || field.skyHeight > maxSize) return makeError("GL capture: sky image too large");
    auto rgba = rgbToRgba(field.skyRgb.data(), size_t(field.skyWidth) * size_t(field.skyHeight));
    m.skyTex = floatTexture(field.skyWidth, field.skyHeight, rgba.data());
  } else {
    float zero[4] = {0, 0, 0, 0};
    m.skyTex = floatTexture(1, 1, zero);
  }
  if (GLenum e = glGetError(); e != GL_NO_ERROR)
    return makeError("GL capture: GL error " + std::to_string(e) + " uploading the radiance field");
  return {};
}

Result<CaptureResult> GlCapture::capture(const std::vector<CapturePoint>& points, const CaptureOptions& options) {
  Impl& m = *impl_;
  if (options.sampler != CaptureSampler::Cube || options.jitter || options.adaptiveRays)
    return makeError("GL capture: only the Cube sampler without jitter or adaptive rays is rendered");
  const int n = options.cubeResolution;
  if (n < 1) return makeError("GL capture: cubeResolution must be at least 1");
  const auto start = std::chrono::steady_clock::now();
  if (!m.context->makeCurrent()) return makeError("GL capture: cannot make its context current");
  GLint maxSize = 0;
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxSize);
  if (6 * n > maxSize) return makeError("GL capture: a 6N tile exceeds GL_MAX_TEXTURE_SIZE");
  Status ls = m.uploadLayout(n);
  if (!ls) return ls.error();

  // Tile grid: columns × rows of N × 6N tiles.
  const int batch = std::max(1, std::min<int>(m.setup.maxPointsPerBatch, int(std::max<size_t>(points.size(), 1))));
  const int cols = std::max(1, std::min({batch, maxSize / n, 64}));
  const int rows = std::max(1, std::min((batch + cols - 1) / cols, maxSize / (6 * n)));
  const int perBatch = cols * rows;
  // The targets stay from one call to the next of the same tile grid (a bake calls the capture once
  // per batch of texels with the same resolution): allocating and first touching them costs more
  // than a batch's reduction.
  if (!m.targets || m.targetsKey != glm::ivec3(cols, rows, n)) {
    // (The tile grid and the atlas format fix the targets; the format is fixed per GlCapture.)
    m.targets.reset();
    auto atlasT = makeTarget(cols * n, rows * 6 * n, 1, true, "the face atlas", m.setup.halfFloatAtlas ? GL_RGBA16F : GL_RGBA32F);
    if (!atlasT) return atlasT.error();
    auto rowT = makeTarget(cols, rows * 6 * n, 4, false, "the row sums");
    if (!rowT) return rowT.error();
    auto faceT = makeTarget(cols, rows * 6, 4, false, "the face sums");
    if (!faceT) return faceT.error();
    auto pointT = makeTarget(cols, rows, 4, false, "the point sums");
    if (!pointT) return pointT.error();
    m.targets = std::make_unique<Impl::Targets>(Impl::Targets{std::move(*atlasT), std::move(*rowT), std::move(*faceT), std::move(*pointT)});
    m.targetsKey = glm::ivec3(cols, rows, n);
  }
  Target* atlas = &m.targets->atlas;
  Target* rowSums = &m.targets->rowSums;
  Target* faceSums = &m.targets->faceSums;
  Target* pointSums = &m.targets->pointSums;

  CaptureResult result;
  result.sh.resize(points.size());
  result.backFaceFraction.assign(points.size(), 0.0f);
  result.stoppedEarly.assign(points.size(), 0);

  glDisable(GL_CULL_FACE);
  glDisable(GL_BLEND);
  glDisable(GL_SCISSOR_TEST);
  glFrontFace(GL_CCW);
  const float nearPlane = std::max(1e-7f, m.setup.nearFraction * std::max(options.normalOffset, 1e-6f));
  FaceAxes cubeAxes[6];
  int frontIsCcw[6];
  for (int f = 0; f < 6; ++f) {
    cubeAxes[f] = faceAxes(f);
    // A right-handed camera (det[U; V; A] = −1) keeps the winding: CCW front faces stay CCW. A
    // point's cube frame is a rotation, so its faces keep the handedness of the world's.
    frontIsCcw[f] = glm::determinant(glm::mat3(cubeAxes[f].u, cubeAxes[f].v, cubeAxes[f].a)) < 0.0f ? 1 : 0;
  }
  // Shape lights do not occlude an occlusionOnly capture (the Embree occlusion rays ignore them).
  const GLsizei drawnIndices = options.occlusionOnly ? m.meshIndexCount : m.indexCount;
  std::vector<uint32_t> faceIndices;  // the batch's faces' triangles
  constexpr size_t kMaxFaceIndices = size_t(1) << 22;  // 16 MiB of indices per upload
  struct FacePlan {
    bool drawn = false;
    int i0 = 0, i1 = 0, j0 = 0, j1 = 0;  // scissor, texels of the face
    size_t first = 0, count = 0;         // in faceIndices
  };
  struct PointPlan {
    bool planned = false;
    glm::vec3 eye{0.0f};
    FaceAxes axes[6];  // the faces' world axes (the point's cube frame)
    float invFar = 0.0f, za = 0.0f, zb = 0.0f;
    FacePlan plan[6];
  };
  std::vector<PointPlan> pointPlans(static_cast<size_t>(perBatch));
  std::vector<float> pointData(size_t(perBatch) * 4), frameX(size_t(perBatch) * 4), frameY(size_t(perBatch) * 4);
  std::vector<glm::mat3> frames(static_cast<size_t>(perBatch));
  std::vector<float> readback[4];
  for (auto& r : readback) r.resize(size_t(perBatch) * 4);

  for (size_t first = 0; first < points.size(); first += size_t(perBatch)) {
    const size_t count = std::min(points.size() - first, size_t(perBatch));
    // 1. Render.
    glBindFramebuffer(GL_FRAMEBUFFER, atlas->fbo.get());
    glViewport(0, 0, atlas->width, atlas->height);
    glClearColor(0, 0, 0, 0);
    glClearDepth(1.0);
    glDepthMask(GL_TRUE);
    if (!m.setup.clearPerFace) glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    const bool scissor = m.setup.cullClusters || m.setup.clearPerFace;
    if (scissor) glEnable(GL_SCISSOR_TEST);
    glUseProgram(m.render->name());
    glActiveTexture(GLenum(GL_TEXTURE0 + m.render->samplerUnit("u_field")));
    glBindTexture(GL_TEXTURE_2D, m.field.get());
    glActiveTexture(GLenum(GL_TEXTURE0 + m.render->samplerUnit("u_instances")));
    glBindTexture(GL_TEXTURE_2D, m.instanceTex.get());
    glActiveTexture(GLenum(GL_TEXTURE0 + m.render->samplerUnit("u_materials")));
    glBindTexture(GL_TEXTURE_2D, m.materialTex.get());
    glBindVertexArray(m.vao.get());
    // The VAO's index buffer: the batch's face lists where culling, else every triangle.
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, m.setup.cullClusters ? m.faceIbo.get() : m.ibo.get());
    const GLint uClip = m.render->uniform("u_clip"), uEye = m.render->uniform("u_eye");
    const GLint uInvFar = m.render->uniform("u_invFar"), uFront = m.render->uniform("u_frontIsCcw");
    std::fill(pointData.begin(), pointData.end(), -1.0f);
    std::fill(frameX.begin(), frameX.end(), 0.0f);
    std::fill(frameY.begin(), frameY.end(), 0.0f);
    // Plan points until their face lists reach kMaxFaceIndices (large scenes), upload the lists
    // once, draw those points; repeat.
    for (size_t kBegin = 0, kEnd = 0; kBegin < count; kBegin = kEnd) {
      faceIndices.clear();
      for (kEnd = kBegin; kEnd < count && faceIndices.size() < kMaxFaceIndices; ++kEnd) {
        const size_t k = kEnd;
        const CapturePoint& p = points[first + k];
        // The point's cube frame (world axes for probes); the reduction tests the hemisphere and
        // weighs in the cube's frame, and the sums turn back to the world's below.
        const bool turned = options.cubeFrame != CubeFrame::World && !p.fullSphere;
        const uint64_t key = p.sampleKey == CapturePoint::kIndexKey ? uint64_t(first + k) : p.sampleKey;
        const glm::mat3 frame = turned ? cubeFrameMatrix(options.cubeFrame, p.normal, options.seed, key) : glm::mat3(1.0f);
        frames[k] = frame;
        const glm::vec3 cubeNormal = turned ? glm::vec3(0.0f, 0.0f, 1.0f) : p.normal;
        float* pd = &pointData[k * 4];
        pd[0] = cubeNormal.x; pd[1] = cubeNormal.y; pd[2] = cubeNormal.z;
        pd[3] = p.fullSphere ? 1.0f : turned ? 2.0f : 0.0f;
        for (int c = 0; c < 3; ++c) {
          frameX[k * 4 + size_t(c)] = frame[0][c];
          frameY[k * 4 + size_t(c)] = frame[1][c];
        }
        pointPlans[k] = PointPlan{};
        if (m.indexCount == 0 && !m.setup.clearPerFace) continue;
        pointPlans[k].planned = true;
        // The eye moves along the normal as the Embree rays' origins do.
        const glm::vec3 eye = p.position + p.normal * options.normalOffset;
        float farDist = 0.0f;
        for (int c = 0; c < 8; ++c) {
          glm::vec3 corner((c & 1) ? m.bounds.max.x : m.bounds.min.x, (c & 2) ? m.bounds.max.y : m.bounds.min.y,
                           (c & 4) ? m.bounds.max.z : m.bounds.min.z);
          farDist = std::max(farDist, glm::length(corner - eye));
        }
        farDist = farDist * 1.01f + 1e-3f;
        PointPlan& pp = pointPlans[k];
        pp.eye = eye;
        for (int f = 0; f < 6; ++f) pp.axes[f] = {frame * cubeAxes[f].u, frame * cubeAxes[f].v, frame * cubeAxes[f].a};
        pp.invFar = 1.0f / farDist;
        // The depth row maps axis distance near..far to −1..1 (clipping only: depth is written linear).
        pp.za = (farDist + nearPlane) / (farDist - nearPlane);
        pp.zb = -2.0f * farDist * nearPlane / (farDist - nearPlane);
        FacePlan* plan = pp.plan;
        // Per face: is it drawn, its scissor, and (culling) the triangles that can cover one of its
        // kept texels.
        for (int f = 0; f < 6; ++f) {
          const FaceAxes& ax = pp.axes[f];
          if (turned && f == 5) continue;  // −Z: wholly below the surface
          if (!p.fullSphere) {
            // A face whose four corners lie on or below the surface holds no texel above it.
            bool any = false;
            for (int c = 0; c < 4 && !any; ++c) {
              const glm::vec3 d = ax.a + ax.u * ((c & 1) ? 1.0f : -1.0f) + ax.v * ((c & 2) ? 1.0f : -1.0f);
              any = glm::dot(d, p.normal) > 0.0f;
            }
            if (!any) continue;
          }
          FacePlan& fp = plan[f];
          // Scissor to the texels the reduction keeps: on a hemisphere point's face, those whose
          // centre is above the surface lie in the half-plane n·A + s·n·U + t·n·V > 0 of face
          // coordinates; the scissor is the bounding box of the face square clipped to it, one
          // texel wider each side. The texels outside are never read (the reduction drops them).
          int i0 = 0, i1 = n - 1, j0 = 0, j1 = n - 1;
          if (!p.fullSphere && m.setup.cullClusters) {
            const float c0 = glm::dot(ax.a, p.normal), cs = glm::dot(ax.u, p.normal), ct = glm::dot(ax.v, p.normal);
            const glm::vec2 sq[4] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
            glm::vec2 lo(2.0f), hi(-2.0f);
            for (int c = 0; c < 4; ++c) {
              const glm::vec2 a0 = sq[c], a1 = sq[(c + 1) % 4];
              const float f0 = c0 + cs * a0.x + ct * a0.y, f1 = c0 + cs * a1.x + ct * a1.y;
              if (f0 >= 0.0f) { lo = glm::min(lo, a0); hi = glm::max(hi, a0); }
              if ((f0 < 0.0f) != (f1 < 0.0f)) {
                const glm::vec2 x = a0 + (a1 - a0) * (f0 / (f0 - f1));
                lo = glm::min(lo, x);
                hi = glm::max(hi, x);
              }
            }
            const float h = 2.0f / float(n);
            i0 = std::max(0, int(std::floor((lo.x + 1.0f) / h)) - 1);
            i1 = std::min(n - 1, int(std::ceil((hi.x + 1.0f) / h)) + 1);
            j0 = std::max(0, int(std::floor((lo.y + 1.0f) / h)) - 1);
            j1 = std::min(n - 1, int(std::ceil((hi.y + 1.0f) / h)) + 1);
            if (i1 < i0 || j1 < j0) continue;
          }
          fp.drawn = true;
          fp.i0 = i0; fp.i1 = i1; fp.j0 = j0; fp.j1 = j1;
          fp.first = faceIndices.size();
          if (!m.setup.cullClusters) {
            fp.first = 0;
            fp.count = size_t(drawnIndices);
            continue;
          }
          // Only the triangles that can cover a texel of this face: a cluster whose bounds lie wholly
          // outside one of the face pyramid's four side planes (|v·U| ≤ v·A, |v·V| ≤ v·A, with a
          // margin) or (a hemisphere point) on or below the plane through the eye normal to n, whose
          // texels the reduction drops, is skipped; in the others, so is each triangle whose three
          // vertices lie outside one same side plane, behind the eye, or below that plane. The rest
          // keep their order: the same pixels as drawing everything (tested).
          const glm::vec3 planes[5] = {ax.a - ax.u, ax.a + ax.u, ax.a - ax.v, ax.a + ax.v, p.normal};
          const int planeCount = p.fullSphere ? 4 : 5;
          auto code = [&](uint32_t vi) {
            const float* q = m.vertices[vi].position;
            const glm::vec3 r = glm::vec3(q[0], q[1], q[2]) - eye;
            const float margin = -1e-4f * (glm::length(r) + 1e-3f);
            unsigned bits = 0;
            for (int pl = 0; pl < 4; ++pl)
              if (glm::dot(r, planes[pl]) < margin) bits |= 1u << pl;
            if (planeCount == 5 && glm::dot(r, p.normal) < 0.0f) bits |= 16u;
            if (glm::dot(r, ax.a) < 0.0f) bits |= 32u;
            return bits;
          };
          for (const Impl::Cluster& c : m.clusters) {
            if (c.first >= drawnIndices) break;  // an occlusionOnly capture: the shape lights do not occlude
            const glm::vec3 lo = c.lo - eye, hi = c.hi - eye;
            bool outside = false;
            for (int q = 0; q < planeCount && !outside; ++q) {
              const glm::vec3& pl = planes[q];
              // The box corner furthest along the plane's normal.
              const glm::vec3 far(pl.x > 0.0f ? hi.x : lo.x, pl.y > 0.0f ? hi.y : lo.y, pl.z > 0.0f ? hi.z : lo.z);
              outside = glm::dot(far, pl) < (q == 4 ? 0.0f : -1e-4f * (glm::length(far) + 1e-3f));
            }
            if (outside) continue;
            for (GLsizei t = c.first; t < c.first + c.count; t += 3) {
              const uint32_t a = m.indices[size_t(t)], b = m.indices[size_t(t) + 1], cc = m.indices[size_t(t) + 2];
              if ((code(a) & code(b) & code(cc)) != 0) continue;
              faceIndices.insert(faceIndices.end(), {a, b, cc});
            }
          }
          fp.count = faceIndices.size() - fp.first;
        }
      }
      // All the batch's face lists in one upload, then the draws.
      if (!faceIndices.empty())
        glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(faceIndices.size() * sizeof(uint32_t)), faceIndices.data(), GL_STREAM_DRAW);
      for (size_t k = kBegin; k < kEnd; ++k) {
        const PointPlan& pp = pointPlans[k];
        if (!pp.planned) continue;
        const int tx = int(k) % cols, ty = int(k) / cols;
        glUniform3f(uEye, pp.eye.x, pp.eye.y, pp.eye.z);
        glUniform1f(uInvFar, pp.invFar);
        const float za = pp.za, zb = pp.zb;
        for (int f = 0; f < 6; ++f) {
          const FacePlan& fp = pp.plan[f];
          if (!fp.drawn) continue;
          const FaceAxes& ax = pp.axes[f];
          glViewport(tx * n, (ty * 6 + f) * n, n, n);
          if (scissor) {
            glScissor(tx * n + fp.i0, (ty * 6 + f) * n + fp.j0, fp.i1 - fp.i0 + 1, fp.j1 - fp.j0 + 1);
            // Every texel the reduction reads lies inside the scissor: clear just that.
            if (m.setup.clearPerFace) glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
          }
          if (fp.count == 0) continue;
          glm::mat4 clip(0.0f);  // column-major: clip[col][row]
          for (int c = 0; c < 3; ++c) {
            clip[c][0] = ax.u[c];
            clip[c][1] = ax.v[c];
            clip[c][2] = za * ax.a[c];
            clip[c][3] = ax.a[c];
          }
          clip[3][2] = zb;
          glUniformMatrix4fv(uClip, 1, GL_FALSE, &clip[0][0]);
          glUniform1i(uFront, frontIsCcw[f]);
          glDrawElements(GL_TRIANGLES, GLsizei(fp.count), GL_UNSIGNED_INT, reinterpret_cast<void*>(fp.first * sizeof(uint32_t)));
        }
      }
    }
    glBindVertexArray(0);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_DEPTH_TEST);
    gfx::Texture pointsTex = floatTexture(cols, rows, pointData.data());
    gfx::Texture frameXTex = floatTexture(cols, rows, frameX.data()), frameYTex = floatTexture(cols, rows, frameY.data());

    // 2. Project and sum rows.
    glBindFramebuffer(GL_FRAMEBUFFER, rowSums->fbo.get());
    glViewport(0, 0, rowSums->width, rowSums->height);
    glUseProgram(m.project->name());
    auto bindUnit = [](const gfx::Program& prog, const char* name, GLuint tex) {
      const int unit = prog.samplerUnit(name);
      if (unit < 0) return;
      glActiveTexture(GLenum(GL_TEXTURE0 + unit));
      glBindTexture(GL_TEXTURE_2D, tex);
    };
    bindUnit(*m.project, "u_radiance", atlas->colour[0].get());
    bindUnit(*m.project, "u_weights", m.weightTex.get());
    bindUnit(*m.project, "u_centres", m.centreTex.get());
    bindUnit(*m.project, "u_points", pointsTex.get());
    bindUnit(*m.project, "u_frameX", frameXTex.get());
    bindUnit(*m.project, "u_frameY", frameYTex.get());
    bindUnit(*m.project, "u_sky", m.skyTex.get());
    glUniform1i(m.project->uniform("u_n"), n);
    glUniform1i(m.project->uniform("u_fromSolidAngle"), m.setup.projectFromSolidAngle ? 1 : 0);
    glUniform1i(m.project->uniform("u_skyImage"), m.skyImage ? 1 : 0);
    glUniform3f(m.project->uniform("u_skyColor"), m.skyColor.x, m.skyColor.y, m.skyColor.z);
    glUniform1f(m.project->uniform("u_skyScale"), m.skyScale);
    glBindVertexArray(m.emptyVao.get());
    glDrawArrays(GL_TRIANGLES, 0, 3);

    // 3. N rows per face, then 6 faces per point.
    glUseProgram(m.sum->name());
    auto sumPass = [&](const Target& in, const Target& out, int rowsPerOutput) {
      glBindFramebuffer(GL_FRAMEBUFFER, out.fbo.get());
      glViewport(0, 0, out.width, out.height);
      const char* names[4] = {"u_in0", "u_in1", "u_in2", "u_in3"};
      for (int i = 0; i < 4; ++i) bindUnit(*m.sum, names[i], in.colour[i].get());
      glUniform1i(m.sum->uniform("u_count"), rowsPerOutput);
      glDrawArrays(GL_TRIANGLES, 0, 3);
    };
    sumPass(*rowSums, *faceSums, n);
    sumPass(*faceSums, *pointSums, 6);
    glBindVertexArray(0);

    // Read back 4 RGBA floats per point.
    glBindFramebuffer(GL_READ_FRAMEBUFFER, pointSums->fbo.get());
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    for (int i = 0; i < 4; ++i) {
      glReadBuffer(GLenum(GL_COLOR_ATTACHMENT0 + i));
      glReadPixels(0, 0, cols, rows, GL_RGBA, GL_FLOAT, readback[i].data());
    }
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    for (int u = 0; u < 4; ++u) {
      glActiveTexture(GLenum(GL_TEXTURE0 + u));
      glBindTexture(GL_TEXTURE_2D, 0);
    }
    glActiveTexture(GL_TEXTURE0);
    glUseProgram(0);
    if (GLenum e = glGetError(); e != GL_NO_ERROR)
      return makeError("GL capture: GL error " + std::to_string(e) + " in a capture batch");
    for (size_t k = 0; k < count; ++k) {
      math::Sh1Rgb& sh = result.sh[first + k];
      for (int c = 0; c < 4; ++c) sh.c[size_t(c)] = glm::vec3(readback[c][k * 4], readback[c][k * 4 + 1], readback[c][k * 4 + 2]);
      if (frames[k] != glm::mat3(1.0f)) {
        // The linear band (Y1·y, Y1·z, Y1·x) is a vector in the cube's frame: turn it to the world's.
        for (int ch = 0; ch < 3; ++ch) {
          const glm::vec3 l = frames[k] * glm::vec3(sh.c[3][ch], sh.c[1][ch], sh.c[2][ch]);
          sh.c[1][ch] = l.y;
          sh.c[2][ch] = l.z;
          sh.c[3][ch] = l.x;
        }
      }
      const float back = readback[0][k * 4 + 3], kept = readback[1][k * 4 + 3];
      result.backFaceFraction[first + k] = kept > 0.0f ? back / kept : 0.0f;
      result.stats.rays += uint64_t(std::llround(double(kept)));
      result.stats.backFaceHits += uint64_t(std::llround(double(back)));
    }
    if (options.progress) options.progress(first + count, points.size());
  }
  result.stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace glim::cook
