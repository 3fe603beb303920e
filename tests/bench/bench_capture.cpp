// Capture throughput against raw Embree on the same rays: how close the capture
// (ray generation, hit description, shading callback, SH projection) comes to the
// practical limit of this machine — Embree's 16-ray packets in the capture's own ray order. Run: build/bin/bench_capture [--benchmark_repetitions=5]
// Scene: ../shared/assets/gazebo (lightmapper.h's) when present, else a synthetic box field.
#include <benchmark/benchmark.h>
#include <embree3/rtcore.h>

#include <algorithm>
#include <filesystem>
#include <limits>
#include <random>

#include "cooker/capture/cube_sh.h"
#include "cooker/capture/embree_capture.h"
#include "cooker/import/import.h"
#include "tests/support/surface_points.h"

namespace {

using namespace glim::cook;

const Scene& benchScene() {
  static Scene scene = [] {
    const std::string path = GLIM_SHARED_DIR "/assets/gazebo/gazebo.gltf";
    if (std::filesystem::exists(path)) {
      auto s = importScene(path);
      if (s.ok()) return std::move(*s);
    }
    Scene s;  // 400 boxes on a ground plane
    Primitive p;
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> u(-20.0f, 20.0f);
    auto quad = [&](glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 d) {
      uint32_t base = uint32_t(p.positions.size());
      p.positions.insert(p.positions.end(), {a, b, c, d});
      for (uint32_t t : {0u, 1u, 2u, 0u, 2u, 3u}) p.indices.push_back(base + t);
    };
    quad({-25, 0, -25}, {-25, 0, 25}, {25, 0, 25}, {25, 0, -25});
    for (int i = 0; i < 400; ++i) {
      glm::vec3 lo(u(rng), 0, u(rng)), hi = lo + glm::vec3(1, 2, 1);
      quad({lo.x, hi.y, lo.z}, {lo.x, hi.y, hi.z}, {hi.x, hi.y, hi.z}, {hi.x, hi.y, lo.z});
      quad({lo.x, lo.y, lo.z}, {lo.x, hi.y, lo.z}, {hi.x, hi.y, lo.z}, {hi.x, lo.y, lo.z});
      quad({lo.x, lo.y, hi.z}, {hi.x, lo.y, hi.z}, {hi.x, hi.y, hi.z}, {lo.x, hi.y, hi.z});
    }
    Mesh m;
    m.primitives.push_back(p);
    s.meshes.push_back(m);
    Instance inst;
    inst.mesh = 0;
    s.instances.push_back(inst);
    return s;
  }();
  return scene;
}

// Points on the scene's triangles, normals from the triangles.
std::vector<CapturePoint> benchPoints(size_t count) {
  return glim::test::surfacePoints(benchScene().meshes[0].primitives[0], count);
}

constexpr int kCube = 16;
constexpr size_t kPoints = 2000;

// Arg 0: threads; arg 1: 1 = a sky-only pass's occlusion rays (CaptureOptions::occlusionOnly).
void BM_Capture(benchmark::State& state) {
  auto capture = makeEmbreeCapture(benchScene());
  std::vector<CapturePoint> pts = benchPoints(kPoints);
  CaptureOptions o;
  o.cubeResolution = kCube;
  o.threads = int(state.range(0));
  o.occlusionOnly = state.range(1) == 1;
  RadianceFn fn = [](const SurfaceHit& h, const glm::vec3&) {
    return h.kind == SurfaceHit::Kind::Miss ? glm::vec3(1.0f) : glm::vec3(0.0f);
  };
  uint64_t rays = 0;
  for (auto _ : state) {
    CaptureResult r = (*capture)->capture(pts, fn, o);
    rays += r.stats.rays;
    benchmark::DoNotOptimize(r.sh.data());
  }
  state.counters["rays/s"] = benchmark::Counter(double(rays), benchmark::Counter::kIsRate);
}

// The capture's own ray order: per face, the cube texels in 4 × 4 tiles (embree_capture.cpp).
std::vector<glm::vec3> tiledCubeDirections(const CubeLayout& layout) {
  std::vector<glm::vec3> dirs;
  const int n = layout.n;
  for (int face = 0; face < 6; ++face)
    for (int j0 = 0; j0 < n; j0 += 4)
      for (int i0 = 0; i0 < n; i0 += 4)
        for (int j = j0; j < std::min(n, j0 + 4); ++j)
          for (int i = i0; i < std::min(n, i0 + 4); ++i) dirs.push_back(layout.centres[layout.index(face, i, j)]);
  return dirs;
}

// The same rays through bare Embree on one thread, nothing else. Arg: 0 = rtcIntersect1 per
// ray (face order); 1 = one rtcIntersect1M stream per point (face order); 2 = rtcIntersect16
// packets in the capture's tiled order; 3 = rtcOccluded16 packets in that order.
void BM_RawEmbree(benchmark::State& state) {
  const Scene& s = benchScene();
  RTCDevice device = rtcNewDevice("threads=1");
  RTCScene scene = rtcNewScene(device);
  rtcSetSceneFlags(scene, RTC_SCENE_FLAG_ROBUST);
  rtcSetSceneBuildQuality(scene, RTC_BUILD_QUALITY_HIGH);
  const Primitive& p = s.meshes[0].primitives[0];
  std::vector<float> v;
  for (const auto& x : p.positions) v.insert(v.end(), {x.x, x.y, x.z});
  v.push_back(0.0f);
  RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
  rtcSetSharedGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, v.data(), 0, 12, p.positions.size());
  rtcSetSharedGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, p.indices.data(), 0, 12, p.indices.size() / 3);
  rtcCommitGeometry(g);
  rtcAttachGeometry(scene, g);
  rtcReleaseGeometry(g);
  rtcCommitScene(scene);

  std::vector<CapturePoint> pts = benchPoints(kPoints);
  CubeLayout layout = makeCubeLayout(kCube);
  const std::vector<glm::vec3> tiled = tiledCubeDirections(layout);
  const float offset = 1e-3f;
  const int mode = int(state.range(0));
  uint64_t rays = 0;
  std::vector<glm::vec3> dirs;
  for (auto _ : state) {
    unsigned hits = 0;
    for (const CapturePoint& pt : pts) {
      glm::vec3 o = pt.position + pt.normal * offset;
      RTCIntersectContext ctx;
      rtcInitIntersectContext(&ctx);
      ctx.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
      dirs.clear();
      for (const glm::vec3& d : mode >= 2 ? tiled : layout.centres)
        if (glm::dot(d, pt.normal) > 0.0f) dirs.push_back(d);
      rays += dirs.size();
      if (mode <= 1) {
        std::vector<RTCRayHit> batch;
        for (const glm::vec3& d : dirs) {
          RTCRayHit rh{};
          rh.ray.org_x = o.x; rh.ray.org_y = o.y; rh.ray.org_z = o.z;
          rh.ray.dir_x = d.x; rh.ray.dir_y = d.y; rh.ray.dir_z = d.z;
          rh.ray.tfar = std::numeric_limits<float>::infinity();
          rh.ray.mask = 0xFFFFFFFFu;
          rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
          if (mode == 1) {
            batch.push_back(rh);
          } else {
            rtcIntersect1(scene, &ctx, &rh);
            hits += rh.hit.geomID != RTC_INVALID_GEOMETRY_ID;
          }
        }
        if (mode == 1) {
          rtcIntersect1M(scene, &ctx, batch.data(), unsigned(batch.size()), sizeof(RTCRayHit));
          for (const auto& rh : batch) hits += rh.hit.geomID != RTC_INVALID_GEOMETRY_ID;
        }
        continue;
      }
      for (size_t base = 0; base < dirs.size(); base += 16) {
        alignas(64) int valid[16];
        alignas(64) RTCRayHit16 rh;
        for (size_t l = 0; l < 16; ++l) {
          const bool on = base + l < dirs.size();
          const glm::vec3 d = on ? dirs[base + l] : glm::vec3(0.0f, 0.0f, 1.0f);
          valid[l] = on ? -1 : 0;
          rh.ray.org_x[l] = o.x; rh.ray.org_y[l] = o.y; rh.ray.org_z[l] = o.z;
          rh.ray.dir_x[l] = d.x; rh.ray.dir_y[l] = d.y; rh.ray.dir_z[l] = d.z;
          rh.ray.tnear[l] = 0.0f;
          rh.ray.tfar[l] = std::numeric_limits<float>::infinity();
          rh.ray.mask[l] = 0xFFFFFFFFu;
          rh.ray.flags[l] = 0;
          rh.ray.time[l] = 0.0f;
          rh.ray.id[l] = unsigned(l);
          rh.hit.geomID[l] = RTC_INVALID_GEOMETRY_ID;
        }
        if (mode == 2) {
          rtcIntersect16(valid, scene, &ctx, &rh);
          for (size_t l = 0; l < 16; ++l) hits += valid[l] && rh.hit.geomID[l] != RTC_INVALID_GEOMETRY_ID;
        } else {
          rtcOccluded16(valid, scene, &ctx, &rh.ray);
          for (size_t l = 0; l < 16; ++l) hits += valid[l] && rh.ray.tfar[l] < 0.0f;
        }
      }
    }
    benchmark::DoNotOptimize(hits);
  }
  state.counters["rays/s"] = benchmark::Counter(double(rays), benchmark::Counter::kIsRate);
  rtcReleaseScene(scene);
  rtcReleaseDevice(device);
}

}  // namespace

BENCHMARK(BM_Capture)->Args({1, 0})->Args({2, 0})->Args({1, 1})->Args({2, 1})->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_RawEmbree)->Arg(0)->Arg(1)->Arg(2)->Arg(3)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_MAIN();
