#include "runtime/render/renderer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <map>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "runtime/gfx/gl_objects.h"
#include "runtime/math/color.h"
#include "runtime/math/probe_sampling.h"

namespace glim::render {

using gfx::FeatureLevel;
using gfx::ShaderKey;
using quality::ShadowStorage;
using quality::ShadowTier;

namespace {

glm::mat4 toMat4(const std::array<float, 16>& m) { return glm::make_mat4(m.data()); }

// KHR_texture_transform: uv' = T(offset) · R(rotation) · S(scale) · uv.
glm::mat3 slotTransform(const format::TextureBinding& b) {
  float c = std::cos(b.rotation), s = std::sin(b.rotation);
  // Columns of the 3x3 (glm is column-major); R = [c s; -s c] in the spec's row notation.
  glm::mat3 t(1.0f), r(1.0f), sc(1.0f);
  t[2] = glm::vec3(b.offset[0], b.offset[1], 1.0f);
  r[0] = glm::vec3(c, -s, 0.0f);
  r[1] = glm::vec3(s, c, 0.0f);
  sc[0][0] = b.scale[0];
  sc[1][1] = b.scale[1];
  return t * r * sc;
}

struct AttribStream {
  gfx::Buffer buffer;
  GLint components = 0;
  GLenum type = 0;
  GLboolean normalized = GL_FALSE;
  GLsizei stride = 0;
};

struct GpuPrimitive {
  AttribStream streams[gfx::kAttrCount];
  gfx::Buffer indices;
  GLenum indexType = GL_UNSIGNED_SHORT;
  GLsizei indexCount = 0;
  gfx::VertexArray vao;  // GL3 only
  glm::vec3 posOrigin{0.0f}, posExtent{1.0f};
  glm::vec4 uv0Xform{1.0f, 1.0f, 0.0f, 0.0f};
  glm::vec2 uv1Origin{0.0f}, uv1Extent{1.0f};
  uint32_t material = format::kNone;
  uint32_t flags = 0;
};

struct GpuMesh {
  std::vector<GpuPrimitive> primitives;
  glm::vec3 boundsMin{0.0f}, boundsMax{0.0f};
};

struct InstanceState {
  glm::mat4 transform{1.0f};
  glm::mat3 normalMatrix{1.0f};
  glm::vec3 worldMin{0.0f}, worldMax{0.0f};
  bool probeCached = false;
  math::ProbeSample probe;
};

void worldBounds(const glm::mat4& m, const glm::vec3& lo, const glm::vec3& hi, glm::vec3& outLo, glm::vec3& outHi) {
  outLo = glm::vec3(INFINITY);
  outHi = glm::vec3(-INFINITY);
  for (int i = 0; i < 8; ++i) {
    glm::vec3 p((i & 1) ? hi.x : lo.x, (i & 2) ? hi.y : lo.y, (i & 4) ? hi.z : lo.z);
    glm::vec3 w = glm::vec3(m * glm::vec4(p, 1.0f));
    outLo = glm::min(outLo, w);
    outHi = glm::max(outHi, w);
  }
}

bool isPowerOfTwo(uint32_t v) { return v && !(v & (v - 1)); }

}  // namespace

// ---------------------------------------------------------------------------

CameraView cameraView(const format::Camera& camera, float viewportAspect) {
  CameraView v;
  glm::mat4 world = toMat4(camera.transform);
  v.view = glm::inverse(world);
  v.position = glm::vec3(world[3]);
  v.forward = glm::normalize(-glm::vec3(world[2]));
  float aspect = camera.aspect > 0.0f ? camera.aspect : viewportAspect;
  float znear = camera.znear > 0.0f ? camera.znear : 0.1f;
  if (camera.projection == format::CameraProjection::Orthographic) {
    float far = camera.zfar > znear ? camera.zfar : 1000.0f;
    v.proj = glm::ortho(-camera.xmag, camera.xmag, -camera.ymag, camera.ymag, znear, far);
  } else if (camera.zfar > znear) {
    v.proj = glm::perspective(camera.yfov, aspect, znear, camera.zfar);
  } else {
    v.proj = glm::infinitePerspective(camera.yfov, aspect, znear);
  }
  return v;
}

CameraView defaultCameraView(const format::Level& level, float viewportAspect) {
  glm::vec3 lo(INFINITY), hi(-INFINITY);
  for (const format::Instance& inst : level.instances) {
    if (inst.mesh >= level.meshes.size()) continue;
    const format::Mesh& m = level.meshes[inst.mesh];
    glm::vec3 a, b;
    worldBounds(toMat4(inst.transform), glm::make_vec3(m.boundsMin.data()), glm::make_vec3(m.boundsMax.data()), a, b);
    lo = glm::min(lo, a);
    hi = glm::max(hi, b);
  }
  if (!(lo.x <= hi.x)) lo = glm::vec3(-1.0f), hi = glm::vec3(1.0f);
  glm::vec3 centre = 0.5f * (lo + hi);
  float radius = std::max(0.5f * glm::length(hi - lo), 0.1f);
  CameraView v;
  v.position = centre + glm::normalize(glm::vec3(0.6f, 0.5f, 0.8f)) * radius * 1.6f;
  v.forward = glm::normalize(centre - v.position);
  v.view = glm::lookAt(v.position, centre, glm::vec3(0.0f, 1.0f, 0.0f));
  v.proj = glm::perspective(0.8f, viewportAspect, radius * 0.01f, radius * 5.0f);
  return v;
}

Result<CameraView> findCameraView(const format::Level& level, const std::string& name, float viewportAspect) {
  if (name.empty()) {
    if (level.cameras.empty()) return defaultCameraView(level, viewportAspect);
    return cameraView(level.cameras.front(), viewportAspect);
  }
  std::string names;
  for (const format::Camera& c : level.cameras) {
    if (c.name == name) return cameraView(c, viewportAspect);
    names += (names.empty() ? "" : ", ") + c.name;
  }
  return makeError("no camera named \"" + name + "\" (the level has: " + (names.empty() ? "none" : names) + ")");
}

ShadowProjection computeShadowProjection(const glm::vec3& sunDirection, const glm::vec3& cameraPosition, float radius,
                                         int mapSize, const glm::vec3& levelMin, const glm::vec3& levelMax) {
  ShadowProjection sp;
  glm::vec3 dir = glm::normalize(sunDirection);
  glm::vec3 up = std::fabs(dir.y) > 0.99f ? glm::vec3(0.0f, 0.0f, 1.0f) : glm::vec3(0.0f, 1.0f, 0.0f);
  // Light space: origin at the world origin (fixed), looking along the light.
  glm::mat4 lightView = glm::lookAt(glm::vec3(0.0f), dir, up);
  // Depth covers the level's bounds (fixed per level, so depth values do not move either).
  float zmin = INFINITY, zmax = -INFINITY;
  for (int i = 0; i < 8; ++i) {
    glm::vec3 p((i & 1) ? levelMax.x : levelMin.x, (i & 2) ? levelMax.y : levelMin.y, (i & 4) ? levelMax.z : levelMin.z);
    float z = (lightView * glm::vec4(p, 1.0f)).z;
    zmin = std::min(zmin, z);
    zmax = std::max(zmax, z);
  }
  zmin -= 1.0f;
  zmax += 1.0f;
  sp.depthRange = zmax - zmin;
  sp.texelWorld = 2.0f * radius / float(mapSize);
  glm::vec3 c = glm::vec3(lightView * glm::vec4(cameraPosition, 1.0f));
  // Snap the box centre to whole texels: a static edge then lands on the same texels for
  // every camera position, so it does not shimmer while the camera moves.
  c.x = std::round(c.x / sp.texelWorld) * sp.texelWorld;
  c.y = std::round(c.y / sp.texelWorld) * sp.texelWorld;
  glm::mat4 proj = glm::ortho(c.x - radius, c.x + radius, c.y - radius, c.y + radius, -zmax, -zmin);
  sp.lightViewProj = proj * lightView;
  glm::mat4 bias(0.5f);
  bias[3] = glm::vec4(0.5f, 0.5f, 0.5f, 1.0f);
  sp.shadowMatrix = bias * sp.lightViewProj;
  return sp;
}

// ---------------------------------------------------------------------------

struct Renderer::Impl {
  format::Level data;  // a copy: the renderer keeps what it draws
  RenderSettings settings;
  gfx::ProgramCache programs{FeatureLevel::Gles2, {}};
  std::vector<GpuMesh> meshes;
  std::vector<gfx::Texture> textures;
  std::vector<bool> textureRepeat;
  std::vector<gfx::Texture> lightmap0, lightmap1;
  gfx::Texture environment;
  gfx::Texture skinLut;
  std::vector<InstanceState> instances;
  glm::vec3 levelMin{0.0f}, levelMax{0.0f};
  float envSkyIrradianceLuma = 1.0f;
  bool sun = false;
  glm::vec3 sunToLight{0.0f, 1.0f, 0.0f};
  glm::vec3 sunRadiance{0.0f};
  float shadowDistance = 40.0f;
  // Dynamic shadow map.
  gfx::Texture shadowTex[2];
  gfx::Framebuffer shadowFbo[2];
  gfx::Renderbuffer shadowDepth;
  int shadowSize = 0;
  ShadowProjection shadow;
  // Full-screen triangle.
  gfx::Buffer fullscreen;
  gfx::VertexArray fullscreenVao;
  // Timing.
  GLuint query = 0;
  bool timer = false;

