// Metals in the radiosity passes (docs/bake.md "Metals"): a metal's bounce against a ray-traced
// mirror reference, a rough metal against the diffuse result, and a furnace of metallic walls
// against the energy bound.
#include <gtest/gtest.h>

#include <embree3/rtcore.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <vector>

#include "cooker/capture/embree_capture.h"
#include "cooker/radiosity/metal_environment.h"
#include "cooker/radiosity/radiosity.h"
#include "runtime/math/environment.h"
#include "tests/support/lightmap_bake.h"
#include "tests/support/scene_builders.h"

namespace {

using namespace glim::cook;
using glim::test::addBox;
using glim::test::addMaterial;
constexpr double kPi = 3.14159265358979323846;

using Baked = glim::test::BakedLightmap;

Baked bake(const Scene& s, float texelsPerMeter, const RadiosityOptions& ro) {
  return glim::test::bakeLightmapOf(s, texelsPerMeter, ro);
}

int addMetal(Scene& s, glm::vec3 base, float roughness, float metallic = 1.0f, glm::vec3 emissive = glm::vec3(0.0f)) {
  Material m;
  m.baseColorFactor = glm::vec4(base, 1.0f);
  m.metallicFactor = metallic;
  m.roughnessFactor = roughness;
  m.emissive = emissive;
  s.materials.push_back(m);
  return int(s.materials.size() - 1);
}

// A lightmapped quad a b c d (counter-clockwise seen from its front), UV1 the unit square.
int addQuad(Scene& s, glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 d, int material) {
  Primitive p;
  p.positions = {a, b, c, d};
  p.normals.assign(4, glm::normalize(glm::cross(b - a, c - a)));
  p.uv1 = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  p.uv0 = p.uv1;
  p.indices = {0, 1, 2, 0, 2, 3};
  p.material = material;
  Mesh m;
  m.primitives.push_back(p);
  s.meshes.push_back(m);
  Instance inst;
  inst.mesh = int(s.meshes.size() - 1);
  inst.lightmapped = true;
  s.instances.push_back(inst);
  return int(s.instances.size() - 1);
}

// A white wall (x = 0, facing +x, 3 m high, 4 m wide) beside a 4 × 4 m floor (y = 0), lit by an
// emissive panel (x = 4, y in [1, 3], facing the wall, black): in pass 2 the wall receives only
// what the floor reflects of the panel's pass-1 light. No sky: every escaping ray is black.
constexpr float kPanelLe = 1.0f;
struct WallScene {
  Scene s;
  int wall = -1, floor = -1, panel = -1;
};
template <class MakeMaterial>
WallScene floorBesideWall(const MakeMaterial& floorMaterial) {
  WallScene w;
  w.floor = addQuad(w.s, {0, 0, -2}, {0, 0, 2}, {4, 0, 2}, {4, 0, -2}, floorMaterial(w.s));
  w.wall = addQuad(w.s, {0, 0, -2}, {0, 3, -2}, {0, 3, 2}, {0, 0, 2}, addMaterial(w.s, glm::vec3(0.8f)));
  w.panel = addQuad(w.s, {4, 1, -2}, {4, 1, 2}, {4, 3, 2}, {4, 3, -2},
                    addMaterial(w.s, glm::vec3(0.0f), glm::vec3(kPanelLe)));
  return w;
}

// The mirror reference, traced with Embree on the scene's triangles: irradiance at p (normal n)
// of the light that reaches it after one specular reflection off `mirror` (reflectance
// F0·A + B of the split-sum at `roughness`, the directional albedo the bake uses) from the
// emitting instance `emitter` (radiance Le on its front). Stratified over the hemisphere,
// rows² rays: the exact irradiance (cosine-weighted), and the irradiance of the L1 SH
// projection of the same radiance (what a lightmap texel stores, math::shIrradiance), which the
// bake is compared with: L1 cannot hold a lobe this narrow, and the loss is not the metals'.
struct Reference {
  double exact = 0.0, l1 = 0.0;
};
class MirrorReference {
 public:
  explicit MirrorReference(const Scene& s) : scene_(s) {
    device_ = rtcNewDevice(nullptr);
    rtc_ = rtcNewScene(device_);
    for (size_t ii = 0; ii < s.instances.size(); ++ii) {
      const Primitive& p = s.meshes[size_t(s.instances[ii].mesh)].primitives[0];
      RTCGeometry g = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
      auto* v = static_cast<float*>(
          rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), p.positions.size()));
      for (size_t k = 0; k < p.positions.size(); ++k) std::memcpy(v + 3 * k, &p.positions[k], 3 * sizeof(float));
      auto* idx = static_cast<unsigned*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                                 3 * sizeof(unsigned), p.indices.size() / 3));
      for (size_t k = 0; k < p.indices.size(); ++k) idx[k] = p.indices[k];
      rtcCommitGeometry(g);
      rtcAttachGeometryByID(rtc_, g, unsigned(ii));
      rtcReleaseGeometry(g);
    }
    rtcCommitScene(rtc_);
  }
  ~MirrorReference() {
    rtcReleaseScene(rtc_);
    rtcReleaseDevice(device_);
  }

  // mirror < 0: the emitter's direct light instead.
  Reference irradiance(glm::vec3 p, glm::vec3 n, int mirror, int emitter, glm::vec3 f0, float roughness, int rows) const {
    const glm::vec3 t = std::abs(n.y) < 0.9f ? glm::normalize(glm::cross(n, glm::vec3(0, 1, 0)))
                                             : glm::normalize(glm::cross(n, glm::vec3(1, 0, 0)));
    const glm::vec3 b = glm::cross(n, t);
    double exact = 0.0, sh[4] = {0, 0, 0, 0};
    for (int a = 0; a < rows; ++a)
      for (int c = 0; c < rows; ++c) {
        const double cosTheta = (a + 0.5) / rows, u2 = (c + 0.5) / rows;  // uniform: pdf 1/(2π)
        const double r = std::sqrt(1.0 - cosTheta * cosTheta), phi = 2.0 * kPi * u2;
        const glm::vec3 d = glm::normalize(float(r * std::cos(phi)) * t + float(r * std::sin(phi)) * b + float(cosTheta) * n);
        float dist = 0.0f;
        glm::vec3 hn(0.0f);
        const int first = trace(p + 1e-4f * n, d, dist, hn);
        if (mirror < 0) {
          if (first != emitter || glm::dot(hn, d) >= 0.0f) continue;
          exact += double(kPanelLe) * cosTheta;
          const std::array<float, 4> y = glim::math::shBasis(d);
          for (int k = 0; k < 4; ++k) sh[k] += double(kPanelLe) * double(y[size_t(k)]);
          continue;
        }
        if (first != mirror || glm::dot(hn, d) >= 0.0f) continue;
        const glm::vec3 q = p + 1e-4f * n + dist * d;
        const glm::vec3 r2 = glm::reflect(d, hn);
        float dist2 = 0.0f;
        glm::vec3 hn2(0.0f);
        const glm::vec2 ab = glim::math::envBrdfApprox(-glm::dot(hn, d), roughness);
        if (trace(q + 1e-4f * hn, r2, dist2, hn2) != emitter || glm::dot(hn2, r2) >= 0.0f) continue;
        const double L = double(kPanelLe) * double(f0.g * ab.x + ab.y);
        exact += L * cosTheta;
        const std::array<float, 4> y = glim::math::shBasis(d);
        for (int k = 0; k < 4; ++k) sh[k] += L * double(y[size_t(k)]);
      }
    const double w = 2.0 * kPi / double(rows * rows);
    glim::math::Sh1 s1;
    for (int k = 0; k < 4; ++k) s1.c[size_t(k)] = float(sh[k] * w);
    return {exact * w, double(glim::math::shIrradiance(s1, n))};
  }

 private:
  int trace(glm::vec3 o, glm::vec3 d, float& dist, glm::vec3& normal) const {
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    RTCRayHit rh;
    rh.ray.org_x = o.x; rh.ray.org_y = o.y; rh.ray.org_z = o.z;
    rh.ray.dir_x = d.x; rh.ray.dir_y = d.y; rh.ray.dir_z = d.z;
    rh.ray.tnear = 0.0f;
    rh.ray.tfar = 1e30f;
    rh.ray.mask = ~0u;
    rh.ray.flags = 0;
    rh.ray.time = 0.0f;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(rtc_, &ctx, &rh);
    if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return -1;
    dist = rh.ray.tfar;
    normal = scene_.meshes[size_t(scene_.instances[rh.hit.geomID].mesh)].primitives[0].normals[0];
    return int(rh.hit.geomID);
  }

  const Scene& scene_;
  RTCDevice device_ = nullptr;
  RTCScene rtc_ = nullptr;
};

