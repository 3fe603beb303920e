// The courtyard through the Embree capture with its repeated meshes instanced (walls, columns,
// roofs: 12-triangle boxes placed up to 18 times, some turned a quarter about y).
//
// Embree 3.13's coherent packet traversal of occlusion rays did not return for some packets
// of this scene once all 16 rays were blocked inside an instance: `glimcook plan` spun for
// minutes in the closure estimate, an occlusion-only capture of lightmap texels. The capture
// traces occlusion packets as incoherent when the scene has instances; this test runs that
// capture on ground points under the arcade, where it hung, and checks it against the
// flattened scene.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "cooker/capture/embree_capture.h"
#include "cooker/import/import.h"
#include "runtime/math/sh.h"
#include "tests/samples/generated_sample.h"

namespace {

using namespace glim;

TEST(CourtyardCapture, OcclusionOnlyWithInstancedMeshesFinishesAndMatchesFlattened) {
  const auto& g = sample::test::generatedCourtyard();
  ASSERT_TRUE(g.error.empty()) << g.error;
  auto scene = cook::importScene((g.dir / "courtyard.gltf").string());
  ASSERT_TRUE(scene.ok()) << scene.message();

  // Ground points facing up along the north arcade and in the open yard (texel height: 0.57 mm,
  // the normal offset of a lightmap texel).
  std::vector<cook::CapturePoint> pts;
  for (int i = 0; i < 96; ++i) {
    cook::CapturePoint p;
    const float x = -18.5f + 0.39f * float(i);
    const float z = (i % 3 == 0) ? -19.083334f : (i % 3 == 1) ? -16.0f + 0.05f * float(i) : 4.0f - 0.1f * float(i);
    p.position = {x, 0.00056789082f, z};
    p.normal = {0.0f, 1.0f, 0.0f};
    p.sampleKey = uint64_t(i);
    pts.push_back(p);
  }
  pts[0].position = {-12.583333f, 0.00056789082f, -19.083334f};  // the point the estimate hung at
  cook::RadianceFn sky = [](const cook::SurfaceHit& h, const glm::vec3&) {
    return h.kind == cook::SurfaceHit::Kind::Miss ? glm::vec3(1.0f) : glm::vec3(0.0f);
  };
  std::vector<cook::CaptureResult> results;
  for (bool instancing : {true, false}) {
    cook::EmbreeSceneOptions eo;
    eo.instancing = instancing;
    eo.instancingMinTriangles = 0;  // the boxes are small: instance them all the same
    auto capture = cook::makeEmbreeCapture(*scene, eo);
    ASSERT_TRUE(capture.ok()) << capture.message();
    cook::CaptureOptions co;
    co.cubeResolution = 16;
    co.jitter = true;
    co.threads = 2;
    co.occlusionOnly = true;
    results.push_back((*capture)->capture(pts, sky, co));
  }
  ASSERT_EQ(results[0].sh.size(), pts.size());
  size_t covered = 0;
  for (size_t k = 0; k < pts.size(); ++k) {
    // Open share of the hemisphere: irradiance / π under the unit sky.
    const float a = math::shIrradiance(results[0].sh[k], pts[k].normal).g / 3.14159265f;
    const float b = math::shIrradiance(results[1].sh[k], pts[k].normal).g / 3.14159265f;
    EXPECT_NEAR(a, b, 0.01f) << "point " << k;  // a grazing ray decided by float rounding now and then
    covered += a < 0.9f;
  }
  EXPECT_GT(covered, pts.size() / 4) << "the arcade roofs and the walls cover part of the points' sky";
}

}  // namespace