  bool gl3() const { return settings.level == FeatureLevel::Gl3; }
  bool dynamicShadow() const { return settings.tier.tier != ShadowTier::StaticOnly && sun && shadowSize > 0; }
  bool packedShadow() const {
    return settings.tier.storage == ShadowStorage::EsmRgba8 || settings.tier.storage == ShadowStorage::HardRgba8;
  }
  bool esm() const { return settings.tier.tier == ShadowTier::StaticEsm; }

  Status upload();
  Status createShadowMap();
  Result<gfx::Program*> program(std::string_view vs, std::string_view fs, ShaderKey key);
  void bindPrimitive(const GpuPrimitive& p);
  void unbindPrimitive(const GpuPrimitive& p);
  uint32_t materialBits(const format::Material* m) const;
  ShaderKey trimToBudget(ShaderKey key) const;
  const format::Material* materialOf(const format::Instance& inst, size_t primIndex, const GpuPrimitive& p) const;
  void setMaterialUniforms(const gfx::Program& prog, const format::Material* m);
  void bindTexture(const gfx::Program& prog, const char* name, GLuint tex);
  Status renderShadowMap(int& draws);
  void drawFullscreen();
};

Renderer::Renderer() : impl_(std::make_unique<Impl>()) {}
Renderer::~Renderer() {
  if (impl_ && impl_->query) {
    if (impl_->gl3())
      glDeleteQueries(1, &impl_->query);
    else
      glDeleteQueriesEXT(1, &impl_->query);
  }
}

size_t Renderer::instanceCount() const { return impl_->instances.size(); }
const RenderSettings& Renderer::settings() const { return impl_->settings; }
const gfx::ProgramCache& Renderer::programs() const { return impl_->programs; }
const ShadowProjection& Renderer::shadowProjection() const { return impl_->shadow; }

void Renderer::setInstanceTransform(size_t instance, const glm::mat4& transform) {
  if (instance >= impl_->instances.size()) return;
  InstanceState& s = impl_->instances[instance];
  s.transform = transform;
  s.normalMatrix = glm::transpose(glm::inverse(glm::mat3(transform)));
  const format::Instance& inst = impl_->data.instances[instance];
  const GpuMesh& mesh = impl_->meshes[inst.mesh];
  worldBounds(transform, mesh.boundsMin, mesh.boundsMax, s.worldMin, s.worldMax);
  s.probeCached = false;
}

std::vector<std::string> Renderer::permutationReport() const {
  std::vector<std::string> lines;
  for (const auto& [id, prog] : impl_->programs.programs()) {
    std::string entry = id.substr(0, id.rfind('|'));
    lines.push_back(entry + " [" + gfx::describeKey(prog->key()) + "]: " + std::to_string(prog->samplerCount()) +
                    " samplers");
  }
  return lines;
}

Result<std::unique_ptr<Renderer>> Renderer::create(const format::Level& level, const RenderSettings& settings) {
  std::unique_ptr<Renderer> r(new Renderer());
  Impl& d = *r->impl_;
  d.data = level;
  d.settings = settings;
  gfx::ShaderOptions options;
  options.fragmentHighp = settings.level == FeatureLevel::Gl3 || settings.caps.fragmentHighpFloat;
  d.programs = gfx::ProgramCache(settings.level, options);
  if (Status s = d.upload(); !s) return s.error();
  if (Status s = d.createShadowMap(); !s) return s.error();
  while (glGetError() != GL_NO_ERROR) {
  }
  return r;
}

Status Renderer::Impl::upload() {
  const format::Level& L = data;
  const bool es2 = !gl3();
  const bool npot = settings.caps.textureNpot;  // core in GL3; profiles clamp it
  // Meshes.
  meshes.resize(L.meshes.size());
  for (size_t mi = 0; mi < L.meshes.size(); ++mi) {
    const format::Mesh& m = L.meshes[mi];
    GpuMesh& g = meshes[mi];
    g.boundsMin = glm::make_vec3(m.boundsMin.data());
    g.boundsMax = glm::make_vec3(m.boundsMax.data());
    g.primitives.resize(m.primitives.size());
    for (size_t pi = 0; pi < m.primitives.size(); ++pi) {
      const format::Primitive& p = m.primitives[pi];
      GpuPrimitive& gp = g.primitives[pi];
      gp.material = p.material;
      gp.flags = p.flags;
      if (p.flags & format::kPrimIndices32) {
        if (es2 && !settings.caps.ext.OES_element_index_uint)
          return makeError("mesh " + m.name + ": 32-bit indices on a device without OES_element_index_uint "
                           "(cook the level for this target)");
      }
      if (gl3()) {
        GLuint vao = 0;
        glGenVertexArrays(1, &vao);
        gp.vao = gfx::VertexArray(vao);
        glBindVertexArray(vao);
      }
      auto stream = [&](gfx::AttributeLocation loc, const std::vector<uint8_t>& bytes, GLint comps, GLenum type,
                        GLboolean norm, GLsizei stride) {
        if (bytes.empty()) return;
        AttribStream& s = gp.streams[loc];
        s.buffer = gfx::makeBuffer();
        glBindBuffer(GL_ARRAY_BUFFER, s.buffer.get());
        glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(bytes.size()), bytes.data(), GL_STATIC_DRAW);
        s.components = comps;
        s.type = type;
        s.normalized = norm;
        s.stride = stride;
      };
      if (p.flags & format::kPrimFloatPositions) {
        stream(gfx::kAttrPosition, p.positions, 3, GL_FLOAT, GL_FALSE, 12);
        gp.posOrigin = glm::vec3(0.0f);
        gp.posExtent = glm::vec3(1.0f);
      } else {
        stream(gfx::kAttrPosition, p.positions, 4, GL_UNSIGNED_SHORT, GL_TRUE, 8);
        gp.posOrigin = glm::make_vec3(p.positionOrigin.data());
        gp.posExtent = glm::make_vec3(p.positionExtent.data());
      }
      stream(gfx::kAttrNormal, p.normals, 2, GL_SHORT, GL_TRUE, 4);
      stream(gfx::kAttrTangent, p.tangents, 4, GL_SHORT, GL_TRUE, 8);
      if (p.flags & format::kPrimFloatUv0) {
        stream(gfx::kAttrUv0, p.uv0, 2, GL_FLOAT, GL_FALSE, 8);
      } else {
        stream(gfx::kAttrUv0, p.uv0, 2, GL_UNSIGNED_SHORT, GL_TRUE, 4);
        gp.uv0Xform = glm::vec4(p.uv0Extent[0], p.uv0Extent[1], p.uv0Origin[0], p.uv0Origin[1]);
      }
      if (p.flags & format::kPrimFloatUv1) {
        stream(gfx::kAttrUv1, p.uv1, 2, GL_FLOAT, GL_FALSE, 8);
      } else {
        stream(gfx::kAttrUv1, p.uv1, 2, GL_UNSIGNED_SHORT, GL_TRUE, 4);
        gp.uv1Origin = glm::vec2(p.uv1Origin[0], p.uv1Origin[1]);
        gp.uv1Extent = glm::vec2(p.uv1Extent[0], p.uv1Extent[1]);
      }
      stream(gfx::kAttrCurvature, p.curvature, 1, GL_UNSIGNED_BYTE, GL_TRUE, 1);
      gp.indices = gfx::makeBuffer();
      glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, gp.indices.get());
      if (p.flags & format::kPrimIndices32) {
        glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(p.indices32.size() * 4), p.indices32.data(), GL_STATIC_DRAW);
        gp.indexType = GL_UNSIGNED_INT;
        gp.indexCount = GLsizei(p.indices32.size());
      } else {
        glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(p.indices16.size() * 2), p.indices16.data(), GL_STATIC_DRAW);
        gp.indexType = GL_UNSIGNED_SHORT;
        gp.indexCount = GLsizei(p.indices16.size());
      }
      if (gl3()) {
        bindPrimitive(gp);
        glBindVertexArray(0);
      }
    }
  }
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);

  // Material textures: RGBA8 with the cooked mip chain.
  textures.clear();
  textureRepeat.clear();
  for (const format::Texture& t : L.textures) {
    gfx::Texture tex = gfx::makeTexture();
    glBindTexture(GL_TEXTURE_2D, tex.get());
    bool pot = isPowerOfTwo(t.width) && isPowerOfTwo(t.height);
    bool mips = t.mipCount > 1 && (pot || npot);
    uint32_t levels = mips ? t.mipCount : 1;
    size_t offset = 0;
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    for (uint32_t l = 0; l < levels; ++l) {
      GLsizei w = GLsizei(std::max(1u, t.width >> l)), h = GLsizei(std::max(1u, t.height >> l));
      glTexImage2D(GL_TEXTURE_2D, GLint(l), gl3() ? GL_RGBA8 : GL_RGBA, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                   t.rgba.data() + offset);
      offset += size_t(w) * size_t(h) * 4;
    }
    if (gl3()) glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, GLint(levels - 1));
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, mips ? GL_LINEAR_MIPMAP_LINEAR : GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    // ES 2.0 repeats only power-of-two textures (without OES_texture_npot: caps.textureNpot).
    GLint wrap = (pot || npot) ? GL_REPEAT : GL_CLAMP_TO_EDGE;
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, wrap);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, wrap);
    textures.push_back(std::move(tex));
    textureRepeat.push_back(wrap == GL_REPEAT);
  }

  auto upload2d = [&](const std::vector<uint8_t>& rgba, uint32_t w, uint32_t h, GLint filter) {
    gfx::Texture tex = gfx::makeTexture();
    glBindTexture(GL_TEXTURE_2D, tex.get());
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, gl3() ? GL_RGBA8 : GL_RGBA, GLsizei(w), GLsizei(h), 0, GL_RGBA, GL_UNSIGNED_BYTE,
                 rgba.data());
    if (gl3()) glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    return tex;
  };
  // Lightmap pages: bilinear, no mips (the charts' gutters are a few texels).
  for (const format::LightmapPage& page : L.lightmapPages) {
    lightmap0.push_back(upload2d(page.image0, page.width, page.height, GL_LINEAR));
    lightmap1.push_back(upload2d(page.image1, page.width, page.height, GL_LINEAR));
  }
  // The skin LUT (a SKIN record's lutTexture, one per level): bilinear and clamped
  // to the edge, unlike the level's repeating copy, for the GLIM_SKIN_LUT permutation.
  for (const format::SkinProfile& s : L.skins) {
    if (s.lutTexture >= L.textures.size()) continue;
    const format::Texture& t = L.textures[s.lutTexture];
    skinLut = upload2d(t.rgba, t.width, t.height, GL_LINEAR);
    break;
  }
  if (L.hasEnvironment && L.environment.size > 0) {
    const format::Environment& e = L.environment;
    environment = upload2d(e.rgba, e.size, e.size * e.levelCount, GL_LINEAR);
    // Reference irradiance for the sky-specular occlusion: pi x the mean luma of the
    // roughest level (the sky's average radiance over the sphere).
    double sum = 0.0;
    size_t base = size_t(e.size) * size_t(e.size) * size_t(e.levelCount - 1) * 4;
    for (size_t i = 0; i < size_t(e.size) * e.size; ++i) {
      const uint8_t* px = &e.rgba[base + i * 4];
      glm::vec3 c = glm::vec3(px[0], px[1], px[2]) / 255.0f * (float(px[3]) / 255.0f * e.rgbmRange);
      sum += math::luma(c);
    }
    envSkyIrradianceLuma = float(3.14159265 * sum / double(size_t(e.size) * e.size));
  }
  glBindTexture(GL_TEXTURE_2D, 0);

  // Sun and instances.
  if (L.hasStaticShadow && L.staticShadow.sunIntensity > 0.0f) {
    sun = true;
    sunToLight = -glm::normalize(glm::make_vec3(L.staticShadow.sunDirection.data()));
    sunRadiance = glm::make_vec3(L.staticShadow.sunColor.data()) * L.staticShadow.sunIntensity;
  }
  if (!L.hasEnvironment) envSkyIrradianceLuma = 0.0f;
  shadowDistance = settings.shadowDistance > 0.0f
                       ? settings.shadowDistance
                       : (L.hasStaticShadow ? L.staticShadow.dynamicShadowDistance : 40.0f);
  if (!(settings.exposure > 0.0f)) {
    // Auto exposure: a white Lambertian surface facing the sun under the open sky (or,
    // without a sun, lit by the brightest lightmap luma) reaches 1.0 before the curve,
    // about 0.8 after it: highlights keep some room, mid-tones stay mid.
    float white = sun ? math::luma(sunRadiance) : 0.0f;
    white += envSkyIrradianceLuma > 0.0f && L.hasEnvironment ? envSkyIrradianceLuma : 0.0f;
    if (!(white > 0.0f)) white = std::max(L.meta.lumaMax * 3.14159265f, 1e-3f);
    settings.exposure = 3.14159265f / white;
  }
  instances.resize(L.instances.size());
  levelMin = glm::vec3(INFINITY);
  levelMax = glm::vec3(-INFINITY);
  for (size_t i = 0; i < L.instances.size(); ++i) {
    const format::Instance& inst = L.instances[i];
    InstanceState& s = instances[i];
    s.transform = toMat4(inst.transform);
    s.normalMatrix = glm::transpose(glm::inverse(glm::mat3(s.transform)));
    worldBounds(s.transform, meshes[inst.mesh].boundsMin, meshes[inst.mesh].boundsMax, s.worldMin, s.worldMax);
    levelMin = glm::min(levelMin, s.worldMin);
    levelMax = glm::max(levelMax, s.worldMax);
  }
  if (!(levelMin.x <= levelMax.x)) levelMin = glm::vec3(-1.0f), levelMax = glm::vec3(1.0f);

  // Full-screen triangle.
  const float tri[12] = {-1.0f, -1.0f, 0.0f, 1.0f, 3.0f, -1.0f, 0.0f, 1.0f, -1.0f, 3.0f, 0.0f, 1.0f};
  fullscreen = gfx::makeBuffer();
  if (gl3()) {
    GLuint vao = 0;
    glGenVertexArrays(1, &vao);
    fullscreenVao = gfx::VertexArray(vao);
    glBindVertexArray(vao);
  }
  glBindBuffer(GL_ARRAY_BUFFER, fullscreen.get());
  glBufferData(GL_ARRAY_BUFFER, sizeof tri, tri, GL_STATIC_DRAW);
  if (gl3()) {
    glEnableVertexAttribArray(gfx::kAttrPosition);
    glVertexAttribPointer(gfx::kAttrPosition, 4, GL_FLOAT, GL_FALSE, 16, nullptr);
    glBindVertexArray(0);
  }
  glBindBuffer(GL_ARRAY_BUFFER, 0);

  // GPU timer.
  if (settings.caps.ext.EXT_disjoint_timer_query) {
    timer = true;
    if (gl3())
      glGenQueries(1, &query);
    else
      glGenQueriesEXT(1, &query);
  }
  return {};
}

