#include "cooker/capture/embree_capture.h"

#include <embree3/rtcore.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>

#include "cooker/capture/cube_sh.h"
#include "cooker/capture/spatial_order.h"
#include "cooker/parallel/parallel_for.h"

namespace glim::cook {

namespace {

// What a geometry id stands for, and its triangles for hit normals: world space, or object
// space for the primitives of a shared mesh's sub-scene (instance -1 there: the Embree
// instance that was hit says which scene instance it is).
struct GeometryInfo {
  SurfaceHit::Kind kind = SurfaceHit::Kind::Mesh;
  int instance = -1;
  int primitive = -1;
  int shapeLight = -1;
  std::vector<float> positions;    // xyz per vertex (Embree reads it in place, padded)
  std::vector<uint32_t> indices;   // 3 per triangle
  std::vector<glm::vec3> normals;  // unit geometric normal per triangle (front: counter-clockwise)
};

// A mesh that several instances place, traced once in object space (EmbreeSceneOptions::instancing).
struct SharedMesh {
  RTCScene scene = nullptr;
  std::vector<int> geometryOf;  // sub-scene geometry id -> geometries_ index
};

// One Embree instance of a shared mesh.
struct InstanceInfo {
  int instance = -1;                // Scene::instances index
  const SharedMesh* mesh = nullptr;
  // Object-space triangle normals to world space: the cofactor matrix det(M)·M⁻ᵀ of the
  // transform's linear part. The normal of the transformed triangle, cross(Mb − Ma, Mc − Ma),
  // is exactly cof(M)·cross(b − a, c − a), so a mirroring transform turns the front the way
  // the world-space triangles of the flattened scene face.
  glm::mat3 normalMatrix{1.0f};
};

uint64_t splitmix64(uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

// Two uniform numbers in [0, 1) from a 64-bit hash (24 bits each: exact in float).
glm::dvec2 hashToUnit2(uint64_t h) {
  return {double(h & 0xFFFFFF) / double(1 << 24), double((h >> 24) & 0xFFFFFF) / double(1 << 24)};
}

const glm::vec3 kBoxCorners[8] = {{-0.5f, -0.5f, -0.5f}, {0.5f, -0.5f, -0.5f}, {0.5f, 0.5f, -0.5f},
                                  {-0.5f, 0.5f, -0.5f}, {-0.5f, -0.5f, 0.5f}, {0.5f, -0.5f, 0.5f},
                                  {0.5f, 0.5f, 0.5f},   {-0.5f, 0.5f, 0.5f}};
// Outward-facing, counter-clockwise.
const uint32_t kBoxTriangles[36] = {0, 2, 1, 0, 3, 2, 4, 5, 6, 4, 6, 7, 0, 1, 5, 0, 5, 4,
                                    3, 6, 2, 3, 7, 6, 0, 4, 7, 0, 7, 3, 1, 2, 6, 1, 6, 5};

class EmbreeCapture final : public RadianceCapture {
 public:
  EmbreeCapture() = default;
  ~EmbreeCapture() override {
    if (scene_) rtcReleaseScene(scene_);
    for (const auto& m : sharedMeshes_)
      if (m->scene) rtcReleaseScene(m->scene);
    if (device_) rtcReleaseDevice(device_);
  }
  EmbreeCapture(const EmbreeCapture&) = delete;
  EmbreeCapture& operator=(const EmbreeCapture&) = delete;

  Status build(const Scene& scene, const EmbreeSceneOptions& options) {
    // One build thread: Embree's BVH (and so tie-breaking between equally near hits)
    // must not depend on how many cores the machine has.
    incoherentBelowRays_ = size_t(std::max(0, options.incoherentBelowRays));
    device_ = rtcNewDevice("threads=1,set_affinity=0");
    if (!device_) return makeError("Embree: rtcNewDevice failed (error " + std::to_string(rtcGetDeviceError(nullptr)) + ")");
    if (rtcGetDeviceProperty(device_, RTC_DEVICE_PROPERTY_RAY_MASK_SUPPORTED) == 0)
      return makeError("Embree: this build lacks ray masks, which keep shape lights from casting shadows");
    scene_ = rtcNewScene(device_);
    rtcSetSceneFlags(scene_, RTC_SCENE_FLAG_ROBUST);
    rtcSetSceneBuildQuality(scene_, RTC_BUILD_QUALITY_HIGH);

    // Meshes placed by several included instances (with invertible transforms: Embree traces
    // an instance by taking the ray into object space), large enough, are shared; the rest are
    // flattened.
    auto included = [&](const Instance& inst) {
      return !(inst.dynamic && !options.includeDynamic) && inst.mesh >= 0 && size_t(inst.mesh) < scene.meshes.size();
    };
    auto instanceable = [&](const Instance& inst) {
      const float det = glm::determinant(glm::mat3(inst.transform));
      return std::isfinite(det) && det != 0.0f && inst.transform[0][3] == 0.0f && inst.transform[1][3] == 0.0f &&
             inst.transform[2][3] == 0.0f && inst.transform[3][3] == 1.0f;
    };
    std::vector<size_t> placements(scene.meshes.size(), 0);
    if (options.instancing)
      for (const Instance& inst : scene.instances)
        if (included(inst) && instanceable(inst)) ++placements[size_t(inst.mesh)];
    std::vector<bool> share(scene.meshes.size(), false);
    for (size_t m = 0; m < scene.meshes.size(); ++m) {
      size_t triangles = 0;
      for (const Primitive& p : scene.meshes[m].primitives) triangles += p.triangleCount();
      share[m] = placements[m] >= 2 && triangles > 0 &&
                 (triangles >= options.instancingMinTriangles || triangles * placements[m] >= options.instancingMinCopies);
    }
    std::vector<const SharedMesh*> shared(scene.meshes.size(), nullptr);
    for (size_t ii = 0; ii < scene.instances.size(); ++ii) {
      const Instance& inst = scene.instances[ii];
      if (!included(inst)) continue;
      const Mesh& mesh = scene.meshes[size_t(inst.mesh)];
      if (share[size_t(inst.mesh)] && instanceable(inst)) {
        const SharedMesh*& m = shared[size_t(inst.mesh)];
        if (!m) m = addSharedMesh(mesh);
        addInstance(*m, int(ii), inst.transform);
        continue;
      }
      for (size_t pi = 0; pi < mesh.primitives.size(); ++pi) {
        const Primitive& prim = mesh.primitives[pi];
        if (prim.indices.empty()) continue;
        GeometryInfo g;
        g.kind = SurfaceHit::Kind::Mesh;
        g.instance = int(ii);
        g.primitive = int(pi);
        g.positions.reserve(prim.positions.size() * 3 + 1);
        for (const glm::vec3& p : prim.positions) {
          glm::vec3 w = glm::vec3(inst.transform * glm::vec4(p, 1.0f));
          g.positions.insert(g.positions.end(), {w.x, w.y, w.z});
        }
        g.indices = prim.indices;
        addTriangles(scene_, std::move(g));
      }
    }
    if (options.includeShapeLights) {
      for (size_t li = 0; li < scene.shapeLights.size(); ++li) {
        const ShapeLight& light = scene.shapeLights[li];
        GeometryInfo g;
        g.kind = SurfaceHit::Kind::ShapeLight;
        g.shapeLight = int(li);
        if (light.type == ShapeType::Sphere) {
          addSphere(std::move(g), glm::vec3(light.transform[3]), light.radius);
        } else {
          for (const glm::vec3& c : kBoxCorners) {
            glm::vec3 w = glm::vec3(light.transform * glm::vec4(c * light.size, 1.0f));
            g.positions.insert(g.positions.end(), {w.x, w.y, w.z});
          }
          g.indices.assign(std::begin(kBoxTriangles), std::end(kBoxTriangles));
          addTriangles(scene_, std::move(g));
        }
      }
    }
    // Sparse packets go incoherent only in a scene large enough (EmbreeSceneOptions).
    size_t traced = 0;
    for (const auto& g : geometries_)
      if (g->instance >= 0) traced += g->indices.size() / 3;
    for (const InstanceInfo& inst : instances_)
      for (const int gi : inst.mesh->geometryOf)
        if (gi >= 0) traced += geometries_[size_t(gi)]->indices.size() / 3;
    if (traced < options.incoherentMinTriangles) incoherentBelowRays_ = 0;
    rtcCommitScene(scene_);
    RTCError err = rtcGetDeviceError(device_);
    if (err != RTC_ERROR_NONE) return makeError("Embree: scene build failed (error " + std::to_string(int(err)) + ")");
    return {};
  }

  CaptureResult capture(const std::vector<CapturePoint>& points, const RadianceFn& radiance,
                        const CaptureOptions& options) const override {
    auto start = std::chrono::steady_clock::now();
    const int n = std::max(1, options.cubeResolution);
    const CubeLayout layout = makeCubeLayout(n);
    CaptureResult result;
    result.sh.resize(points.size());
    result.backFaceFraction.assign(points.size(), 0.0f);
    std::vector<uint64_t> rays(points.size(), 0), back(points.size(), 0);
    std::vector<uint8_t> early(points.size(), 0);

    // Traced along a Morton curve of the positions (spatial_order.h), the results stored by index.
    std::vector<glm::vec3> positions(points.size());
    for (size_t i = 0; i < points.size(); ++i) positions[i] = points[i].position;
    const std::vector<uint32_t> order = mortonOrder(positions);
    parallelForScratch(
        points.size(), kPointChunk, options.threads, [] { return CaptureScratch{}; },
        [&](CaptureScratch& scratch, size_t begin, size_t end) {
          for (size_t k = begin; k < end; ++k) {
            const size_t i = order[k];
            capturePoint(points[i], i, layout, radiance, options, scratch, result.sh[i], rays[i], back[i], early[i]);
          }
        },
        options.progress);
    for (size_t i = 0; i < points.size(); ++i) {
      result.stats.rays += rays[i];
      result.stats.earlyStops += early[i];
      result.stats.backFaceHits += back[i];
      result.backFaceFraction[i] = rays[i] ? float(double(back[i]) / double(rays[i])) : 0.0f;
    }
    result.stoppedEarly = std::move(early);
    result.stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return result;
  }

  std::vector<uint8_t> occluded(const std::vector<ShadowRay>& rays, int threadCount) const override {
    std::vector<uint8_t> out(rays.size(), 0);
    parallelFor(rays.size(), kPointChunk, threadCount, [&](size_t begin, size_t end) {
      for (size_t i = begin; i < end; ++i) {
        RTCIntersectContext context;
        rtcInitIntersectContext(&context);
        context.filter = nullptr;
        RTCRay ray;
        const ShadowRay& r = rays[i];
        ray.org_x = r.origin.x; ray.org_y = r.origin.y; ray.org_z = r.origin.z;
        ray.dir_x = r.direction.x; ray.dir_y = r.direction.y; ray.dir_z = r.direction.z;
        ray.tnear = 0.0f;
        ray.tfar = r.maxDistance;
        ray.mask = kOccluderMask;
        ray.flags = 0;
        ray.time = 0.0f;
        rtcOccluded1(scene_, &context, &ray);
        out[i] = ray.tfar < 0.0f ? 1 : 0;
      }
    });
    return out;
  }

  std::vector<glm::vec3> radianceAlong(const std::vector<TraceRay>& rays, const RadianceFn& radiance,
                                       int threadCount) const override {
    std::vector<glm::vec3> out(rays.size(), glm::vec3(0.0f));
    parallelFor(rays.size(), kPointChunk, threadCount, [&](size_t begin, size_t end) {
      for (size_t i = begin; i < end; ++i) {
        const TraceRay& r = rays[i];
        RTCIntersectContext context;
        rtcInitIntersectContext(&context);
        float tnear = 0.0f;
        SurfaceHit hit;
        // Back faces of the skipped instance are passed by tracing again beyond them (a few at most).
        for (int attempt = 0; attempt < 64; ++attempt) {
          RTCRayHit rh;
          rh.ray.org_x = r.origin.x; rh.ray.org_y = r.origin.y; rh.ray.org_z = r.origin.z;
          rh.ray.dir_x = r.direction.x; rh.ray.dir_y = r.direction.y; rh.ray.dir_z = r.direction.z;
          rh.ray.tnear = tnear;
          rh.ray.tfar = std::numeric_limits<float>::infinity();
          rh.ray.mask = 0xFFFFFFFFu;
          rh.ray.flags = 0;
          rh.ray.time = 0.0f;
          rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
          rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
          rtcIntersect1(scene_, &context, &rh);
          hit = describeHit(rh.hit.geomID, rh.hit.instID[0], rh.hit.primID, rh.hit.u, rh.hit.v, rh.ray.tfar, r.origin,
                            r.direction);
          if (hit.kind != SurfaceHit::Kind::Mesh || hit.instance != r.skipInstance || r.skipInstance < 0 || !hit.backFace)
            break;
          tnear = rh.ray.tfar * (1.0f + 1e-5f) + 1e-5f;
          hit = SurfaceHit{};
        }
        out[i] = radiance(hit, r.direction);
      }
    });
    return out;
  }

 private:
  static constexpr unsigned kOccluderMask = 1u;   // meshes
  static constexpr unsigned kEmitterMask = 2u;    // shape lights
  static constexpr size_t kPointChunk = 64;       // points (or shadow rays) per chunk of the parallel loop

  // The sub-scene of a shared mesh: its primitives in object space, in primitive order.
  const SharedMesh* addSharedMesh(const Mesh& mesh) {
    auto m = std::make_unique<SharedMesh>();
    m->scene = rtcNewScene(device_);
    rtcSetSceneFlags(m->scene, RTC_SCENE_FLAG_ROBUST);
    rtcSetSceneBuildQuality(m->scene, RTC_BUILD_QUALITY_HIGH);
    for (size_t pi = 0; pi < mesh.primitives.size(); ++pi) {
      const Primitive& prim = mesh.primitives[pi];
      if (prim.indices.empty()) continue;
      GeometryInfo g;
      g.kind = SurfaceHit::Kind::Mesh;
      g.primitive = int(pi);
      g.positions.reserve(prim.positions.size() * 3 + 1);
      for (const glm::vec3& p : prim.positions) g.positions.insert(g.positions.end(), {p.x, p.y, p.z});
      g.indices = prim.indices;
      const unsigned id = addTriangles(m->scene, std::move(g));
      if (m->geometryOf.size() <= id) m->geometryOf.resize(id + 1, -1);
      m->geometryOf[id] = int(geometries_.size() - 1);
    }
    rtcCommitScene(m->scene);
    sharedMeshes_.push_back(std::move(m));
    return sharedMeshes_.back().get();
  }

  void addInstance(const SharedMesh& mesh, int sceneInstance, const glm::mat4& transform) {
    RTCGeometry geom = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_INSTANCE);
    rtcSetGeometryInstancedScene(geom, mesh.scene);
    rtcSetGeometryTimeStepCount(geom, 1);
    rtcSetGeometryTransform(geom, 0, RTC_FORMAT_FLOAT4X4_COLUMN_MAJOR, &transform[0][0]);
    rtcSetGeometryMask(geom, kOccluderMask);
    rtcCommitGeometry(geom);
    const unsigned id = rtcAttachGeometry(scene_, geom);
    rtcReleaseGeometry(geom);
    InstanceInfo info;
    info.instance = sceneInstance;
    info.mesh = &mesh;
    const glm::vec3 c0(transform[0]), c1(transform[1]), c2(transform[2]);
    info.normalMatrix = glm::mat3(glm::cross(c1, c2), glm::cross(c2, c0), glm::cross(c0, c1));
    if (instanceOf_.size() <= id) instanceOf_.resize(id + 1, -1);
    instanceOf_[id] = int(instances_.size());
    instances_.push_back(info);
  }

  unsigned addTriangles(RTCScene target, GeometryInfo g) {
    g.normals.resize(g.indices.size() / 3);
    for (size_t t = 0; t < g.normals.size(); ++t) {
      auto vtx = [&](uint32_t vi) { return glm::vec3(g.positions[vi * 3], g.positions[vi * 3 + 1], g.positions[vi * 3 + 2]); };
      const glm::vec3 a = vtx(g.indices[t * 3]), b = vtx(g.indices[t * 3 + 1]), c = vtx(g.indices[t * 3 + 2]);
      const glm::vec3 ng = glm::cross(b - a, c - a);  // counter-clockwise front, as glTF
      const float len = glm::length(ng);
      g.normals[t] = len > 0.0f ? ng / len : glm::vec3(0.0f);
    }
    g.positions.push_back(0.0f);  // Embree reads vertex buffers 16 bytes at a time
    RTCGeometry geom = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
    rtcSetSharedGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, g.positions.data(), 0,
                               3 * sizeof(float), (g.positions.size() - 1) / 3);
    rtcSetSharedGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, g.indices.data(), 0,
                               3 * sizeof(uint32_t), g.indices.size() / 3);
    return attach(target, geom, std::move(g));
  }