// Pass 2 (the first bounce) irradiance of every valid texel of an instance, with the texel.
struct TexelValue {
  glm::vec3 position, normal;
  double value;
};
std::vector<TexelValue> passTexels(const Baked& b, int instance, int pass) {
  std::vector<TexelValue> out;
  size_t index = b.lighting.passes.size();  // passes that did not run (pass 1 without emitters) are not listed
  for (size_t k = 0; k < b.lighting.passes.size(); ++k)
    if (b.lighting.passes[k].pass == pass) index = k;
  if (index == b.lighting.passes.size()) {
    ADD_FAILURE() << "pass " << pass << " did not run";
    return out;
  }
  for (size_t pg = 0; pg < b.texels.pages.size(); ++pg)
    for (size_t i = 0; i < b.texels.pages[pg].texels.size(); ++i) {
      const LightmapTexel& t = b.texels.pages[pg].texels[i];
      if (!t.valid() || t.instance != instance) continue;
      out.push_back({t.position, t.normal, double(b.lighting.passIrradiance[index][pg][i].g)});
    }
  return out;
}

RadiosityOptions oneBounce(bool metals) {
  RadiosityOptions ro;
  ro.cubeResolution = 32;
  ro.bounces = 1;
  ro.metals = metals;
  return ro;
}