Status Renderer::Impl::createShadowMap() {
  if (settings.tier.tier == ShadowTier::StaticOnly || !sun) return {};
  shadowSize = settings.tier.shadowMapSize > 0 ? settings.tier.shadowMapSize : 1024;
  const GLsizei n = shadowSize;
  const ShadowStorage storage = settings.tier.storage;
  const int targets = esm() ? 2 : 1;  // ESM blurs from one into the other and back
  for (int i = 0; i < targets; ++i) {
    shadowTex[i] = gfx::makeTexture();
    glBindTexture(GL_TEXTURE_2D, shadowTex[i].get());
    GLint filter = GL_NEAREST;
    switch (storage) {
      case ShadowStorage::EsmFloat32:
        if (gl3())
          glTexImage2D(GL_TEXTURE_2D, 0, GL_R32F, n, n, 0, GL_RED, GL_FLOAT, nullptr);
        else
          glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, n, n, 0, GL_RGBA, GL_FLOAT, nullptr);
        filter = GL_LINEAR;
        break;
      case ShadowStorage::EsmHalf16:
        if (gl3())
          glTexImage2D(GL_TEXTURE_2D, 0, GL_R16F, n, n, 0, GL_RED, GL_HALF_FLOAT, nullptr);
        else
          glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, n, n, 0, GL_RGBA, GL_HALF_FLOAT_OES, nullptr);
        filter = GL_LINEAR;
        break;
      case ShadowStorage::EsmRgba8:
      case ShadowStorage::HardRgba8:
        glTexImage2D(GL_TEXTURE_2D, 0, gl3() ? GL_RGBA8 : GL_RGBA, n, n, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
        break;
      case ShadowStorage::HardDepthTexture:
        if (gl3()) {
          glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, n, n, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, nullptr);
          glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
          glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
        } else {
          glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, n, n, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, nullptr);
        }
        break;
      case ShadowStorage::None:
        return makeError("shadow tier " + std::string(quality::tierName(settings.tier.tier)) + " without a storage");
    }
    if (gl3()) glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    shadowFbo[i] = gfx::makeFramebuffer();
    glBindFramebuffer(GL_FRAMEBUFFER, shadowFbo[i].get());
    if (storage == ShadowStorage::HardDepthTexture) {
      glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, shadowTex[i].get(), 0);
      if (gl3()) {
        GLenum none = GL_NONE;
        glDrawBuffers(1, &none);
        glReadBuffer(GL_NONE);
      }
    } else {
      glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, shadowTex[i].get(), 0);
      if (i == 0) {
        shadowDepth = gfx::makeRenderbuffer();
        glBindRenderbuffer(GL_RENDERBUFFER, shadowDepth.get());
        bool depth24 = gl3() || settings.caps.ext.OES_depth24;
        glRenderbufferStorage(GL_RENDERBUFFER, depth24 ? GL_DEPTH_COMPONENT24 : GL_DEPTH_COMPONENT16, n, n);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, shadowDepth.get());
      }
    }
    GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    if (status != GL_FRAMEBUFFER_COMPLETE)
      return makeError(std::string("dynamic shadow map (") + quality::storageName(storage) + ", " +
                       std::to_string(n) + "²) is not renderable on this device: framebuffer status 0x" +
                       [&] {
                         char b[16];
                         std::snprintf(b, sizeof b, "%04X", status);
                         return std::string(b);
                       }());
  }
  glBindTexture(GL_TEXTURE_2D, 0);
  return {};
}