  void addSphere(GeometryInfo g, const glm::vec3& centre, float radius) {
    g.positions = {centre.x, centre.y, centre.z, radius};
    RTCGeometry geom = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_SPHERE_POINT);
    rtcSetSharedGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT4, g.positions.data(), 0,
                               4 * sizeof(float), 1);
    attach(scene_, geom, std::move(g));
  }

  // Attaches to `target` (the top-level scene or a shared mesh's sub-scene); returns the id there.
  unsigned attach(RTCScene target, RTCGeometry geom, GeometryInfo g) {
    rtcSetGeometryMask(geom, g.kind == SurfaceHit::Kind::ShapeLight ? kEmitterMask : kOccluderMask);
    geometries_.push_back(std::make_unique<GeometryInfo>(std::move(g)));  // stable buffer addresses
    rtcCommitGeometry(geom);
    unsigned id = rtcAttachGeometry(target, geom);
    rtcReleaseGeometry(geom);
    if (target == scene_) {
      if (ids_.size() <= id) ids_.resize(id + 1, -1);
      ids_[id] = int(geometries_.size() - 1);
    }
    return id;
  }

  // The rays of one point, in trace order: directions, the scalar weight of each (its SH
  // weights are Y_i(direction) × weight) and the stratum or cube texel it samples.
  struct PointRays {
    std::vector<float> x, y, z;  // unit directions, one array per component (packets are SoA)
    std::vector<float> weight;
    std::vector<uint32_t> cell;
    void clear() { resize(0); }
    void resize(size_t n) {
      x.resize(n);
      y.resize(n);
      z.resize(n);
      weight.resize(n);
      cell.resize(n);
    }
    void push(const glm::vec3& d, float w, uint32_t k) {
      x.push_back(d.x);
      y.push_back(d.y);
      z.push_back(d.z);
      weight.push_back(w);
      cell.push_back(k);
    }
    size_t size() const { return x.size(); }
    glm::vec3 dir(size_t i) const { return {x[i], y[i], z[i]}; }
  };

  // Trace order of the R × 3R hemisphere strata or the N × N texels of a cube face: 4 × 4
  // tiles, row-major inside a tile and from tile to tile. Neighbouring rays then point nearly
  // the same way, so each 16-ray packet stays coherent through Embree's BVH: 1.4× the rays/s
  // of one row-major stream on the gazebo (docs/bake.md "Capture", ray order and packets).
  static std::vector<uint32_t> tiledOrder(int rows, int cols) {
    std::vector<uint32_t> order;
    order.reserve(size_t(rows) * size_t(cols));
    constexpr int kTile = 4;
    for (int r0 = 0; r0 < rows; r0 += kTile)
      for (int c0 = 0; c0 < cols; c0 += kTile)
        for (int r = r0; r < std::min(rows, r0 + kTile); ++r)
          for (int c = c0; c < std::min(cols, c0 + kTile); ++c) order.push_back(uint32_t(r * cols + c));
    return order;
  }

  // Tables of the hemisphere sampler for one row count, kept in a worker's scratch: strata in
  // trace order and each column's centre angle.
  struct HemisphereTables {
    int rows = 0;
    std::vector<uint32_t> order;
    std::vector<uint32_t> rowOf, colOf;  // of each stratum of `order`
    std::vector<glm::vec2> column;       // cos, sin of each column's centre φ
    std::vector<float> columnAngle;      // atan2 of `column` (float), for fewer than 24 columns
  };
  // A worker's buffers for making one point's directions (reused from point to point).
  struct DirectionScratch {
    HemisphereTables tables;
    std::vector<float> xi, delta, cosC, sinC;  // per kept stratum
    std::vector<uint32_t> colK;                // per kept stratum: its column (fewer than 24 columns)
    std::vector<uint32_t> permCol, permRow;    // the point's column and row permutations
    std::vector<uint32_t> faceOrder;           // tiledOrder(n, n) of a cube face
    int faceOrderN = 0;
  };
  static const HemisphereTables& hemisphereTables(DirectionScratch& scratch, int rows) {
    HemisphereTables& t = scratch.tables;
    if (t.rows != rows) {
      const int cols = 3 * rows;
      t.rows = rows;
      t.order = tiledOrder(rows, cols);
      t.rowOf.resize(t.order.size());
      t.colOf.resize(t.order.size());
      for (size_t i = 0; i < t.order.size(); ++i) {
        t.rowOf[i] = t.order[i] / uint32_t(cols);
        t.colOf[i] = t.order[i] % uint32_t(cols);
      }
      t.column.resize(size_t(cols));
      constexpr double kPi = 3.14159265358979323846;
      for (int c = 0; c < cols; ++c) {
        const double centre = 2.0 * kPi * (c + 0.5) / cols;
        t.column[size_t(c)] = {float(std::cos(centre)), float(std::sin(centre))};
      }
      // The float centre angle that narrow columns add δ to (hemisphereDirections), once per
      // column instead of once per ray: the same call on the same floats, so the same bits.
      t.columnAngle.resize(size_t(cols));
      for (int c = 0; c < cols; ++c) t.columnAngle[size_t(c)] = std::atan2(t.column[size_t(c)].y, t.column[size_t(c)].x);
    }
    return t;
  }

  // The directions and weights of n strata from their jitter (ξ of cosθ's CDF, δ of φ about
  // the column centre with the centre's cos/sin), in the frame (t1, t2, nrm). A separate
  // function so that the restrict-qualified arrays let the compiler vectorise it.
  static void hemisphereKernel(size_t n, const float* __restrict xi, const float* __restrict dl,
                               const float* __restrict cc, const float* __restrict sc, const glm::vec3 nrm,
                               const glm::vec3 t1, const glm::vec3 t2, const float ws, float* __restrict ox,
                               float* __restrict oy, float* __restrict oz, float* __restrict ow) {
    for (size_t i = 0; i < n; ++i) {
      // Marginal of cosθ: density 1/2 + u on [0, 1], CDF (u + u²)/2, inverted without
      // cancellation near the horizon: u = (√(1 + 8ξ) − 1)/2 = 4ξ / (√(1 + 8ξ) + 1).
      const float u = 4.0f * xi[i] / (std::sqrt(1.0f + 8.0f * xi[i]) + 1.0f);
      const float sinT = std::sqrt(std::max(0.0f, (1.0f - u) * (1.0f + u)));
      const float delta = dl[i], d2 = delta * delta;
      const float cd = 1.0f - d2 * (0.5f - d2 * (1.0f / 24.0f));
      const float sd = delta * (1.0f - d2 * (1.0f / 6.0f - d2 * (1.0f / 120.0f)));
      const float cosPhi = cc[i] * cd - sc[i] * sd, sinPhi = sc[i] * cd + cc[i] * sd;
      const float e1 = sinT * cosPhi, e2 = sinT * sinPhi;
      ox[i] = u * nrm.x + e1 * t1.x + e2 * t2.x;
      oy[i] = u * nrm.y + e1 * t1.y + e2 * t2.y;
      oz[i] = u * nrm.z + e1 * t1.z + e2 * t2.z;
      ow[i] = ws / (0.25f + 0.5f * u);  // 1 / (M·p(ω))
    }
  }

  // Appends the hemisphere sampler's rays of the strata k (row-major index in rows × 3·rows)
  // for which keep(k) holds, in trace order; a stratum's ray does not depend on which
  // others are kept. Directions in float (what the ray takes), each weight from the same
  // float cosθ, so an open uniform sky still gives every ray exactly its share.
  template <class Keep>
  static void hemisphereDirections(const CapturePoint& p, uint64_t pointHash, int rows, const Keep& keep,
                                   DirectionScratch& scratch, PointRays& out) {
    const int cols = 3 * rows;
    const double weightScale = 3.14159265358979323846 / (double(rows) * double(cols));  // π / M
    const HemisphereTables& tables = hemisphereTables(scratch, rows);
    // Orthonormal basis about the normal (Duff et al. 2017).
    const glm::vec3 nrm = glm::normalize(p.normal);
    const float sign = std::copysign(1.0f, nrm.z);
    const float a = -1.0f / (sign + nrm.z);
    const float b = nrm.x * nrm.y * a;
    const glm::vec3 t1(1.0f + sign * nrm.x * nrm.x * a, sign * b, -sign * nrm.x);
    const glm::vec3 t2(b, sign + nrm.y * nrm.y * a, -nrm.y);
    const float invRows = 1.0f / float(rows);
    const float columnWidth = 6.28318530717958648f / float(cols);
    const size_t first = out.size();
    out.resize(first + tables.order.size());
    // First the seeded place of every kept stratum's sample (scalar: a 64-bit hash each), then
    // the directions from it in a loop the compiler vectorises.
    std::vector<float> &xiT = scratch.xi, &deltaT = scratch.delta, &cosC = scratch.cosC, &sinC = scratch.sinC;
    xiT.resize(tables.order.size());
    deltaT.resize(xiT.size());
    cosC.resize(xiT.size());
    sinC.resize(xiT.size());
    if (cols < 24) scratch.colK.resize(xiT.size());
    // Correlated multi-jittered placement (Kensler 2013): one sample per stratum, and inside
    // its stratum the sample's offset along cosθ's CDF is slot permCol[c] of `cols` slots and
    // its offset along φ slot permRow[r] of `rows`, the two permutations shared by the whole
    // pattern and drawn per point. Every column's samples then cover distinct sub-slots of φ
    // (and every row's of cosθ): an occluder edge along φ = const (a vertical post seen from
    // the floor) or along θ = const is met at evenly spread offsets instead of independent
    // ones. Each sample stays uniform in its stratum, so the estimator stays unbiased.
    std::vector<uint32_t> &permCol = scratch.permCol, &permRow = scratch.permRow;
    {
      permCol.resize(size_t(cols));
      permRow.resize(size_t(rows));
      for (int c = 0; c < cols; ++c) permCol[size_t(c)] = uint32_t(c);
      for (int r = 0; r < rows; ++r) permRow[size_t(r)] = uint32_t(r);
      uint64_t state = splitmix64(pointHash ^ 0xC0441A7ED0000000ull);
      for (int c = cols - 1; c > 0; --c) {
        state = splitmix64(state);
        std::swap(permCol[size_t(c)], permCol[size_t(state % uint64_t(c + 1))]);
      }
      for (int r = rows - 1; r > 0; --r) {
        state = splitmix64(state);
        std::swap(permRow[size_t(r)], permRow[size_t(state % uint64_t(r + 1))]);
      }
    }
    const float invCols = 1.0f / float(cols);
    size_t n = 0;
    for (size_t o = 0; o < tables.order.size(); ++o) {
      const uint32_t k = tables.order[o];
      if (!keep(size_t(k))) continue;
      const int r = int(tables.rowOf[o]), c = int(tables.colOf[o]);
      const uint64_t h = splitmix64(pointHash ^ uint64_t(k));
      const float jx = (float(permCol[size_t(c)]) + float(h & 0xFFFFFF) * (1.0f / 16777216.0f)) * invCols;
      const float jy = (float(permRow[size_t(r)]) + float((h >> 24) & 0xFFFFFF) * (1.0f / 16777216.0f)) * invRows;
      xiT[n] = (float(r) + jx) * invRows;
      deltaT[n] = columnWidth * (jy - 0.5f);
      cosC[n] = tables.column[size_t(c)].x;
      sinC[n] = tables.column[size_t(c)].y;
      if (cols < 24) scratch.colK[n] = uint32_t(c);
      out.cell[first + n] = k;
      ++n;
    }
    // φ = centre of the column + δ, |δ| ≤ π/cols: cos/sin of δ by Taylor series (error
    // < 1e-8 for cols ≥ 24), not two libm calls per ray; narrower columns add δ exactly.
    if (cols < 24) {
      for (size_t i = 0; i < n; ++i) {
        const float phi = tables.columnAngle[scratch.colK[i]] + deltaT[i];
        cosC[i] = std::cos(phi);
        sinC[i] = std::sin(phi);
        deltaT[i] = 0.0f;
      }
    }
    hemisphereKernel(n, xiT.data(), deltaT.data(), cosC.data(), sinC.data(), nrm, t1, t2, float(weightScale),
                     out.x.data() + first, out.y.data() + first, out.z.data() + first, out.weight.data() + first);
    out.resize(first + n);
  }

  // The directions of one point and each one's weight, in trace order.
  static void pointDirections(const CapturePoint& p, uint64_t key, const CubeLayout& layout,
                              const CaptureOptions& options, DirectionScratch& scratch, PointRays& out) {
    const uint64_t pointHash = splitmix64((uint64_t(options.seed) << 32) ^ key);
    if (options.sampler == CaptureSampler::Hemisphere && !p.fullSphere) {
      hemisphereDirections(p, pointHash, hemisphereRows(options), [](size_t) { return true; }, scratch, out);
      return;
    }
    const int n = layout.n;
    const double h = 2.0 / n;
    std::vector<uint32_t>& faceOrder = scratch.faceOrder;
    int& faceOrderN = scratch.faceOrderN;
    if (faceOrderN != n) {
      faceOrder = tiledOrder(n, n);
      faceOrderN = n;
    }
    // A turned cube (CubeFrame Normal/Twisted): directions from the cube's frame to the world's;
    // a texel is above the surface where its direction's z in the cube's frame is.
    const bool turned = options.cubeFrame != CubeFrame::World && !p.fullSphere;
    const glm::mat3 frame = turned ? cubeFrameMatrix(options.cubeFrame, p.normal, options.seed, key) : glm::mat3(1.0f);
    for (int face = 0; face < 6; ++face) {
      if (turned && face == 5) continue;  // −Z: wholly below the surface
      for (const uint32_t t : faceOrder) {
        const int j = int(t) / n, i = int(t) % n;
        const size_t k = layout.index(face, i, j);
        glm::vec3 dir = layout.centres[k];
        double w = layout.solidAngles[k];
        if (options.jitter) {
          // Uniform in the texel's face coordinates, weighted by dω/(ds dt): an unbiased
          // estimate of the texel's share of the projection.
          glm::dvec2 r = hashToUnit2(splitmix64(pointHash ^ k));
          double s = -1.0 + (i + r.x) * h, tt = -1.0 + (j + r.y) * h;
          dir = glm::vec3(cubeDirection(face, s, tt));
          w = h * h / std::pow(1.0 + s * s + tt * tt, 1.5);
        }
        if (turned) {
          if (!(dir.z > 0.0f)) continue;  // below the surface: no light
          dir = frame * dir;
        } else if (!p.fullSphere && glm::dot(dir, p.normal) <= 0.0f) {
          continue;  // below the surface: no light
        }
        out.push(dir, float(w), uint32_t(k));
      }
    }
  }

  static int hemisphereRows(const CaptureOptions& options) {
    if (options.hemisphereSamples <= 0) return std::max(1, options.cubeResolution);
    return std::max(1, int(std::lround(std::sqrt(double(options.hemisphereSamples) / 3.0))));
  }

  // The L1 SH sum of one point's rays, in double, split over 16 lanes: the rays are added 16
  // at a time in trace order, the j-th of each group to lane j, and the lanes are summed in
  // order at the end. The lanes' running sums are independent, so a group is added in one
  // vectorised loop. Every path (full trace, occlusion rays, the adaptive estimator) feeds
  // its rays this way in trace order, so they agree bit for bit.
  struct LaneAccumulator {
    static constexpr size_t kLanes = 16;
    alignas(64) double v[12][kLanes] = {};  // coefficient c (Y0, Y1·y, Y1·z, Y1·x) × 3 + channel
    // One group: directions, weights and radiance (0 where a ray carries none) of kLanes rays.
    void add(const float* x, const float* y, const float* z, const float* w, const float* lr, const float* lg,
             const float* lb) {
      addLanes(v, x, y, z, w, lr, lg, lb);
    }
    math::Sh1Rgb sum() const {
      math::Sh1Rgb out;
      for (int c = 0; c < 4; ++c)
        for (int ch = 0; ch < 3; ++ch) {
          double t = 0.0;
          for (size_t l = 0; l < kLanes; ++l) t += v[c * 3 + ch][l];
          out.c[size_t(c)][ch] = float(t);
        }
      return out;
    }
  };
  static void addLanes(double (*__restrict v)[LaneAccumulator::kLanes], const float* __restrict x,
                       const float* __restrict y, const float* __restrict z, const float* __restrict w,
                       const float* __restrict lr, const float* __restrict lg, const float* __restrict lb) {
    for (size_t l = 0; l < LaneAccumulator::kLanes; ++l) {
      const double sr = double(w[l]) * double(lr[l]), sg = double(w[l]) * double(lg[l]), sb = double(w[l]) * double(lb[l]);
      const double y1 = math::kShY1 * double(y[l]), z1 = math::kShY1 * double(z[l]), x1 = math::kShY1 * double(x[l]);
      v[0][l] += math::kShY0 * sr;
      v[1][l] += math::kShY0 * sg;
      v[2][l] += math::kShY0 * sb;
      v[3][l] += y1 * sr;
      v[4][l] += y1 * sg;
      v[5][l] += y1 * sb;
      v[6][l] += z1 * sr;
      v[7][l] += z1 * sg;
      v[8][l] += z1 * sb;
      v[9][l] += x1 * sr;
      v[10][l] += x1 * sg;
      v[11][l] += x1 * sb;
    }
  }

  // One traced group of ≤ 16 rays: their directions (padded), weights and radiance, zero in
  // the lanes past `count` and wherever a ray carries no light (a blocked occlusion ray).
  struct RayGroup {
    size_t base = 0, count = 0;  // rays [base, base + count) of the point's PointRays
    alignas(64) float x[16], y[16], z[16], w[16], lr[16], lg[16], lb[16];
  };

  // Traces rays [begin, end) of `rays` from `origin` in packets of 16 (the widest Embree
  // packet; narrower ISAs split it) and hands each packet's results to onGroup in order.
  template <class OnGroup>
  void traceRays(const glm::vec3& origin, const PointRays& rays, size_t begin, size_t end, const RadianceFn& radiance,
                 const CaptureOptions& options, uint64_t& backCount, const OnGroup& onGroup) const {
    constexpr size_t kPacket = 16;
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    // A point's rays leave one origin in neighbouring directions: coherent, but for occlusion
    // rays through instances. There Embree 3.13's coherent packet traversal can fail to return
    // once every ray of the packet is blocked (the courtyard's instanced boxes: minutes on one
    // packet; tests/samples/courtyard_capture_test.cpp), so those packets go incoherent.
    // A sparse point's packets (EmbreeSceneOptions::incoherentBelowRays) go incoherent too.
    const bool sparse = end - begin < incoherentBelowRays_;
    context.flags = (options.occlusionOnly && !instances_.empty()) || sparse ? RTC_INTERSECT_CONTEXT_FLAG_INCOHERENT
                                                                             : RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    alignas(64) int valid[kPacket];
    const SurfaceHit miss;
    RayGroup g;
    for (size_t base = begin; base < end; base += kPacket) {
      const size_t count = std::min(kPacket, end - base);
      g.base = base;
      g.count = count;
      for (size_t l = 0; l < kPacket; ++l) {
        g.w[l] = l < count ? rays.weight[base + l] : 0.0f;
        g.lr[l] = g.lg[l] = g.lb[l] = 0.0f;
      }
      auto setRadiance = [&](size_t l, const glm::vec3& L) {
        g.lr[l] = L.x;
        g.lg[l] = L.y;
        g.lb[l] = L.z;
      };
      if (options.occlusionOnly) {
        alignas(64) RTCRay16 packet;
        fillPacket(packet, valid, origin, rays, base, count, kOccluderMask);
        rtcOccluded16(valid, scene_, &context, &packet);
        for (size_t l = 0; l < count; ++l)
          if (!(packet.tfar[l] < 0.0f)) setRadiance(l, radiance(miss, rays.dir(base + l)));  // blocked: no light
        std::memcpy(g.x, packet.dir_x, sizeof g.x);
        std::memcpy(g.y, packet.dir_y, sizeof g.y);
        std::memcpy(g.z, packet.dir_z, sizeof g.z);
      } else {
        alignas(64) RTCRayHit16 packet;
        fillPacket(packet.ray, valid, origin, rays, base, count, 0xFFFFFFFFu);
        for (size_t l = 0; l < kPacket; ++l) {
          packet.hit.geomID[l] = RTC_INVALID_GEOMETRY_ID;
          packet.hit.instID[0][l] = RTC_INVALID_GEOMETRY_ID;
        }
        rtcIntersect16(valid, scene_, &context, &packet);
        for (size_t l = 0; l < count; ++l) {
          const glm::vec3 d = rays.dir(base + l);
          const SurfaceHit hit = describeHit(packet.hit.geomID[l], packet.hit.instID[0][l], packet.hit.primID[l],
                                             packet.hit.u[l], packet.hit.v[l], packet.ray.tfar[l], origin, d);
          if (hit.backFace) ++backCount;
          setRadiance(l, radiance(hit, d));
        }
        std::memcpy(g.x, packet.ray.dir_x, sizeof g.x);
        std::memcpy(g.y, packet.ray.dir_y, sizeof g.y);
        std::memcpy(g.z, packet.ray.dir_z, sizeof g.z);
      }
      onGroup(g);
    }
  }

  static void fillPacket(RTCRay16& packet, int* valid, const glm::vec3& origin, const PointRays& rays, size_t base,
                         size_t count, unsigned mask) {
    for (size_t l = 0; l < 16; ++l) {
      valid[l] = l < count ? -1 : 0;
      packet.org_x[l] = origin.x;
      packet.org_y[l] = origin.y;
      packet.org_z[l] = origin.z;
      packet.tnear[l] = 0.0f;
      packet.tfar[l] = std::numeric_limits<float>::infinity();
      packet.mask[l] = mask;
      packet.flags[l] = 0;
      packet.time[l] = 0.0f;
      packet.id[l] = unsigned(l);
    }
    if (count == 16) {  // the SoA arrays are the packet's layout already
      std::memcpy(packet.dir_x, &rays.x[base], sizeof(packet.dir_x));
      std::memcpy(packet.dir_y, &rays.y[base], sizeof(packet.dir_y));
      std::memcpy(packet.dir_z, &rays.z[base], sizeof(packet.dir_z));
      return;
    }
    for (size_t l = 0; l < 16; ++l) {
      const bool on = l < count;
      packet.dir_x[l] = on ? rays.x[base + l] : 0.0f;
      packet.dir_y[l] = on ? rays.y[base + l] : 0.0f;
      packet.dir_z[l] = on ? rays.z[base + l] : 1.0f;
    }
  }

  // Every ray's radiance equal to the others' within tolerance × the batch's largest channel.
  static bool unanimous(const std::vector<glm::vec3>& L, double tolerance) {
    if (L.empty()) return true;
    glm::dvec3 lo(L[0]), hi(L[0]);
    for (const glm::vec3& v : L) {
      lo = glm::min(lo, glm::dvec3(v));
      hi = glm::max(hi, glm::dvec3(v));
    }
    const double scale = std::max({std::abs(lo.x), std::abs(lo.y), std::abs(lo.z), std::abs(hi.x), std::abs(hi.y), std::abs(hi.z)});
    const glm::dvec3 spread = hi - lo;
    return std::max({spread.x, spread.y, spread.z}) <= tolerance * scale;
  }

  // A worker's buffers for capturing one point after another (parallelForScratch hands each
  // worker its own, so no two points being captured at once share one).
  struct CaptureScratch {
    DirectionScratch directions;
    LaneAccumulator acc;
    PointRays rays;
    std::vector<uint8_t> first, blockCount;  // adaptive: per stratum: in the first batch; its block's strata
    std::vector<glm::vec3> L;                // adaptive: per ray of `rays`, the radiance it carries
    std::vector<uint32_t> rayOf;             // adaptive: stratum -> index in rays
  };

  void capturePoint(const CapturePoint& p, size_t pointIndex, const CubeLayout& layout, const RadianceFn& radiance,
                    const CaptureOptions& options, CaptureScratch& scratch, math::Sh1Rgb& out, uint64_t& rayCount,
                    uint64_t& backCount, uint8_t& stoppedEarly) const {
    const glm::vec3 origin = p.position + p.normal * options.normalOffset;
    const uint64_t key = p.sampleKey == CapturePoint::kIndexKey ? uint64_t(pointIndex) : p.sampleKey;
    LaneAccumulator& acc = scratch.acc;
    acc = LaneAccumulator{};
    PointRays& rays = scratch.rays;
    rays.clear();
    if (options.adaptiveRays && options.sampler == CaptureSampler::Hemisphere && !p.fullSphere) {
      // First batch: one stratum of every 2×2 block (fewer at odd edges), picked by a hash
      // of the point and the block; its ray stands for the block's nb strata.
      const uint64_t pointHash = splitmix64((uint64_t(options.seed) << 32) ^ key);
      const int rows = hemisphereRows(options), cols = 3 * rows;
      std::vector<uint8_t> &first = scratch.first, &blockCount = scratch.blockCount;
      first.assign(size_t(rows) * size_t(cols), 0);
      blockCount.assign(first.size(), 1);
      for (int br = 0; br < rows; br += 2)
        for (int bc = 0; bc < cols; bc += 2) {
          const int h = std::min(2, rows - br), w = std::min(2, cols - bc);
          const uint64_t block = uint64_t(br / 2) * uint64_t((cols + 1) / 2) + uint64_t(bc / 2);
          const int pick = int(splitmix64(pointHash ^ (0xADA7000000000000ull + block)) % uint64_t(h * w));
          const size_t k = size_t(br + pick / w) * size_t(cols) + size_t(bc + pick % w);
          first[k] = 1;
          blockCount[k] = uint8_t(h * w);
        }
      std::vector<glm::vec3>& L = scratch.L;
      L.clear();
      auto keep = [&](const RayGroup& g) {
        for (size_t l = 0; l < g.count; ++l) L.push_back({g.lr[l], g.lg[l], g.lb[l]});
      };
      hemisphereDirections(p, pointHash, rows, [&](size_t k) { return first[k] != 0; }, scratch.directions, rays);
      const size_t batch = rays.size();
      traceRays(origin, rays, 0, batch, radiance, options, backCount, keep);
      rayCount += batch;
      // Feeds rays idx[0..n) (indices into `rays`) to the accumulator in groups of 16, each
      // weight times scale(ray).
      auto feed = [&](const auto& index, size_t n, const auto& scale) {
        RayGroup g;
        for (size_t base = 0; base < n; base += 16) {
          for (size_t l = 0; l < 16; ++l) {
            const bool on = base + l < n;
            const size_t r = on ? size_t(index(base + l)) : 0;
            g.x[l] = on ? rays.x[r] : 0.0f;
            g.y[l] = on ? rays.y[r] : 0.0f;
            g.z[l] = on ? rays.z[r] : 0.0f;
            g.w[l] = on ? scale(r) * rays.weight[r] : 0.0f;
            g.lr[l] = on ? L[r].x : 0.0f;
            g.lg[l] = on ? L[r].y : 0.0f;
            g.lb[l] = on ? L[r].z : 0.0f;
          }
          acc.add(g.x, g.y, g.z, g.w, g.lr, g.lg, g.lb);
        }
      };
      if (unanimous(L, double(std::max(0.0f, options.adaptiveTolerance)))) {
        // nb is 1, 2 or 4: the scaled weights are exact.
        feed([](size_t i) { return i; }, batch, [&](size_t r) { return float(blockCount[rays.cell[r]]); });
        stoppedEarly = 1;
        out = acc.sum();
        return;
      }
      // The rest, then the full estimator over every stratum in trace order (as without the option).
      hemisphereDirections(p, pointHash, rows, [&](size_t k) { return first[k] == 0; }, scratch.directions, rays);
      traceRays(origin, rays, batch, rays.size(), radiance, options, backCount, keep);
      rayCount += rays.size() - batch;
      std::vector<uint32_t>& rayOf = scratch.rayOf;
      rayOf.assign(first.size(), 0);
      for (size_t r = 0; r < rays.size(); ++r) rayOf[rays.cell[r]] = uint32_t(r);
      const std::vector<uint32_t>& order = hemisphereTables(scratch.directions, rows).order;
      feed([&](size_t i) { return rayOf[order[i]]; }, order.size(), [](size_t) { return 1.0f; });
      out = acc.sum();
      return;
    }
    pointDirections(p, key, layout, options, scratch.directions, rays);
    rayCount += rays.size();
    traceRays(origin, rays, 0, rays.size(), radiance, options, backCount,
              [&](const RayGroup& g) { acc.add(g.x, g.y, g.z, g.w, g.lr, g.lg, g.lb); });
    out = acc.sum();
  }

  SurfaceHit describeHit(unsigned geomID, unsigned instID, unsigned primID, float u, float v, float tfar,
                         const glm::vec3& origin, const glm::vec3& dir) const {
    SurfaceHit hit;
    if (geomID == RTC_INVALID_GEOMETRY_ID) return hit;
    if (instID != RTC_INVALID_GEOMETRY_ID) {
      // A shared mesh: geomID is the primitive's id in the sub-scene, instID the instance's.
      const InstanceInfo& inst = instances_[size_t(instanceOf_[instID])];
      const GeometryInfo& g = *geometries_[size_t(inst.mesh->geometryOf[geomID])];
      hit.kind = SurfaceHit::Kind::Mesh;
      hit.instance = inst.instance;
      hit.primitive = g.primitive;
      hit.triangle = primID;
      hit.barycentric = {u, v};
      hit.distance = tfar;
      hit.position = origin + dir * tfar;
      const glm::vec3 n = inst.normalMatrix * g.normals[primID];
      const float len = glm::length(n);
      hit.geometricNormal = len > 0.0f ? n / len : glm::vec3(0.0f);
      hit.backFace = glm::dot(hit.geometricNormal, dir) > 0.0f;
      return hit;
    }
    const GeometryInfo& g = *geometries_[size_t(ids_[geomID])];
    hit.kind = g.kind;
    hit.instance = g.instance;
    hit.primitive = g.primitive;
    hit.shapeLight = g.shapeLight;
    hit.triangle = primID;
    hit.barycentric = {u, v};
    hit.distance = tfar;
    hit.position = origin + dir * tfar;
    if (g.kind == SurfaceHit::Kind::ShapeLight && g.indices.empty()) {
      hit.geometricNormal = glm::normalize(hit.position - glm::vec3(g.positions[0], g.positions[1], g.positions[2]));
    } else {
      hit.geometricNormal = g.normals[primID];
    }
    hit.backFace = glm::dot(hit.geometricNormal, dir) > 0.0f;
    return hit;
  }

  RTCDevice device_ = nullptr;
  RTCScene scene_ = nullptr;
  size_t incoherentBelowRays_ = 0;  // EmbreeSceneOptions::incoherentBelowRays
  std::vector<std::unique_ptr<GeometryInfo>> geometries_;
  std::vector<int> ids_;  // top-level Embree geometry id -> geometries_ index (-1: an instance)
  std::vector<std::unique_ptr<SharedMesh>> sharedMeshes_;
  std::vector<InstanceInfo> instances_;
  std::vector<int> instanceOf_;  // top-level Embree geometry id -> instances_ index (-1: not an instance)
};

}  // namespace

Result<std::unique_ptr<RadianceCapture>> makeEmbreeCapture(const Scene& scene, const EmbreeSceneOptions& options) {
  auto capture = std::make_unique<EmbreeCapture>();
  Status s = capture->build(scene, options);
  if (!s) return s.error();
  return std::unique_ptr<RadianceCapture>(std::move(capture));
}

}  // namespace glim::cook