TEST(Metals, MirrorFloorBounceMatchesARayTracedReference) {
  const glm::vec3 base(0.9f);
  const float roughness = 0.1f;
  WallScene w = floorBesideWall([&](Scene& s) { return addMetal(s, base, roughness); });
  const Baked metal = bake(w.s, 4.0f, oneBounce(true));
  const Baked interim = bake(w.s, 4.0f, oneBounce(false));
  const std::vector<TexelValue> m = passTexels(metal, w.wall, 2), d = passTexels(interim, w.wall, 2);
  ASSERT_EQ(m.size(), d.size());
  ASSERT_GT(m.size(), 100u);
  MirrorReference ref(w.s);
  // Totals over the wall, and over its lower and upper halves.
  double bakedSum[3] = {0, 0, 0}, interimSum[3] = {0, 0, 0}, refSum[3] = {0, 0, 0}, exactSum[3] = {0, 0, 0};
  for (size_t k = 0; k < m.size(); ++k) {
    const Reference r = ref.irradiance(m[k].position, m[k].normal, w.floor, w.panel, base, roughness, 128);
    const int half = m[k].position.y < 1.5f ? 1 : 2;
    for (int h : {0, half}) {
      bakedSum[h] += m[k].value;
      interimSum[h] += d[k].value;
      refSum[h] += r.l1;
      exactSum[h] += r.exact;
    }
  }
  const char* names[3] = {"whole wall", "lower half", "upper half"};
  for (int h = 0; h < 3; ++h)
    std::printf("%s: reference (L1) %.4f (exact %.4f), metals %.4f (%+.2f %%), Lambertian interim %.4f (%+.2f %%)\n",
                names[h], refSum[h] / double(m.size()), exactSum[h] / double(m.size()), bakedSum[h] / double(m.size()),
                100.0 * (bakedSum[h] / refSum[h] - 1.0), interimSum[h] / double(m.size()),
                100.0 * (interimSum[h] / refSum[h] - 1.0));
  ASSERT_GT(refSum[0], 0.0);
  EXPECT_NEAR(bakedSum[0] / refSum[0], 1.0, 0.05);
  EXPECT_GT(std::abs(interimSum[0] / refSum[0] - 1.0), 0.05);
  for (int h = 1; h < 3; ++h) {
    EXPECT_NEAR(bakedSum[h] / refSum[h], 1.0, 0.05) << names[h];
    EXPECT_GT(std::abs(interimSum[h] / refSum[h] - 1.0), std::abs(bakedSum[h] / refSum[h] - 1.0)) << names[h];
  }
}