Result<gfx::Program*> Renderer::Impl::program(std::string_view vs, std::string_view fs, ShaderKey key) {
  return programs.get(vs, fs, key);
}

void Renderer::Impl::bindPrimitive(const GpuPrimitive& p) {
  for (GLuint a = 0; a < gfx::kAttrCount; ++a) {
    const AttribStream& s = p.streams[a];
    if (s.buffer) {
      glBindBuffer(GL_ARRAY_BUFFER, s.buffer.get());
      glEnableVertexAttribArray(a);
      glVertexAttribPointer(a, s.components, s.type, s.normalized, s.stride, nullptr);
    } else {
      glDisableVertexAttribArray(a);
    }
  }
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, p.indices.get());
}

void Renderer::Impl::unbindPrimitive(const GpuPrimitive&) {
  for (GLuint a = 0; a < gfx::kAttrCount; ++a) glDisableVertexAttribArray(a);
}

const format::Material* Renderer::Impl::materialOf(const format::Instance& inst, size_t primIndex,
                                                   const GpuPrimitive& p) const {
  uint32_t m = primIndex < inst.materials.size() && inst.materials[primIndex] != format::kNone
                   ? inst.materials[primIndex]
                   : p.material;
  return m < data.materials.size() ? &data.materials[m] : nullptr;
}

