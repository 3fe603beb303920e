#include "tests/render/tier_level.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>

#include <unistd.h>

#include <glm/gtc/matrix_transform.hpp>

#include "cooker/bake/bake_level.h"
#include "cooker/pack/encode_level.h"
#include "platform/gl.h"
#include "runtime/format/reader.h"
#include "tests/support/scene_builders.h"

namespace glim::test {

namespace {

double g_bakeSeconds = 0.0;

cook::Scene buildScene(const TierLevelLayout& L) {
  cook::Scene s;
  const int ground = addMaterial(s, glm::vec3(0.5f));
  const int wall = addMaterial(s, glm::vec3(0.65f, 0.6f, 0.55f));
  const int block = addMaterial(s, glm::vec3(0.4f, 0.5f, 0.7f));
  const int dynamic = addMaterial(s, glm::vec3(0.75f, 0.35f, 0.2f));
  addGround(s, 8.0f, ground);                                    // [-8, 8]^2 at y = 0
  addBox(s, {-7.0f, 0.0f, -7.0f}, {7.0f, 3.0f, -6.5f}, false, wall);  // the back wall
  addBox(s, L.staticBoxMin, L.staticBoxMax, false, block);       // static, lightmapped, casts the DF shadow
  // The dynamic box: its mesh around the origin on the ground, placed by the instance.
  addBox(s, {-L.dynamicBoxHalf.x, 0.0f, -L.dynamicBoxHalf.z},
         {L.dynamicBoxHalf.x, 2.0f * L.dynamicBoxHalf.y, L.dynamicBoxHalf.z}, false, dynamic);
  cook::Instance& dyn = s.instances.back();
  dyn.name = "dynamic-box";
  dyn.dynamic = true;
  dyn.lightmapped = false;
  dyn.transform = glm::translate(glm::mat4(1.0f), L.dynamicBoxPosition);

  s.sky.type = cook::SkyType::Gradient;
  s.sky.zenith = glm::vec3(0.12f, 0.2f, 0.4f);
  s.sky.horizon = glm::vec3(0.3f, 0.34f, 0.4f);
  s.sky.ground = glm::vec3(0.12f, 0.11f, 0.1f);
  cook::PunctualLight sun;
  sun.name = "sun";
  sun.type = cook::PunctualType::Directional;
  sun.direction = L.sunDirection;
  sun.color = glm::vec3(1.0f, 0.95f, 0.85f);
  sun.intensity = 3.0f;
  s.lights.push_back(sun);
  // Probes around the dynamic box and its shadow (1 m spacing).
  s.probeVolumes.push_back({glm::vec3(-2.0f, 0.25f, -2.0f), glm::vec3(4.0f, 2.25f, 4.0f), 1.0f});
  return s;
}

}  // namespace

const TierLevelLayout& tierLevelLayout() {
  static const TierLevelLayout layout = {
      glm::normalize(glm::vec3(0.8f, -1.0f, 0.3f)),
      glm::vec3(-4.5f, 0.0f, -3.5f), glm::vec3(-3.5f, 2.0f, -2.5f),
      glm::vec3(0.5f, 0.8f, 0.5f),
      glm::vec3(1.0f, 0.0f, 0.5f),
      20.0f,
  };
  return layout;
}

namespace {

Result<format::Level> bakeOnce(int threads) {
  cook::BakeOptions o;
  o.threads = threads;
  o.quality = cook::BakeQuality::Draft;
  o.cubeResolution = 8;
  o.bounces = 1;
  o.texelsPerMeter = 3.0f;
  o.shadowMapResolution = 1024;
  o.pack.environmentSize = 32;
  o.pack.environmentSamples = 256;
  cook::BakeReport report;
  auto t0 = std::chrono::steady_clock::now();
  auto baked = cook::bakeLevel(buildScene(tierLevelLayout()), o, report);
  g_bakeSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!baked) return makeError("tier test level: " + baked.message());
  return baked;
}

Result<format::Level> finishLevel(format::Level level) {
  if (!level.hasStaticShadow) return makeError("tier test level: the bake made no static shadow");
  if (level.probeGrids.empty()) return makeError("tier test level: the bake made no probes");
  // A short dynamic shadow range: sharper map texels over this small level, and a far
  // camera is beyond it without going far out.
  level.staticShadow.dynamicShadowDistance = tierLevelLayout().dynamicShadowDistance;
  return level;
}

// ctest runs every test case in a process of its own; the bake is shared between them
// through a file in the build tree named after this executable's size and time stamp,
// so a rebuilt test binary (new bake or format code) never reads an old bake.
std::string bakeCachePath() {
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) return {};
  const auto stamp = std::filesystem::last_write_time(exe, ec).time_since_epoch().count();
  if (ec) return {};
  const auto size = std::filesystem::file_size(exe, ec);
  if (ec) return {};
  return testOutputDir("cache") + "/tier_level_" + std::to_string(size) + "_" + std::to_string(uint64_t(stamp)) + ".glim";
}

}  // namespace

