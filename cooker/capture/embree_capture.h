// The CPU capture backend: one ray per cube texel through Embree, parallel over
// points, bit-identical whatever the thread count (each point's sum is its own,
// accumulated in double in a fixed order; jitter is seeded per point and texel).
#pragma once

#include <memory>

#include "cooker/capture/radiance_capture.h"
#include "cooker/import/scene.h"
#include "platform/result.h"

namespace glim::cook {

struct EmbreeSceneOptions {
  bool includeDynamic = false;      // dynamic objects are normally invisible to the bake
  bool includeShapeLights = true;   // sphere/box static lights as emissive shapes
  // A mesh placed by several included instances becomes one Embree sub-scene (object space)
  // that each of them references through its transform (RTC_GEOMETRY_TYPE_INSTANCE): its
  // triangles and BVH are stored once (docs/bake.md "Scaling"). Only meshes of at least
  // instancingMinTriangles triangles, or whose copies would add up to instancingMinCopies
  // triangles: a small mesh costs more in the two-level traversal than its copies cost in
  // memory (the courtyard's 12-triangle boxes: 1.3× the time per ray). Off: every instance's
  // triangles in world space.
  bool instancing = true;
  size_t instancingMinTriangles = 256;
  size_t instancingMinCopies = size_t(1) << 20;
  // A point traced with fewer rays than this sends its 16-ray packets down Embree's incoherent
  // traversal instead of the coherent (frustum) one. A sparse point's packet (the later passes'
  // 48 rays at draft: each packet spans a third of the hemisphere) makes the coherent traversal
  // visit the union of its rays' nodes, and in a large scene that is most of the BVH
  // (docs/performance.md "Scaling"). In a small scene the coherent traversal is the faster one
  // (the lone gazebo's 730 triangles: 172 against 201 ns a ray), so this holds only in scenes
  // of at least incoherentMinTriangles triangles as traced (an instance counts its mesh's). The
  // two traversals round a few hits differently, so a bake with sparse points in such a scene
  // changes in its last bits; 0 = every packet coherent, the traversal before.
  int incoherentBelowRays = 100;
  size_t incoherentMinTriangles = 4096;
};

// Builds the ray-tracing scene from the static geometry of `scene` (kept by reference:
// the Scene must outlive the capture).
Result<std::unique_ptr<RadianceCapture>> makeEmbreeCapture(const Scene& scene,
                                                            const EmbreeSceneOptions& options = {});

}  // namespace glim::cook