uint32_t Renderer::Impl::materialBits(const format::Material* m) const {
  if (!m) return 0;
  auto has = [&](format::TextureSlot s) { return m->slots[s].texture < textures.size(); };
  uint32_t bits = 0;
  if (has(format::kSlotBaseColor)) bits |= gfx::kKeyBaseColorTex;
  if (has(format::kSlotMetallicRoughness)) bits |= gfx::kKeyMetalRoughTex;
  if (has(format::kSlotNormal)) bits |= gfx::kKeyNormalTex;
  if (has(format::kSlotOcclusion)) bits |= gfx::kKeyOcclusionTex;
  if (has(format::kSlotEmissive)) bits |= gfx::kKeyEmissiveTex;
  if (m->alphaMode == format::AlphaMode::Mask) bits |= gfx::kKeyAlphaMask;
  if (m->flags & format::kMatSkin) bits |= gfx::kKeySkin;
  return bits;
}

// Drops the least visible texture terms until the permutation fits the feature
// level's sampler budget (GLES2: 8). Their factors still apply.
ShaderKey Renderer::Impl::trimToBudget(ShaderKey key) const {
  const uint32_t order[] = {gfx::kKeySkinLut, gfx::kKeyOcclusionTex, gfx::kKeyEmissiveTex, gfx::kKeyMetalRoughTex,
                            gfx::kKeyNormalTex, gfx::kKeyEnvironment};
  for (uint32_t f : order) {
    if (gfx::keySamplerCount(key) <= gfx::fragmentSamplerBudget(settings.level)) break;
    key.bits &= ~f;
  }
  return key;
}

void Renderer::Impl::bindTexture(const gfx::Program& prog, const char* name, GLuint tex) {
  int unit = prog.samplerUnit(name);
  if (unit < 0) return;
  glActiveTexture(GLenum(GL_TEXTURE0 + unit));
  glBindTexture(GL_TEXTURE_2D, tex);
}

void Renderer::Impl::setMaterialUniforms(const gfx::Program& prog, const format::Material* m) {
  static const format::Material kDefault = [] {
    format::Material d;
    d.metallic = 0.0f;
    d.roughness = 1.0f;
    return d;
  }();
  const format::Material& mat = m ? *m : kDefault;
  glUniform4fv(prog.uniform("u_baseColor"), 1, mat.baseColor.data());
  glUniform1f(prog.uniform("u_alphaCutoff"), mat.alphaCutoff);
  glUniform3fv(prog.uniform("u_emissive"), 1, mat.emissive.data());
  glUniform2f(prog.uniform("u_metalRough"), mat.metallic, mat.roughness);
  struct SlotInfo {
    format::TextureSlot slot;
    const char* sampler;
    const char* xform;
  };
  const SlotInfo slots[] = {{format::kSlotBaseColor, "u_baseColorTex", "u_txBase"},
                            {format::kSlotMetallicRoughness, "u_metalRoughTex", "u_txMetalRough"},
                            {format::kSlotNormal, "u_normalTex", "u_txNormal"},
                            {format::kSlotOcclusion, "u_occlusionTex", "u_txOcclusion"},
                            {format::kSlotEmissive, "u_emissiveTex", "u_txEmissive"}};
  for (const SlotInfo& s : slots) {
    const format::TextureBinding& b = mat.slots[s.slot];
    if (b.texture >= textures.size() || prog.samplerUnit(s.sampler) < 0) continue;
    bindTexture(prog, s.sampler, textures[b.texture].get());
    glm::mat3 t = slotTransform(b);
    glUniformMatrix3fv(prog.uniform(s.xform), 1, GL_FALSE, glm::value_ptr(t));
  }
  glUniform1f(prog.uniform("u_normalScale"), mat.slots[format::kSlotNormal].strength);
  glUniform1f(prog.uniform("u_occlusionStrength"), mat.slots[format::kSlotOcclusion].strength);
}

void Renderer::Impl::drawFullscreen() {
  if (gl3()) {
    glBindVertexArray(fullscreenVao.get());
  } else {
    glBindBuffer(GL_ARRAY_BUFFER, fullscreen.get());
    glEnableVertexAttribArray(gfx::kAttrPosition);
    glVertexAttribPointer(gfx::kAttrPosition, 4, GL_FLOAT, GL_FALSE, 16, nullptr);
  }
  glDrawArrays(GL_TRIANGLES, 0, 3);
  if (gl3()) {
    glBindVertexArray(0);
  } else {
    glDisableVertexAttribArray(gfx::kAttrPosition);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
  }
}

