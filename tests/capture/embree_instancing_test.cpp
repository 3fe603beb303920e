// Embree instancing (EmbreeSceneOptions::instancing): a mesh placed by several instances is
// traced as one object-space sub-scene under each instance's transform. Every ray must hit
// what it hits in the flattened scene (every instance's triangles copied into world space),
// described the same way: scene instance, primitive, triangle, side, normal, distance.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "cooker/capture/embree_capture.h"

namespace {

using namespace glim::cook;

// Turns every triangle of a convex closed primitive to face away from its centroid.
void faceOutward(Primitive& p) {
  glm::vec3 c(0.0f);
  for (const glm::vec3& v : p.positions) c += v;
  c /= float(p.positions.size());
  for (size_t t = 0; t < p.indices.size(); t += 3) {
    const glm::vec3 a = p.positions[p.indices[t]], b = p.positions[p.indices[t + 1]], d = p.positions[p.indices[t + 2]];
    if (glm::dot(glm::cross(b - a, d - a), (a + b + d) / 3.0f - c) < 0.0f) std::swap(p.indices[t + 1], p.indices[t + 2]);
  }
}

// An irregular mesh of two closed primitives: a skewed prism and a tetrahedron above it.
Mesh makeProp() {
  Mesh m;
  Primitive body;
  body.positions = {{-0.5f, 0.0f, -0.3f}, {0.6f, 0.0f, -0.4f}, {0.1f, 0.0f, 0.5f},
                    {-0.4f, 0.9f, -0.2f}, {0.5f, 1.1f, -0.3f}, {0.0f, 1.0f, 0.4f}};
  body.indices = {0, 1, 2, 3, 4, 5, 0, 1, 4, 0, 4, 3, 1, 2, 5, 1, 5, 4, 2, 0, 3, 2, 3, 5};
  faceOutward(body);
  Primitive cap;
  cap.positions = {{-0.3f, 1.3f, -0.1f}, {0.4f, 1.35f, -0.2f}, {0.0f, 1.3f, 0.3f}, {0.05f, 1.8f, 0.0f}};
  cap.indices = {0, 1, 2, 0, 1, 3, 1, 2, 3, 2, 0, 3};
  faceOutward(cap);
  m.primitives = {body, cap};
  return m;
}

Scene propScene() {
  Scene s;
  Mesh ground;
  Primitive g;
  g.positions = {{-6, 0, -6}, {6, 0, -6}, {6, 0, 6}, {-6, 0, 6}};
  g.indices = {0, 2, 1, 0, 3, 2};
  ground.primitives.push_back(g);
  s.meshes.push_back(ground);
  s.meshes.push_back(makeProp());
  Instance gi;
  gi.mesh = 0;
  s.instances.push_back(gi);
  // The prop four times, clear of the ground (no coplanar contact, where the nearer of two
  // surfaces at the same distance is a tie): moved, turned about a tilted axis, stretched, and mirrored. Mirroring
  // reverses the world-space winding; the side a ray sees is the flattened scene's (which takes
  // the front from the world-space winding) under instancing too.
  const glm::mat4 placements[] = {
      glm::translate(glm::mat4(1.0f), glm::vec3(1.3f, 0.05f, 0.7f)),
      glm::rotate(glm::translate(glm::mat4(1.0f), glm::vec3(-1.9f, 0.2f, 1.1f)), 0.7f, glm::normalize(glm::vec3(0.2f, 1.0f, 0.3f))),
      glm::scale(glm::translate(glm::mat4(1.0f), glm::vec3(0.4f, 0.05f, -2.2f)), glm::vec3(1.7f, 0.6f, 1.2f)),
      glm::scale(glm::translate(glm::mat4(1.0f), glm::vec3(-1.2f, 0.05f, -1.4f)), glm::vec3(-1.0f, 1.0f, 1.0f)),
  };
  for (const glm::mat4& m : placements) {
    Instance inst;
    inst.mesh = 1;
    inst.transform = m;
    s.instances.push_back(inst);
  }
  return s;
}

struct Hit {
  SurfaceHit h;
  glm::vec3 direction;
};

// Every ray's hit in trace order (one thread: the radiance function is called in order).
std::vector<Hit> traceAll(const Scene& s, bool instancing, const std::vector<CapturePoint>& points) {
  EmbreeSceneOptions eo;
  eo.instancing = instancing;
  auto capture = makeEmbreeCapture(s, eo);
  EXPECT_TRUE(capture.ok()) << capture.message();
  std::vector<Hit> hits;
  RadianceFn record = [&hits](const SurfaceHit& h, const glm::vec3& d) {
    hits.push_back({h, d});
    return glm::vec3(0.0f);
  };
  CaptureOptions co;
  co.cubeResolution = 12;
  co.jitter = true;  // directions at seeded spots: no ray aims exactly along an edge
  co.threads = 1;
  (*capture)->capture(points, record, co);
  return hits;
}

// Points on a grid over the ground, outside every prop's bounding box.
std::vector<CapturePoint> probePoints(const Scene& s) {
  std::vector<Bounds> props;
  for (const Instance& inst : s.instances) {
    if (inst.mesh != 1) continue;
    Bounds b;
    for (const Primitive& p : s.meshes[1].primitives)
      for (const glm::vec3& v : p.positions) b.extend(glm::vec3(inst.transform * glm::vec4(v, 1.0f)));
    props.push_back(b);
  }
  std::vector<CapturePoint> pts;
  for (int z = -6; z <= 6; ++z)
    for (int x = -6; x <= 6; ++x) {
      CapturePoint p;
      p.position = {0.4f * float(x) + 0.013f * float(z), 0.35f + 0.1f * float((x + z) & 3), 0.4f * float(z)};
      p.fullSphere = true;
      bool inside = false;
      for (const Bounds& b : props)
        inside |= glm::all(glm::greaterThan(p.position, b.min - 0.05f)) && glm::all(glm::lessThan(p.position, b.max + 0.05f));
      if (!inside) pts.push_back(p);
    }
  return pts;
}

TEST(EmbreeInstancing, EveryRayHitsWhatItHitsInTheFlattenedScene) {
  const Scene s = propScene();
  const std::vector<CapturePoint> pts = probePoints(s);
  const std::vector<Hit> inst = traceAll(s, true, pts), flat = traceAll(s, false, pts);
  ASSERT_EQ(inst.size(), flat.size());
  size_t props = 0, mirrored = 0, backFaces = 0;
  double worstPosition = 0.0, worstNormal = 0.0;
  for (size_t r = 0; r < inst.size(); ++r) {
    const SurfaceHit &a = inst[r].h, &b = flat[r].h;
    ASSERT_EQ(int(a.kind), int(b.kind)) << "ray " << r;
    if (a.kind == SurfaceHit::Kind::Miss) continue;
    ASSERT_EQ(a.instance, b.instance) << "ray " << r;
    ASSERT_EQ(a.primitive, b.primitive) << "ray " << r;
    ASSERT_EQ(a.triangle, b.triangle) << "ray " << r;
    ASSERT_EQ(a.backFace, b.backFace) << "ray " << r;
    props += a.instance > 0;
    mirrored += a.instance == 4;
    if (a.instance != 4) backFaces += a.backFace;
    // The instanced ray is taken into object space in float: its hit moves by float rounding
    // of the scene's coordinates (measured: at most 12 ulp of ~6 m, 5e-7 m each; grazing hits
    // stretch the distance's rounding), its barycentrics alike.
    worstPosition = std::max(worstPosition, double(glm::length(a.position - b.position)));
    worstNormal = std::max(worstNormal, double(glm::length(a.geometricNormal - b.geometricNormal)));
    EXPECT_NEAR(a.barycentric.x, b.barycentric.x, 1e-4f) << "ray " << r;
    EXPECT_NEAR(a.barycentric.y, b.barycentric.y, 1e-4f) << "ray " << r;
  }
  EXPECT_GT(props, inst.size() / 20) << "the props are in view";
  EXPECT_GT(mirrored, 100u) << "the mirrored prop is in view";
  EXPECT_EQ(backFaces, 0u) << "every point is outside every closed prop (the mirrored one aside)";
  EXPECT_LT(worstPosition, 2e-5);
  EXPECT_LT(worstNormal, 2e-6);
}

TEST(EmbreeInstancing, ShadowRaysAreBlockedAsInTheFlattenedScene) {
  const Scene s = propScene();
  EmbreeSceneOptions on, off;
  off.instancing = false;
  auto a = makeEmbreeCapture(s, on), b = makeEmbreeCapture(s, off);
  ASSERT_TRUE(a.ok() && b.ok());
  std::vector<ShadowRay> rays;
  for (int i = 0; i < 4000; ++i) {
    const float t = float(i) * 0.61803398875f;
    ShadowRay r;
    r.origin = {4.5f * std::sin(t * 3.1f), 0.05f + 0.4f * std::fmod(t, 1.0f), 4.5f * std::cos(t * 2.3f)};
    const glm::vec3 target(0.8f * std::sin(t * 7.0f), 0.8f + 0.6f * std::sin(t), 0.8f * std::cos(t * 5.0f));
    r.direction = glm::normalize(target - r.origin);
    r.maxDistance = 20.0f;
    rays.push_back(r);
  }
  const std::vector<uint8_t> x = (*a)->occluded(rays, 1), y = (*b)->occluded(rays, 1);
  EXPECT_EQ(x, y);
  EXPECT_GT(std::count(x.begin(), x.end(), uint8_t(1)), 400);
  EXPECT_GT(std::count(x.begin(), x.end(), uint8_t(0)), 400);
}

TEST(EmbreeInstancing, AMeshUsedOnceStaysInWorldSpaceBitForBit) {
  // Only the prop repeats; with one placement of it nothing is instanced, so the capture is the
  // flattened one bit for bit (the path every scene without repeated meshes takes).
  Scene s = propScene();
  s.instances.resize(2);
  const std::vector<CapturePoint> pts = probePoints(s);
  const std::vector<Hit> inst = traceAll(s, true, pts), flat = traceAll(s, false, pts);
  ASSERT_EQ(inst.size(), flat.size());
  for (size_t r = 0; r < inst.size(); ++r) {
    ASSERT_EQ(inst[r].h.distance, flat[r].h.distance) << "ray " << r;
    ASSERT_EQ(inst[r].h.geometricNormal, flat[r].h.geometricNormal) << "ray " << r;
  }
}

}  // namespace
