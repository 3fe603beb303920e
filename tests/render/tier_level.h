// The device-tier test level, built in code and baked once per test binary:
// a 16 m ground, a wall at the back, a static lightmapped box casting a sun
// shadow, a dynamic box (probe-lit, InstanceLighting::Dynamic) standing in the
// sun, a probe volume around it, a sun and a gradient sky. Plus the helpers the
// render tests share: cameras, contexts that may be missing, frames read back.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "platform/context.h"
#include "platform/result.h"
#include "runtime/format/level.h"
#include "runtime/render/renderer.h"
#include "runtime/render/view_setup.h"
#include "tests/render/image_compare.h"

namespace glim::test {

// Geometry of the level, in world space, for the tests that project points.
struct TierLevelLayout {
  glm::vec3 sunDirection;              // the direction the sunlight travels
  glm::vec3 staticBoxMin, staticBoxMax;
  glm::vec3 dynamicBoxHalf;            // the dynamic box's mesh is [-half.x, half.x] x [0, 2 half.y] x ...
  glm::vec3 dynamicBoxPosition;        // its baked placement (translation of the instance)
  float dynamicShadowDistance;         // metres, set on the level after the bake
};
const TierLevelLayout& tierLevelLayout();

// The baked level (bakeLevel at draft-like settings, ~1-3 s), made on first use.
// Fails with the bake's message.
const Result<format::Level>& tierLevel();
// A fresh bake of the same scene and options on `threads` threads (0 = all cores),
// with the same post-bake settings as tierLevel(); no cache.
Result<format::Level> bakeTierLevel(int threads);
// Index of the dynamic box among the level's instances.
size_t dynamicInstance(const format::Level& level);

// Perspective camera looking from `eye` at `target` (yfov 0.9 rad, near 0.1, far 200).
render::CameraView lookAtCamera(const glm::vec3& eye, const glm::vec3& target, float aspect);
// The view the goldens and most measurements use.
render::CameraView mainCamera(float aspect);

// World point -> pixel (x right, y down, top-down rows as readPixels returns), or
// nullopt behind the camera.
std::optional<glm::vec2> projectToPixel(const render::CameraView& camera, const glm::vec3& world, int width,
                                        int height);

// An axis-aligned box in world space, and whether pixels see one.
struct Box {
  glm::vec3 lo, hi;
};
bool rayHitsBox(const glm::vec3& origin, const glm::vec3& direction, const Box& box);
// Whether any of the pixel's centre and corners (one pixel of margin) sees one of the boxes.
bool boxesCover(const render::CameraView& camera, const std::vector<Box>& boxes, int x, int y, int width, int height);
bool boxCovers(const render::CameraView& camera, const Box& box, int x, int y, int width, int height);

// The context providers the render tests use: the default order, or the one named by
// $GLIM_TEST_PROVIDER (egl-surfaceless, egl-device, egl, osmesa) to run the goldens
// and measurements on a particular provider.
std::vector<platform::Provider> testProviders();
// A ViewRequest with testProviders() filled in.
render::ViewRequest viewRequest();

// Whether a context of this API can be made here (cached); *why says why not.
bool haveContext(platform::Api api, std::string* why);

// One frame of `camera` into the view's target, read back as RGB. Checks the frame
// for GL errors (renderFrame's own check and an explicit glGetError after it).
Result<RgbImage> renderRgb(render::ViewSetup& view, const render::CameraView& camera,
                           render::FrameStats* stats = nullptr);

// Where failure artefacts go: <build>/test-output/render/<sub> (the build tree, never
// the source tree), else $TMPDIR/glim-test-output/render/<sub>. Created on demand.
std::string testOutputDir(const std::string& sub);

}  // namespace glim::test