Status Renderer::Impl::renderShadowMap(int& draws) {
  const ShadowStorage storage = settings.tier.storage;
  glBindFramebuffer(GL_FRAMEBUFFER, shadowFbo[0].get());
  glViewport(0, 0, shadowSize, shadowSize);
  glDisable(GL_BLEND);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glDepthMask(GL_TRUE);
  glClearColor(1.0f, 1.0f, 1.0f, 1.0f);
  if (storage == ShadowStorage::EsmRgba8 || storage == ShadowStorage::HardRgba8) glClearColor(1.0f, 0.0f, 0.0f, 1.0f);
  glClearDepthf(1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  // Casters: everything inside the box (static ones too: near the camera the dynamic
  // map is sharper than the DF, and min() with the static value never double-darkens).
  // Both faces are drawn: single-sided casters (a roof quad facing the sun) must cast too;
  // receivers avoid acne by the normal offset and depth bias below.
  glDisable(GL_CULL_FACE);
  uint32_t base = gfx::kKeyDepthOnly | (esm() ? gfx::kKeyShadowEsm : gfx::kKeyShadowHard) |
                  (packedShadow() ? gfx::kKeyShadowPacked : 0u);
  glm::vec3 boxMin(INFINITY), boxMax(-INFINITY);
  for (size_t i = 0; i < instances.size(); ++i) {
    const InstanceState& s = instances[i];
    const format::Instance& inst = data.instances[i];
    // Light-space rejection: project the instance box and test against the map's square.
    glm::vec3 lo(INFINITY), hi(-INFINITY);
    for (int c = 0; c < 8; ++c) {
      glm::vec3 p((c & 1) ? s.worldMax.x : s.worldMin.x, (c & 2) ? s.worldMax.y : s.worldMin.y,
                  (c & 4) ? s.worldMax.z : s.worldMin.z);
      glm::vec4 q = shadow.lightViewProj * glm::vec4(p, 1.0f);
      lo = glm::min(lo, glm::vec3(q));
      hi = glm::max(hi, glm::vec3(q));
    }
    if (hi.x < -1.0f || lo.x > 1.0f || hi.y < -1.0f || lo.y > 1.0f) continue;
    const GpuMesh& mesh = meshes[inst.mesh];
    for (size_t pi = 0; pi < mesh.primitives.size(); ++pi) {
      const GpuPrimitive& gp = mesh.primitives[pi];
      const format::Material* m = materialOf(inst, pi, gp);
      if (m && m->alphaMode == format::AlphaMode::Blend) continue;
      uint32_t bits = base;
      if (m && m->alphaMode == format::AlphaMode::Mask) {
        bits |= gfx::kKeyAlphaMask;
        if (m->slots[format::kSlotBaseColor].texture < textures.size()) bits |= gfx::kKeyBaseColorTex;
      }
      auto prog = program("mesh.vert", "mesh.frag", ShaderKey{bits});
      if (!prog) return prog.error();
      const gfx::Program& p = **prog;
      glUseProgram(p.name());
      glUniformMatrix4fv(p.uniform("u_viewProj"), 1, GL_FALSE, glm::value_ptr(shadow.lightViewProj));
      glUniformMatrix4fv(p.uniform("u_model"), 1, GL_FALSE, glm::value_ptr(s.transform));
      glUniform3fv(p.uniform("u_posOrigin"), 1, glm::value_ptr(gp.posOrigin));
      glUniform3fv(p.uniform("u_posExtent"), 1, glm::value_ptr(gp.posExtent));
      glUniform4fv(p.uniform("u_uv0Xform"), 1, glm::value_ptr(gp.uv0Xform));
      if (bits & gfx::kKeyAlphaMask) setMaterialUniforms(p, m);
      if (gl3())
        glBindVertexArray(gp.vao.get());
      else
        bindPrimitive(gp);
      glDrawElements(GL_TRIANGLES, gp.indexCount, gp.indexType, nullptr);
      if (!gl3()) unbindPrimitive(gp);
      ++draws;
    }
  }
  if (gl3()) glBindVertexArray(0);

  if (esm()) {
    // Separable log-space blur: map 0 -> 1 (horizontal) -> 0 (vertical).
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    uint32_t bits = gfx::kKeyShadowEsm | (packedShadow() ? gfx::kKeyShadowPacked : 0u) | gfx::kKeySun;
    auto prog = program("fullscreen.vert", "esm_blur.frag", ShaderKey{bits});
    if (!prog) return prog.error();
    const gfx::Program& p = **prog;
    glUseProgram(p.name());
    glUniform1f(p.uniform("u_exponent"), settings.tier.esmExponent);
    const float texel = 1.0f / float(shadowSize);
    for (int pass = 0; pass < 2; ++pass) {
      glBindFramebuffer(GL_FRAMEBUFFER, shadowFbo[1 - pass].get());
      glUniform2f(p.uniform("u_step"), pass == 0 ? texel : 0.0f, pass == 0 ? 0.0f : texel);
      bindTexture(p, "u_source", shadowTex[pass].get());
      drawFullscreen();
    }
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  return {};
}

Result<FrameStats> Renderer::renderFrame(const CameraView& camera, int width, int height, GLuint framebuffer) {
  Impl& d = *impl_;
  FrameStats stats;
  auto t0 = std::chrono::steady_clock::now();
  if (d.timer) {
    if (d.gl3())
      glBeginQuery(GL_TIME_ELAPSED, d.query);
    else
      glBeginQueryEXT(GL_TIME_ELAPSED_EXT, d.query);
  }

  const bool dyn = d.dynamicShadow();
  if (dyn) {
    d.shadow = computeShadowProjection(-d.sunToLight, camera.position, d.shadowDistance, d.shadowSize, d.levelMin,
                                       d.levelMax);
    if (Status s = d.renderShadowMap(stats.shadowDraws); !s) return s.error();
  }

  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
  glViewport(0, 0, width, height);
  glDepthMask(GL_TRUE);
  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClearDepthf(1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  const glm::mat4 viewProj = camera.proj * camera.view;

  // Sky backdrop.
  if (d.environment) {
    auto prog = d.program("fullscreen.vert", "sky.frag", ShaderKey{gfx::kKeyEnvironment});
    if (!prog) return prog.error();
    const gfx::Program& p = **prog;
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glDisable(GL_BLEND);
    glUseProgram(p.name());
    // World-space view ray = forward + x right / P00 + y up / P11 (perspective); an
    // orthographic camera sees the sky along its forward axis.
    glm::mat3 camToWorld = glm::inverse(glm::mat3(camera.view));
    const bool ortho = camera.proj[3][3] == 1.0f;
    glm::vec3 right = ortho ? glm::vec3(0.0f) : camToWorld[0] / camera.proj[0][0];
    glm::vec3 up = ortho ? glm::vec3(0.0f) : camToWorld[1] / camera.proj[1][1];
    glm::vec3 forward = -camToWorld[2];
    if (!ortho) forward += camToWorld[0] * (camera.proj[2][0] / camera.proj[0][0]) +
                           camToWorld[1] * (camera.proj[2][1] / camera.proj[1][1]);
    glUniform3fv(p.uniform("u_skyForward"), 1, glm::value_ptr(forward));
    glUniform3fv(p.uniform("u_skyRight"), 1, glm::value_ptr(right));
    glUniform3fv(p.uniform("u_skyUp"), 1, glm::value_ptr(up));
    const format::Environment& e = d.data.environment;
    glUniform4f(p.uniform("u_envInfo"), float(e.size), float(e.levelCount), e.rgbmRange, d.envSkyIrradianceLuma);
    glUniform1f(p.uniform("u_exposure"), d.settings.exposure);
    d.bindTexture(p, "u_environment", d.environment.get());
    d.drawFullscreen();
  }

  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);

  const format::Level& L = d.data;
  const bool haveLightmap = !L.lightmapPages.empty();
  const bool haveProbes = !L.probeGrids.empty();
  const bool dfShadow = (L.meta.bakedEffects & format::kBakedStaticShadow) != 0;

  struct Draw {
    size_t instance, prim;
    float distance;
    bool blend;
  };
  std::vector<Draw> drawList;
  for (size_t i = 0; i < d.instances.size(); ++i) {
    const InstanceState& s = d.instances[i];
    glm::vec3 nearest = glm::clamp(camera.position, s.worldMin, s.worldMax);
    float dist = glm::length(nearest - camera.position);
    const GpuMesh& mesh = d.meshes[L.instances[i].mesh];
    for (size_t pi = 0; pi < mesh.primitives.size(); ++pi) {
      const format::Material* m = d.materialOf(L.instances[i], pi, mesh.primitives[pi]);
      drawList.push_back({i, pi, dist, m && m->alphaMode == format::AlphaMode::Blend});
    }
  }
  // Opaque front to back, then blended back to front.
  std::stable_sort(drawList.begin(), drawList.end(), [](const Draw& a, const Draw& b) {
    if (a.blend != b.blend) return !a.blend;
    return a.blend ? a.distance > b.distance : a.distance < b.distance;
  });

  bool blending = false;
  for (const Draw& dr : drawList) {
    const format::Instance& inst = L.instances[dr.instance];
    InstanceState& s = d.instances[dr.instance];
    const GpuPrimitive& gp = d.meshes[inst.mesh].primitives[dr.prim];
    const format::Material* m = d.materialOf(inst, dr.prim, gp);

    uint32_t bits = d.materialBits(m);
    const bool lightmapped = inst.lighting == format::InstanceLighting::Lightmapped && haveLightmap &&
                             inst.lightmapPage < d.lightmap0.size() && (gp.flags & format::kPrimHasUv1);
    if (lightmapped) {
      bits |= gfx::kKeyLightmap;
      bits &= ~uint32_t(gfx::kKeyOcclusionTex);
    } else if (haveProbes) {
      bits |= gfx::kKeyProbe;
    }
    if (d.sun) {
      bits |= gfx::kKeySun;
      if ((lightmapped && dfShadow) || (!lightmapped && haveProbes)) bits |= gfx::kKeyStaticShadow;
      const bool inRange = dr.distance < d.shadowDistance;
      if (dyn && inRange) {
        bits |= d.esm() ? gfx::kKeyShadowEsm : gfx::kKeyShadowHard;
        if (d.packedShadow()) bits |= gfx::kKeyShadowPacked;
      } else if (dyn) {
        ++stats.staticOnlyDraws;
      }
    }
    if (d.environment) bits |= gfx::kKeyEnvironment;
    if ((bits & gfx::kKeyNormalTex) && !(gp.flags & format::kPrimHasTangents)) bits &= ~uint32_t(gfx::kKeyNormalTex);
    if ((bits & gfx::kKeySkin) && d.settings.skinLut && d.skinLut) bits |= gfx::kKeySkinLut;
    if (!(bits & (gfx::kKeyLightmap | gfx::kKeyProbe))) bits &= ~uint32_t(gfx::kKeyStaticShadow);
    ShaderKey key = d.trimToBudget(ShaderKey{bits});

    auto prog = d.program("mesh.vert", "mesh.frag", key);
    if (!prog) return prog.error();
    const gfx::Program& p = **prog;
    glUseProgram(p.name());

    if (dr.blend != blending) {
      blending = dr.blend;
      if (blending) {
        glEnable(GL_BLEND);
        glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
        glDepthMask(GL_FALSE);
      } else {
        glDisable(GL_BLEND);
        glDepthMask(GL_TRUE);
      }
    }
    if (m && (m->flags & format::kMatDoubleSided))
      glDisable(GL_CULL_FACE);
    else
      glEnable(GL_CULL_FACE);
    glFrontFace(glm::determinant(glm::mat3(s.transform)) < 0.0f ? GL_CW : GL_CCW);

    glUniformMatrix4fv(p.uniform("u_viewProj"), 1, GL_FALSE, glm::value_ptr(viewProj));
    glUniformMatrix4fv(p.uniform("u_model"), 1, GL_FALSE, glm::value_ptr(s.transform));
    glUniformMatrix3fv(p.uniform("u_normalMatrix"), 1, GL_FALSE, glm::value_ptr(s.normalMatrix));
    glUniform3fv(p.uniform("u_posOrigin"), 1, glm::value_ptr(gp.posOrigin));
    glUniform3fv(p.uniform("u_posExtent"), 1, glm::value_ptr(gp.posExtent));
    glUniform4fv(p.uniform("u_uv0Xform"), 1, glm::value_ptr(gp.uv0Xform));
    glUniform3fv(p.uniform("u_cameraPos"), 1, glm::value_ptr(camera.position));
    glUniform1f(p.uniform("u_exposure"), d.settings.exposure);
    d.setMaterialUniforms(p, m);

    if (key.has(gfx::kKeyLightmap)) {
      const auto& so = inst.lightmapScaleOffset;
      glm::vec4 x(gp.uv1Extent.x * so[0], gp.uv1Extent.y * so[1], gp.uv1Origin.x * so[0] + so[2],
                  gp.uv1Origin.y * so[1] + so[3]);
      glUniform4fv(p.uniform("u_uv1Xform"), 1, glm::value_ptr(x));
      d.bindTexture(p, "u_lightmap0", d.lightmap0[inst.lightmapPage].get());
      d.bindTexture(p, "u_lightmap1", d.lightmap1[inst.lightmapPage].get());
      glUniform1f(p.uniform("u_lumaMax"), L.meta.lumaMax);
    }
    if (key.has(gfx::kKeyProbe)) {
      // Probe SH at the object's centre, on the CPU (static probe-lit objects: once).
      if (!s.probeCached || inst.lighting == format::InstanceLighting::Dynamic) {
        s.probe = math::sampleProbes(L.probeGrids, 0.5f * (s.worldMin + s.worldMax));
        s.probeCached = true;
      }
      for (int ch = 0; ch < 3; ++ch) {
        glm::vec4 v(s.probe.sh.c[0][ch], s.probe.sh.c[1][ch], s.probe.sh.c[2][ch], s.probe.sh.c[3][ch]);
        const char* names[3] = {"u_probeShR", "u_probeShG", "u_probeShB"};
        glUniform4fv(p.uniform(names[ch]), 1, glm::value_ptr(v));
      }
      glUniform1f(p.uniform("u_probeShadow"), s.probe.shadow);
    }
    if (key.has(gfx::kKeySun)) {
      glUniform3fv(p.uniform("u_sunDir"), 1, glm::value_ptr(d.sunToLight));
      glUniform3fv(p.uniform("u_sunRadiance"), 1, glm::value_ptr(d.sunRadiance));
      glUniform1f(p.uniform("u_dfSoftness"), d.settings.dfSoftness);
    }
    if (key.has(gfx::kKeyShadowEsm) || key.has(gfx::kKeyShadowHard)) {
      glUniformMatrix4fv(p.uniform("u_shadowMatrix"), 1, GL_FALSE, glm::value_ptr(d.shadow.shadowMatrix));
      // Depth bias: a slope allowance of a few texels, in depth units.
      float bias = d.settings.shadowBiasTexels * d.shadow.texelWorld / d.shadow.depthRange;
      // Receivers look the map up from a point pushed along their normal by a texel or so,
      // which removes acne at grazing sun angles without a large constant bias (normal offset).
      glUniform1f(p.uniform("u_shadowNormalOffset"), d.settings.shadowBiasTexels * d.shadow.texelWorld);
      float fadeEnd = d.shadowDistance, fadeStart = 0.8f * d.shadowDistance;
      glUniform4f(p.uniform("u_shadowParams"), d.settings.tier.esmExponent, bias, fadeStart, fadeEnd);
      glUniform4f(p.uniform("u_shadowTexel"), 1.0f / float(d.shadowSize), float(d.shadowSize), 0.0f, 0.0f);
      d.bindTexture(p, "u_shadowMap", d.shadowTex[0].get());
    }
    if (key.has(gfx::kKeyEnvironment)) {
      const format::Environment& e = L.environment;
      glUniform4f(p.uniform("u_envInfo"), float(e.size), float(e.levelCount), e.rgbmRange, d.envSkyIrradianceLuma);
      float rough[8] = {0, 0, 0, 0, 0, 0, 0, 0};
      for (size_t k = 0; k < e.roughness.size() && k < 8; ++k) rough[k] = e.roughness[k];
      glUniform1fv(p.uniform("u_envRoughness"), 8, rough);
      d.bindTexture(p, "u_environment", d.environment.get());
    }
    if (key.has(gfx::kKeySkinLut)) d.bindTexture(p, "u_skinLut", d.skinLut.get());

    if (d.gl3())
      glBindVertexArray(gp.vao.get());
    else
      d.bindPrimitive(gp);
    glDrawElements(GL_TRIANGLES, gp.indexCount, gp.indexType, nullptr);
    if (!d.gl3()) d.unbindPrimitive(gp);
    ++stats.draws;
  }
  if (d.gl3()) glBindVertexArray(0);
  glDisable(GL_BLEND);
  glDepthMask(GL_TRUE);
  glUseProgram(0);
  glActiveTexture(GL_TEXTURE0);
  glFrontFace(GL_CCW);

  auto t1 = std::chrono::steady_clock::now();
  stats.cpuMs = std::chrono::duration<double, std::milli>(t1 - t0).count();
  if (d.timer) {
    GLuint64 ns = 0;
    if (d.gl3()) {
      glEndQuery(GL_TIME_ELAPSED);
      glGetQueryObjectui64v(d.query, GL_QUERY_RESULT, &ns);
    } else {
      glEndQueryEXT(GL_TIME_ELAPSED_EXT);
      glGetQueryObjectui64vEXT(d.query, GL_QUERY_RESULT, &ns);
    }
    stats.gpuMs = double(ns) * 1e-6;
  } else {
    glFinish();
  }
  GLenum err = glGetError();
  if (err != GL_NO_ERROR) {
    char b[16];
    std::snprintf(b, sizeof b, "0x%04X", err);
    return makeError(std::string("frame raised GL error ") + b);
  }
  return stats;
}

// ---------------------------------------------------------------------------

Result<OffscreenTarget> OffscreenTarget::create(int width, int height, const platform::DeviceCaps& caps) {
  if (width <= 0 || height <= 0 || width > caps.maxRenderbufferSize || height > caps.maxRenderbufferSize)
    return makeError("render target " + std::to_string(width) + "x" + std::to_string(height) +
                     " outside 1.." + std::to_string(caps.maxRenderbufferSize));
  OffscreenTarget t;
  t.width_ = width;
  t.height_ = height;
  const bool gl3 = caps.api == platform::Api::GL3;
  t.color_ = gfx::makeTexture();
  glBindTexture(GL_TEXTURE_2D, t.color_.get());
  glTexImage2D(GL_TEXTURE_2D, 0, gl3 ? GL_RGBA8 : GL_RGBA, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glBindTexture(GL_TEXTURE_2D, 0);
  t.depth_ = gfx::makeRenderbuffer();
  glBindRenderbuffer(GL_RENDERBUFFER, t.depth_.get());
  bool depth24 = gl3 || caps.ext.OES_depth24;
  glRenderbufferStorage(GL_RENDERBUFFER, depth24 ? GL_DEPTH_COMPONENT24 : GL_DEPTH_COMPONENT16, width, height);
  t.framebuffer_ = gfx::makeFramebuffer();
  glBindFramebuffer(GL_FRAMEBUFFER, t.framebuffer_.get());
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, t.color_.get(), 0);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, t.depth_.get());
  GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (status != GL_FRAMEBUFFER_COMPLETE) return makeError("RGBA8 + depth render target is incomplete");
  return t;
}

std::vector<uint8_t> OffscreenTarget::readPixels() const {
  std::vector<uint8_t> rows(size_t(width_) * size_t(height_) * 4);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_.get());
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, rows.data());
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  std::vector<uint8_t> out(rows.size());
  const size_t stride = size_t(width_) * 4;
  for (int y = 0; y < height_; ++y)
    std::memcpy(&out[size_t(height_ - 1 - y) * stride], &rows[size_t(y) * stride], stride);
  return out;
}

}  // namespace glim::render