const Result<format::Level>& tierLevel() {
  static const Result<format::Level> level = []() -> Result<format::Level> {
    const std::string cache = bakeCachePath();
    std::optional<format::Level> loaded;
    if (!cache.empty() && std::filesystem::exists(cache)) {
      if (auto fromFile = format::loadLevelFile(cache)) loaded = std::move(*fromFile);
    }
    if (!loaded) {
      auto baked = bakeOnce(0);
      if (!baked) return baked.error();
      if (!cache.empty()) {
        if (auto bytes = pack::encodeLevel(*baked)) {
          // Written whole to a temporary name, then renamed: concurrent test processes
          // read either nothing or a complete file.
          const std::string tmp = cache + ".tmp" + std::to_string(::getpid());
          std::ofstream out(tmp, std::ios::binary);
          out.write(reinterpret_cast<const char*>(bytes->data()), std::streamsize(bytes->size()));
          out.close();
          std::error_code ec;
          if (out)
            std::filesystem::rename(tmp, cache, ec);
          else
            std::filesystem::remove(tmp, ec);
          // Bakes of earlier builds of this binary are dead weight.
          const std::filesystem::path dir = std::filesystem::path(cache).parent_path();
          for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
            const std::string name = entry.path().filename().string();
            if (name.rfind("tier_level_", 0) == 0 && name.find(".tmp") == std::string::npos &&
                entry.path() != std::filesystem::path(cache))
              std::filesystem::remove(entry.path(), ec);
          }
        }
      }
      std::printf("tier test level baked in %.2f s (%s)\n", g_bakeSeconds,
                  cache.empty() ? "not cached" : cache.c_str());
      loaded = std::move(*baked);
    }
    return finishLevel(std::move(*loaded));
  }();
  return level;
}

Result<format::Level> bakeTierLevel(int threads) {
  auto baked = bakeOnce(threads);
  if (!baked) return baked.error();
  return finishLevel(std::move(*baked));
}

size_t dynamicInstance(const format::Level& level) {
  for (size_t i = 0; i < level.instances.size(); ++i)
    if (level.instances[i].lighting == format::InstanceLighting::Dynamic) return i;
  return level.instances.size();
}

render::CameraView lookAtCamera(const glm::vec3& eye, const glm::vec3& target, float aspect) {
  render::CameraView v;
  v.position = eye;
  v.forward = glm::normalize(target - eye);
  v.view = glm::lookAt(eye, target, glm::vec3(0.0f, 1.0f, 0.0f));
  v.proj = glm::perspective(0.9f, aspect, 0.1f, 200.0f);
  return v;
}

render::CameraView mainCamera(float aspect) {
  return lookAtCamera(glm::vec3(4.0f, 3.8f, 5.0f), glm::vec3(-1.0f, 0.4f, -1.5f), aspect);
}

