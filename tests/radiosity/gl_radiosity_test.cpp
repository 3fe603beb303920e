// The radiosity with its lightmap texels captured by the GL raster backend (`--capture gl`,
// cooker/capture/gl_radiance_capture.h): analytic answers, agreement with the Embree capture of
// the same cube texels, determinism, and the option's checks in the plan and in glimcook.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

#include <glm/gtc/matrix_transform.hpp>

#include "cooker/capture/gl_radiance_capture.h"
#include "cooker/plan/bake_plan.h"
#include "cooker/plan/option_table.h"
#include "cooker/radiosity/radiosity.h"
#include "runtime/math/color.h"
#include "tests/support/lightmap_bake.h"
#include "tests/support/run_tool.h"
#include "tests/support/scene_builders.h"

namespace {

using namespace glim::cook;
using glim::test::addBox;
using glim::test::addGround;
using glim::test::addMaterial;
using Baked = glim::test::BakedLightmap;
constexpr double kPi = 3.14159265358979323846;

// Where no GL 3.3 context can be made (no EGL/OSMesa provider), the GL tests skip.
bool glAvailable() {
  static const bool ok = [] {
    Scene s;
    addGround(s, 1.0f, addMaterial(s, glm::vec3(0.5f)));
    return GlCapture::create(s).ok();
  }();
  return ok;
}
#define REQUIRE_GL() \
  if (!glAvailable()) GTEST_SKIP() << "no GL 3.3 context can be made here"

glim::test::CaptureBackendFactory glBackend(const Scene& s) {
  return [&s](const RadianceCapture& rays) -> std::unique_ptr<RadianceCapture> {
    auto gl = GlRadianceCapture::create(s, rays);
    EXPECT_TRUE(gl.ok()) << gl.message();
    if (!gl) return nullptr;
    return std::move(*gl);
  };
}

Baked bakeGl(const Scene& s, float texelsPerMeter, const RadiosityOptions& ro) {
  return glim::test::bakeLightmapOf(s, texelsPerMeter, ro, {}, glBackend(s));
}
Baked bakeEmbree(const Scene& s, float texelsPerMeter, const RadiosityOptions& ro) {
  return glim::test::bakeLightmapOf(s, texelsPerMeter, ro);
}

// Irradiance luma of two bakes of the same texels: RMS and mean of (a − b) / b over the valid
// texels whose reference is above `floor` of the mean.
struct Agreement {
  double rms = 0.0, mean = 0.0, max = 0.0;
  double rmsOfMean = 0.0;  // RMS of (a − b) over the reference's mean
  size_t texels = 0;
};
Agreement compare(const Baked& a, const Baked& b, double floor = 0.05) {
  double meanRef = 0.0;
  size_t n = 0;
  for (size_t pg = 0; pg < b.texels.pages.size(); ++pg)
    for (size_t i = 0; i < b.texels.pages[pg].texels.size(); ++i)
      if (b.texels.pages[pg].texels[i].valid()) {
        meanRef += glim::math::luma(b.irradiance[pg][i]);
        ++n;
      }
  meanRef /= double(std::max<size_t>(n, 1));
  Agreement g;
  for (size_t pg = 0; pg < b.texels.pages.size(); ++pg)
    for (size_t i = 0; i < b.texels.pages[pg].texels.size(); ++i) {
      if (!b.texels.pages[pg].texels[i].valid()) continue;
      const double ref = glim::math::luma(b.irradiance[pg][i]);
      if (ref < floor * meanRef) continue;
      const double d = (glim::math::luma(a.irradiance[pg][i]) - ref) / ref;
      g.rmsOfMean += (d * ref / meanRef) * (d * ref / meanRef);
      g.rms += d * d;
      g.mean += d;
      g.max = std::max(g.max, std::abs(d));
      ++g.texels;
    }
  if (g.texels > 0) {
    g.rms = std::sqrt(g.rms / double(g.texels));
    g.rmsOfMean = std::sqrt(g.rmsOfMean / double(g.texels));
    g.mean /= double(g.texels);
  }
  return g;
}

RadiosityOptions cubeOptions(int res) {
  RadiosityOptions ro;
  ro.cubeResolution = res;
  ro.sampler = CaptureSampler::Cube;
  ro.jitter = false;
  return ro;
}

TEST(GlRadiosity, WhiteFurnaceWithinOnePercentAtEveryTexel) {
  REQUIRE_GL();
  // Inside a closed box whose faces all emit Le and reflect a: incoming radiance Le/(1−a), every
  // pass rendered from the previous pass's pages.
  Scene s;
  const float Le = 0.7f, a = 0.8f;
  addBox(s, glm::vec3(-1), glm::vec3(1), /*inward=*/true, addMaterial(s, glm::vec3(a), glm::vec3(Le)));
  // The world's cubes and the bake's default, cubes twisted per texel (CubeFrame).
  for (CubeFrame frame : {CubeFrame::World, CubeFrame::Twisted}) {
    RadiosityOptions ro = cubeOptions(16);
    ro.cubeFrame = frame;
    Baked b = bakeGl(s, 4.0f, ro);
    ASSERT_GT(b.lighting.passes.size(), 3u);
    const double want = kPi * Le / (1.0 - a);
    size_t checked = 0;
    for (size_t pg = 0; pg < b.texels.pages.size(); ++pg)
      for (size_t i = 0; i < b.texels.pages[pg].texels.size(); ++i) {
        if (!b.texels.pages[pg].texels[i].valid()) continue;
        ASSERT_NEAR(b.irradiance[pg][i].g, want, 0.01 * want) << "texel " << i << ", frame " << cubeFrameName(frame);
        ++checked;
      }
    EXPECT_GT(checked, 300u);
  }
}

TEST(GlRadiosity, UniformSkyOverAnOpenPlaneWithinHalfAPercent) {
  REQUIRE_GL();
  Scene s;
  addGround(s, 200.0f, addMaterial(s, glm::vec3(0.5f)));
  s.sky.type = SkyType::Constant;
  s.sky.radiance = glm::vec3(1.3f);
  for (CubeFrame frame : {CubeFrame::World, CubeFrame::Twisted}) {
    RadiosityOptions ro = cubeOptions(32);
    ro.cubeFrame = frame;
    Baked b = bakeGl(s, 0.05f, ro);
    const double want = kPi * 1.3;
    size_t n = 0;
    for (size_t i = 0; i < b.irradiance[0].size(); ++i) {
      if (!b.texels.pages[0].texels[i].valid()) continue;
      EXPECT_NEAR(b.irradiance[0][i].r, want, 0.005 * want) << "frame " << cubeFrameName(frame);
      ++n;
    }
    EXPECT_GT(n, 300u);
  }
}

// A lit yard: ground, an outward box standing on it (its faces lightmapped), a sky, bounces.
Scene yard(SkyType sky) {
  Scene s;
  addGround(s, 4.0f, addMaterial(s, glm::vec3(0.6f)));
  addBox(s, glm::vec3(-1.0f, 0.0f, -1.0f), glm::vec3(1.0f, 1.5f, 1.0f), /*inward=*/false,
         addMaterial(s, glm::vec3(0.8f, 0.5f, 0.3f)));
  s.sky.type = sky;
  s.sky.radiance = glm::vec3(1.0f);
  s.sky.zenith = glm::vec3(0.4f, 0.6f, 1.2f);
  s.sky.horizon = glm::vec3(1.0f, 0.9f, 0.7f);
  s.sky.ground = glm::vec3(0.1f);
  return s;
}

TEST(GlRadiosity, SkyAndBouncesAgreeWithTheEmbreeCaptureOfTheSameCubeTexels) {
  REQUIRE_GL();
  for (SkyType sky : {SkyType::Constant, SkyType::Gradient}) {
    const Scene s = yard(sky);
    RadiosityOptions ro = cubeOptions(16);
    ro.bounces = 2;
    const Baked gl = bakeGl(s, 8.0f, ro);
    const Baked em = bakeEmbree(s, 8.0f, ro);
    ASSERT_EQ(gl.lighting.passes.size(), 3u);
    const Agreement g = compare(gl, em);
    std::printf("sky %d: %zu texels, GL against Embree: rms %.4f, mean %+.4f, max %.4f; pass 2 energy %.4g / %.4g\n",
                int(sky), g.texels, g.rms, g.mean, g.max, gl.lighting.passes[1].energy, em.lighting.passes[1].energy);
    // The same directions, so what differs is the rasteriser's coverage of a texel against the
    // ray through its centre (edges of the box against the sky), the linear depth's precision at
    // contact, and the sky gradient read from a 256 × 128 image.
    EXPECT_GT(g.texels, 1500u);
    EXPECT_LT(g.rms, 0.005) << "sky " << int(sky) << ", mean " << g.mean << ", max " << g.max;
    EXPECT_LT(std::abs(g.mean), 0.002) << "sky " << int(sky);
    // The bounce passes are there: pass 2 adds light the sky pass does not have.
    EXPECT_GT(gl.lighting.passes[1].energy, 0.01 * gl.lighting.passes[0].energy);
    EXPECT_NEAR(gl.lighting.passes[1].energy, em.lighting.passes[1].energy, 0.005 * em.lighting.passes[1].energy);
  }
}

// The bake's default for the cube sampler: cubes turned to each texel's normal with a seeded twist
// (CubeFrame::Twisted). Both backends turn them the same way, so they still see the same directions.
TEST(GlRadiosity, TwistedCubesAgreeWithTheEmbreeCaptureOfTheSameDirections) {
  REQUIRE_GL();
  const Scene s = yard(SkyType::Gradient);
  RadiosityOptions ro = cubeOptions(16);
  ro.bounces = 1;
  ro.cubeFrame = CubeFrame::Twisted;
  const Baked gl = bakeGl(s, 8.0f, ro);
  const Baked em = bakeEmbree(s, 8.0f, ro);
  const Agreement g = compare(gl, em);
  ro.cubeFrame = CubeFrame::World;
  const Agreement w = compare(bakeGl(s, 8.0f, ro), em);
  std::printf("twisted cubes: %zu texels, GL against Embree: rms %.4f, mean %+.4f, max %.4f (GL world cubes against "
              "the twisted Embree ones: rms %.4f)\n",
              g.texels, g.rms, g.mean, g.max, w.rms);
  EXPECT_LT(g.rms, 0.005) << "mean " << g.mean << ", max " << g.max;
  EXPECT_LT(std::abs(g.mean), 0.002);
  EXPECT_GT(w.rms, 2.0 * g.rms) << "the twisted bake's directions are not the world cube's";
}

TEST(GlRadiosity, ShapeLightsAndVertexLitMeshesAgreeWithTheEmbreeCapture) {
  REQUIRE_GL();
  // No sky: a sphere light over the ground lights it (pass 1), and a vertex-lit box (no lightmap
  // UVs) beside the lightmapped one sends its share back in pass 2 from its vertices' radiance.
  Scene s;
  addGround(s, 4.0f, addMaterial(s, glm::vec3(0.6f)));
  addBox(s, glm::vec3(-1.0f, 0.0f, -1.0f), glm::vec3(0.0f, 1.0f, 0.0f), /*inward=*/false,
         addMaterial(s, glm::vec3(0.8f, 0.5f, 0.3f)));
  glim::test::addSolidBox(s, glm::vec3(1.0f, 0.0f, -0.5f), glm::vec3(2.0f, 1.5f, 0.5f));
  s.meshes.back().primitives[0].material = addMaterial(s, glm::vec3(0.9f));
  ShapeLight light;
  light.type = ShapeType::Sphere;
  light.radius = 0.6f;
  light.radiance = glm::vec3(5.0f);
  light.transform = glm::translate(glm::mat4(1.0f), glm::vec3(0.5f, 2.2f, 1.0f));
  s.shapeLights.push_back(light);
  RadiosityOptions ro = cubeOptions(32);
  ro.bounces = 2;
  const Baked gl = bakeGl(s, 6.0f, ro);
  const Baked em = bakeEmbree(s, 6.0f, ro);
  ASSERT_EQ(gl.lighting.passes.size(), 3u);
  const Agreement g = compare(gl, em);
  std::printf("shape light + vertex-lit: %zu texels, rms %.4f (of the mean %.4f), mean %+.4f, max %.4f; pass energies %.4g %.4g / %.4g %.4g\n",
              g.texels, g.rms, g.rmsOfMean, g.mean, g.max, gl.lighting.passes[0].energy, gl.lighting.passes[1].energy,
              em.lighting.passes[0].energy, em.lighting.passes[1].energy);
  // The sphere covers about a hundred cube texels from most points (cube 32; at 16 it is a few
  // dozen and the two samplings alias differently: 6 % RMS); in the box's penumbra, where only a
  // sliver of it shows over the edge, one texel more or less of the tessellated silhouette against
  // the ray-traced sphere is a large share of a dim texel's light. So the per-texel error is
  // bounded against the mean irradiance as well as relative.
  EXPECT_LT(g.rmsOfMean, 0.015) << "relative rms " << g.rms << ", max " << g.max;
  EXPECT_LT(g.rms, 0.03);
  EXPECT_LT(std::abs(g.mean), 0.003);
  for (size_t p = 0; p < 2; ++p)
    EXPECT_NEAR(gl.lighting.passes[p].energy, em.lighting.passes[p].energy, 0.005 * em.lighting.passes[p].energy) << p;
}

TEST(GlRadiosity, InterpolatedBakeStaysNearTheEmbreeOne) {
  REQUIRE_GL();
  const Scene s = yard(SkyType::Constant);
  RadiosityOptions ro = cubeOptions(16);
  ro.bounces = 1;
  ro.interpolationPasses = 2;
  ro.interpolationThreshold = 0.05f;
  const Baked gl = bakeGl(s, 8.0f, ro);
  const Baked em = bakeEmbree(s, 8.0f, ro);
  ASSERT_FALSE(gl.lighting.passes.empty());
  EXPECT_GT(gl.lighting.passes[0].interpolated, 0u);
  const Agreement g = compare(gl, em);
  std::printf("interpolated: %zu texels, rms %.4f, mean %+.4f, max %.4f\n", g.texels, g.rms, g.mean, g.max);
  EXPECT_LT(g.rms, 0.005) << "mean " << g.mean << ", max " << g.max;
}

TEST(GlRadiosity, TheSameBytesTwice) {
  REQUIRE_GL();
  const Scene s = yard(SkyType::Gradient);
  RadiosityOptions ro = cubeOptions(8);
  ro.bounces = 1;
  const Baked a = bakeGl(s, 6.0f, ro);
  const Baked b = bakeGl(s, 6.0f, ro);
  ASSERT_EQ(a.lighting.sh.size(), b.lighting.sh.size());
  for (size_t pg = 0; pg < a.lighting.sh.size(); ++pg) {
    ASSERT_EQ(a.lighting.sh[pg].size(), b.lighting.sh[pg].size());
    EXPECT_EQ(0, std::memcmp(a.lighting.sh[pg].data(), b.lighting.sh[pg].data(),
                             a.lighting.sh[pg].size() * sizeof(a.lighting.sh[pg][0])))
        << "page " << pg;
  }
}

TEST(GlRadiosity, ThePlanTakesTheCubeSamplerAndRefusesTheHemispheresOptions) {
  BakeOptions o;
  const BakeOptionSpec* spec = findBakeOption("capture");
  ASSERT_NE(spec, nullptr);
  ASSERT_TRUE(applyBakeOption(o, *spec, "gl").ok());
  EXPECT_EQ(o.capture, CaptureBackend::Gl);
  for (BakeQuality q : {BakeQuality::Draft, BakeQuality::Default, BakeQuality::High}) {
    o.quality = q;
    const BakeSettings st = resolveSettings(o, nullptr);
    EXPECT_EQ(st.sampler, CaptureSampler::Cube);
    EXPECT_FALSE(st.jitter);
    EXPECT_EQ(st.capture, CaptureBackend::Gl);
  }
  BakeOptions v;
  const glim::Status bad = applyBakeOption(v, *spec, "vulkan");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.message().find("embree or gl"), std::string::npos) << bad.message();
  BakeOptions h = o;
  h.sampler = CaptureSampler::Hemisphere;
  EXPECT_FALSE(validateBakeOptions(h).ok());
  BakeOptions r = o;
  r.hemisphereSamples = 300;
  EXPECT_FALSE(validateBakeOptions(r).ok());
  EXPECT_TRUE(validateBakeOptions(o).ok());