TEST(Metals, RoughMetalTendsToTheDiffuseResult) {
  // At roughness 1 the split-sum's A and B do not depend on n·v (envBrdfApprox), and the GGX
  // lobe read along the dominant direction (the normal) is the cosine average E/π: the metal
  // is a Lambertian reflector of albedo F0·A(1) + B(1) — about 0.45 F0, the single-scattering
  // loss the runtime shades with too.
  const glm::vec3 base(0.9f);
  const glm::vec2 ab0 = glim::math::envBrdfApprox(0.05f, 1.0f), ab1 = glim::math::envBrdfApprox(1.0f, 1.0f);
  ASSERT_NEAR(ab0.x, ab1.x, 1e-6f);
  ASSERT_NEAR(ab0.y, ab1.y, 1e-6f);
  const float albedo = base.g * ab1.x + ab1.y;
  WallScene rough = floorBesideWall([&](Scene& s) { return addMetal(s, base, 1.0f); });
  WallScene diffuse = floorBesideWall([&](Scene& s) { return addMaterial(s, glm::vec3(albedo)); });
  const Baked m = bake(rough.s, 4.0f, oneBounce(true));
  const Baked d = bake(diffuse.s, 4.0f, oneBounce(true));
  const std::vector<TexelValue> mv = passTexels(m, rough.wall, 2), dv = passTexels(d, diffuse.wall, 2);
  ASSERT_EQ(mv.size(), dv.size());
  double ms = 0.0, ds = 0.0, worst = 0.0, peak = 0.0;
  for (size_t k = 0; k < mv.size(); ++k) peak = std::max(peak, dv[k].value);
  for (size_t k = 0; k < mv.size(); ++k) {
    ms += mv[k].value;
    ds += dv[k].value;
    worst = std::max(worst, std::abs(mv[k].value - dv[k].value) / peak);
  }
  // For the record: the diffuse floor reflects its lightmap's (L1 SH) irradiance, the metal its
  // captures' cosine average; how far L1 is from the exact irradiance of the panel on the floor:
  MirrorReference ref(diffuse.s);
  double exact = 0.0, l1 = 0.0;
  for (const TexelValue& t : passTexels(d, diffuse.floor, 1)) {
    const Reference r = ref.irradiance(t.position, t.normal, -1, diffuse.panel, glm::vec3(0.0f), 1.0f, 64);
    exact += r.exact;
    l1 += r.l1;
  }
  std::printf("rough metal (F0 %.2f, roughness 1) vs Lambertian albedo %.4f: wall bounce %+.2f %%, worst texel %.2f %% of "
              "the peak; the floor's L1 irradiance is %+.2f %% off its exact irradiance\n",
              base.g, albedo, 100.0 * (ms / ds - 1.0), 100.0 * worst, 100.0 * (l1 / exact - 1.0));
  // Tolerance: the metal's incoming light is its captures' (1 m apart, prefiltered), the diffuse
  // floor's its own texels' (in L1 SH): the totals agree within 5 %, every texel within 10 % of
  // the peak.
  EXPECT_NEAR(ms / ds, 1.0, 0.05);
  EXPECT_LT(worst, 0.10);
}