std::optional<glm::vec2> projectToPixel(const render::CameraView& camera, const glm::vec3& world, int width,
                                        int height) {
  glm::vec4 clip = camera.proj * camera.view * glm::vec4(world, 1.0f);
  if (!(clip.w > 0.0f)) return std::nullopt;
  glm::vec3 ndc = glm::vec3(clip) / clip.w;
  return glm::vec2((ndc.x * 0.5f + 0.5f) * float(width), (0.5f - ndc.y * 0.5f) * float(height));
}

bool rayHitsBox(const glm::vec3& o, const glm::vec3& d, const Box& b) {
  float t0 = 0.0f, t1 = 1e30f;
  for (int a = 0; a < 3; ++a) {
    if (std::fabs(d[a]) < 1e-12f) {
      if (o[a] < b.lo[a] || o[a] > b.hi[a]) return false;
      continue;
    }
    float ta = (b.lo[a] - o[a]) / d[a], tb = (b.hi[a] - o[a]) / d[a];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  return true;
}

bool boxesCover(const render::CameraView& cam, const std::vector<Box>& boxes, int x, int y, int w, int h) {
  const glm::mat4 inv = glm::inverse(cam.proj * cam.view);
  for (float dy : {-1.0f, 0.5f, 2.0f})
    for (float dx : {-1.0f, 0.5f, 2.0f}) {
      float nx = (float(x) + dx) / float(w) * 2.0f - 1.0f, ny = 1.0f - (float(y) + dy) / float(h) * 2.0f;
      glm::vec4 far = inv * glm::vec4(nx, ny, 1.0f, 1.0f);
      glm::vec3 dir = glm::vec3(far) / far.w - cam.position;
      for (const Box& box : boxes)
        if (rayHitsBox(cam.position, dir, box)) return true;
    }
  return false;
}

bool boxCovers(const render::CameraView& cam, const Box& box, int x, int y, int w, int h) {
  return boxesCover(cam, {box}, x, y, w, h);
}

std::vector<platform::Provider> testProviders() {
  const char* v = std::getenv("GLIM_TEST_PROVIDER");
  platform::Provider p;
  if (v && *v && platform::parseProvider(v, &p)) return {p};
  return platform::ContextOptions{}.order;
}

render::ViewRequest viewRequest() {
  render::ViewRequest r;
  r.providers = testProviders();
  return r;
}

bool haveContext(platform::Api api, std::string* why) {
  static std::mutex mutex;
  static std::map<platform::Api, std::string> failures;
  static std::map<platform::Api, bool> known;
  std::lock_guard<std::mutex> lock(mutex);
  if (!known.count(api)) {
    platform::ContextOptions options;
    options.order = testProviders();
    auto context = platform::createHeadlessContext(api, options);
    known[api] = bool(context);
    if (!context) failures[api] = context.message();
  }
  if (!known[api] && why) *why = failures[api];
  return known[api];
}

Result<RgbImage> renderRgb(render::ViewSetup& view, const render::CameraView& camera, render::FrameStats* stats) {
  if (!view.context->makeCurrent()) return makeError("cannot make the view's context current");
  while (glGetError() != GL_NO_ERROR) {
  }
  auto frame = view.renderer->renderFrame(camera, view.target->width(), view.target->height(),
                                          view.target->framebuffer());
  if (!frame) return frame.error();
  if (GLenum e = glGetError(); e != GL_NO_ERROR)
    return makeError("glGetError after renderFrame: " + std::to_string(e));
  if (stats) *stats = *frame;
  std::vector<uint8_t> rgba = view.target->readPixels();
  if (GLenum e = glGetError(); e != GL_NO_ERROR) return makeError("glGetError after readPixels: " + std::to_string(e));
  return rgbFromRgba(rgba, view.target->width(), view.target->height());
}

std::string testOutputDir(const std::string& sub) {
  std::error_code ec;
  std::filesystem::path dir = std::filesystem::path(GLIM_BIN_DIR).parent_path() / "test-output" / "render" / sub;
  std::filesystem::create_directories(dir, ec);
  if (ec) {
    dir = std::filesystem::temp_directory_path() / "glim-test-output" / "render" / sub;
    std::filesystem::create_directories(dir, ec);
  }
  return dir.string();
}

}  // namespace glim::test