  // The cube sampler's cubes: twisted unless told otherwise; --cube-frame needs the cube sampler.
  EXPECT_EQ(resolveSettings(o, nullptr).cubeFrame, CubeFrame::Twisted);
  const BakeOptionSpec* frame = findBakeOption("cube-frame");
  ASSERT_NE(frame, nullptr);
  BakeOptions w = o;
  ASSERT_TRUE(applyBakeOption(w, *frame, "world").ok());
  EXPECT_EQ(resolveSettings(w, nullptr).cubeFrame, CubeFrame::World);
  EXPECT_TRUE(validateBakeOptions(w).ok());
  BakeOptions hf;
  ASSERT_TRUE(applyBakeOption(hf, *frame, "normal").ok());
  const glim::Status refused = validateBakeOptions(hf);  // the presets' hemisphere sampler
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.message().find("--cube-frame"), std::string::npos) << refused.message();
  EXPECT_NE(refused.message().find("hemisphere"), std::string::npos) << refused.message();
  EXPECT_FALSE(applyBakeOption(hf, *frame, "diagonal").ok());
  EXPECT_EQ(resolveSettings(BakeOptions{}, nullptr).cubeFrame, CubeFrame::World) << "the hemisphere sampler has no cube";
}

// glimcook on a generated level: the plan says gl, a bad combination fails naming the options and
// writes nothing, the baked level verifies and is the same bytes twice.
TEST(GlRadiosity, GlimcookBakesWithTheGlCapture) {
  REQUIRE_GL();
  using glim::test::readFile;
  using glim::test::runCommand;
  const std::string bin = GLIM_BIN_DIR;
  const std::string dir = ::testing::TempDir() + "glim_gl_capture_cli";
  ASSERT_EQ(0, runCommand("rm -rf " + dir + " && mkdir -p " + dir));
  ASSERT_EQ(0, runCommand(bin + "/glim-make-sample courtyard -o " + dir + " > /dev/null"));
  const std::string level = dir + "/courtyard.gltf";
  const std::string common = " --quality draft --lightmap-budget 4096 --threads 2";
  ASSERT_EQ(0, runCommand(bin + "/glimcook plan " + level + common + " --capture gl --json > " + dir + "/plan.json"));
  const std::string plan = readFile(dir + "/plan.json");
  EXPECT_NE(plan.find("\"capture\": \"gl\""), std::string::npos) << plan;
  EXPECT_NE(plan.find("\"sampler\": \"cube\""), std::string::npos);
  EXPECT_NE(plan.find("\"cubeFrame\": \"twist\""), std::string::npos) << plan;

  EXPECT_NE(0, runCommand(bin + "/glimcook bake " + level + common + " --capture gl --sampler hemisphere -o " + dir +
                          "/bad.glim 2> " + dir + "/bad.txt"));
  EXPECT_NE(readFile(dir + "/bad.txt").find("--capture gl"), std::string::npos) << readFile(dir + "/bad.txt");
  EXPECT_TRUE(readFile(dir + "/bad.glim").empty());

  // No GL 3.3 core context (Mesa told to offer GL 3.0 at most): the bake fails naming the option and
  // the missing context, and writes nothing. Only asserted on Mesa, which reads the variable.
  Scene one;
  addGround(one, 1.0f, addMaterial(one, glm::vec3(0.5f)));
  auto probe = GlCapture::create(one);
  ASSERT_TRUE(probe.ok());
  if ((*probe)->deviceInfo().find("Mesa") != std::string::npos) {
    EXPECT_NE(0, runCommand("MESA_GL_VERSION_OVERRIDE=3.0 " + bin + "/glimcook bake " + level + common +
                            " --capture gl -o " + dir + "/nogl.glim > " + dir + "/nogl.txt 2>&1"));
    const std::string why = readFile(dir + "/nogl.txt");
    EXPECT_NE(why.find("--capture gl"), std::string::npos) << why;
    EXPECT_NE(why.find("GL 3.3"), std::string::npos) << why;
    EXPECT_TRUE(readFile(dir + "/nogl.glim").empty());
  }

  for (const char* out : {"a.glim", "b.glim"})
    ASSERT_EQ(0, runCommand(bin + "/glimcook bake " + level + common + " --capture gl -o " + dir + "/" + out + " > " +
                            dir + "/" + out + ".log 2>&1"))
        << readFile(dir + "/" + out + ".log");
  EXPECT_NE(readFile(dir + "/a.glim.log").find("GL raster"), std::string::npos);
  if (readFile(dir + "/a.glim.log").find("llvmpipe") != std::string::npos) {
    EXPECT_NE(readFile(dir + "/a.glim.log").find("software rasteriser"), std::string::npos) << "the bake says Embree is faster here";
  }
  ASSERT_EQ(0, runCommand(bin + "/glimcook verify " + dir + "/a.glim > /dev/null"));
  const std::string a = readFile(dir + "/a.glim"), b = readFile(dir + "/b.glim");
  EXPECT_FALSE(a.empty());
  EXPECT_TRUE(a == b) << "two --capture gl bakes differ";
}

}  // namespace