TEST(Metals, FurnaceOfMetallicWallsStaysBelowTheEnergyBound) {
  // A closed box whose walls emit Le and are metal: the incoming radiance L at a wall satisfies
  // L ≤ Le + R_max·L, so L ≤ Le/(1 − R_max), R_max = max over n·v of the wall's reflectance
  // (diffuse·(1 − s) + s, s = F0·A + B; the capture's discretisation gets 0.5 %).
  struct Case {
    float base, roughness, metallic;
  };
  for (const Case c : {Case{0.8f, 0.1f, 1.0f}, Case{0.8f, 1.0f, 1.0f}, Case{0.9f, 0.3f, 0.75f}}) {
    Scene s;
    const float Le = 0.5f;
    addBox(s, glm::vec3(-1), glm::vec3(1), /*inward=*/true, addMetal(s, glm::vec3(c.base), c.roughness, c.metallic, glm::vec3(Le)));
    RadiosityOptions ro;
    ro.cubeResolution = 8;
    ro.autoEpsilon = 1e-4;
    ro.metals = true;
    ro.metalEnvironmentSize = 16;
    ro.metalProbeSpacing = 0.0f;  // one capture, at the centre: the walls are uniform
    const Baked b = bake(s, 2.0f, ro);
    ASSERT_GT(b.lighting.passes.size(), 3u);
    const float f0 = c.metallic * c.base + (1.0f - c.metallic) * 0.04f;
    const float diffuse = c.base * (1.0f - c.metallic);
    double rMax = 0.0;
    for (int k = 0; k <= 1000; ++k) {
      const glm::vec2 ab = glim::math::envBrdfApprox(float(k) / 1000.0f, c.roughness);
      const double sp = std::clamp(double(f0 * ab.x + ab.y), 0.0, 1.0);
      rMax = std::max(rMax, double(diffuse) * (1.0 - sp) + sp);
    }
    const double bound = Le / (1.0 - rMax), f0Bound = Le / (1.0 - f0);
    double lo = 1e30, hi = 0.0;
    for (size_t pg = 0; pg < b.texels.pages.size(); ++pg)
      for (size_t i = 0; i < b.texels.pages[pg].texels.size(); ++i) {
        if (!b.texels.pages[pg].texels[i].valid()) continue;
        const double L = double(b.irradiance[pg][i].g) / kPi;  // mean incoming radiance
        lo = std::min(lo, L);
        hi = std::max(hi, L);
      }
    std::printf("furnace base %.2f roughness %.1f metallic %.2f: incoming %.4f..%.4f, Le %.2f, Le/(1-R_max) %.4f, Le/(1-F0) %.4f, %zu passes\n",
                c.base, c.roughness, c.metallic, lo, hi, Le, bound, f0Bound, b.lighting.passes.size());
    EXPECT_LE(hi, bound * 1.005) << "base " << c.base << " roughness " << c.roughness;
    EXPECT_GT(lo, 1.2 * Le) << "the metal reflects: more than its own emission arrives";
    // Le/(1 − F0) is not a theorem (Schlick's reflectance rises above F0 at grazing angles), but
    // the grazing share of a closed box is small: every case here stays below it too.
    EXPECT_LE(hi, f0Bound) << "base " << c.base << " roughness " << c.roughness;
  }
}

TEST(Metals, AMetalFloorReflectsTheSunOntoTheWall) {
  // The sun is analytic: no capture ray sees it, so each metal capture adds it as a delta light
  // where it sees it. A sun at 45° towards the wall (x = 0) over a mirror floor: every wall texel
  // (up to 3 m; the floor is 4 m deep) receives its reflection from (1, −1, 0)/√2 with the
  // floor's reflectance R = F0·A + B at n·v = cos 45°; in L1 SH a delta of irradiance E at θ from
  // the normal gives E·(1/4 + cosθ/2).
  const glm::vec3 base(0.9f);
  for (bool metal : {true, false}) {
    Scene s;
    const int floorMaterial = metal ? addMetal(s, base, 0.1f) : addMaterial(s, base);
    const int floor = addQuad(s, {0, 0, -2}, {0, 0, 2}, {4, 0, 2}, {4, 0, -2}, floorMaterial);
    const int wall = addQuad(s, {0, 0, -2}, {0, 3, -2}, {0, 3, 2}, {0, 0, 2}, addMaterial(s, glm::vec3(0.8f)));
    (void)floor;
    PunctualLight sun;
    sun.type = PunctualType::Directional;
    sun.direction = glm::normalize(glm::vec3(-1.0f, -1.0f, 0.0f));
    sun.intensity = 3.0f;
    s.lights.push_back(sun);
    const Baked b = bake(s, 4.0f, oneBounce(true));
    double sum = 0.0;
    size_t n = 0;
    for (const TexelValue& t : passTexels(b, wall, 2)) {
      sum += t.value;
      ++n;
    }
    ASSERT_GT(n, 100u);
    const float c = std::sqrt(0.5f);
    const glm::vec2 ab = glim::math::envBrdfApprox(c, 0.1f);
    const double want = double(sun.intensity) * double(base.g * ab.x + ab.y) * (0.25 + 0.5 * double(c));
    std::printf("%s floor under the sun: wall bounce %.4f, mirror reflection of the sun in L1 %.4f (%+.2f %%)\n",
                metal ? "metal" : "Lambertian", sum / double(n), want, 100.0 * (sum / double(n) / want - 1.0));
    if (metal) EXPECT_NEAR(sum / double(n) / want, 1.0, 0.10);
    else EXPECT_GT(std::abs(sum / double(n) / want - 1.0), 0.10);
  }
}

TEST(Metals, DeterministicForAnyThreadCount) {
  WallScene w = floorBesideWall([](Scene& s) { return addMetal(s, glm::vec3(0.9f, 0.7f, 0.3f), 0.3f); });
  RadiosityOptions ro = oneBounce(true);
  ro.bounces = 2;
  ro.cubeResolution = 16;
  ro.metalEnvironmentSize = 16;
  ro.metalProbeSpacing = 2.0f;  // 2 × 2 captures: the blend between them is exercised
  ro.threads = 1;
  const Baked a = bake(w.s, 4.0f, ro);
  ro.threads = 2;
  const Baked b = bake(w.s, 4.0f, ro);
  ASSERT_EQ(a.lighting.sh.size(), b.lighting.sh.size());
  for (size_t pg = 0; pg < a.lighting.sh.size(); ++pg)
    EXPECT_EQ(std::memcmp(a.lighting.sh[pg].data(), b.lighting.sh[pg].data(), a.lighting.sh[pg].size() * sizeof(a.lighting.sh[pg][0])), 0);
}

TEST(Metals, WithoutMetalsTheOptionChangesNothing) {
  // The plan turns metals on only where a metallic material is; and where none is, the option
  // changes no bit.
  WallScene w = floorBesideWall([](Scene& s) { return addMaterial(s, glm::vec3(0.6f)); });
  RadiosityOptions ro = oneBounce(false);
  ro.cubeResolution = 16;
  const Baked off = bake(w.s, 4.0f, ro);
  ro.metals = true;
  const Baked on = bake(w.s, 4.0f, ro);
  for (size_t pg = 0; pg < off.lighting.sh.size(); ++pg)
    EXPECT_EQ(std::memcmp(off.lighting.sh[pg].data(), on.lighting.sh[pg].data(), off.lighting.sh[pg].size() * sizeof(off.lighting.sh[pg][0])), 0);
  EXPECT_EQ(off.lighting.rays, on.lighting.rays);
}

}  // namespace
namespace {
TEST(Metals, BoxProjectedEnvironmentSeesThePanelWhereItIs) {
  // The environment alone, against the ray-traced answer for reflected rays from the floor:
  // the panel's radiance (1) where p + t·d meets it, 0 elsewhere.
  // (The captures prefilter only the levels their material's roughness reads: one scene each.)
  for (float rough : {0.0f, 0.1f, 0.2f}) {
    WallScene w = floorBesideWall([rough](Scene& s) { return addMetal(s, glm::vec3(0.9f), rough); });
    auto cap = makeEmbreeCapture(w.s);
    MetalEnvironmentOptions mo;
    MetalEnvironments env(w.s, mo);
    const int panel = w.panel;
    env.capture(**cap, [panel](const SurfaceHit& h, const glm::vec3&) {
      return h.kind == SurfaceHit::Kind::Mesh && h.instance == panel && !h.backFace ? glm::vec3(1.0f) : glm::vec3(0.0f);
    });
    double truth = 0, got = 0;
    int n = 0;
    for (float px : {0.5f, 1.0f, 2.0f, 3.0f, 3.5f})
      for (int a = 0; a < 40; ++a)
        for (int b = 0; b < 40; ++b) {
          glm::vec3 p(px, 0.0f, -1.0f + 0.05f * float(a));
          float el = 0.05f + 1.5f * float(b) / 40.0f;
          glm::vec3 d = glm::normalize(glm::vec3(std::cos(el), std::sin(el), 0.3f * std::sin(float(a))));
          // truth: does p + t d hit x = 4 with y in [1,3], z in [-2,2]?
          float t = (4.0f - p.x) / d.x;
          glm::vec3 q = p + t * d;
          double tr = (q.y >= 1 && q.y <= 3 && q.z >= -2 && q.z <= 2) ? 1.0 : 0.0;
          truth += tr;
          got += env.reflected(0, p, d, rough, false).g;
          ++n;
        }
    std::printf("environment lookups, roughness %.1f: ray-traced %.4f, environment %.4f\n", rough, truth / n, got / n);
    EXPECT_NEAR(got / truth, 1.0, 0.05) << "roughness " << rough;
  }
}
}  // namespace
