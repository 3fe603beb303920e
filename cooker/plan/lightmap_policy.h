// Lightmap or probes, per instance, the lightmap density and the lightmap UVs it
// needs (docs/bake.md "Lightmap or probes", "Unwrap", "Density and probes"). Run
// after the import and before planBake:
//   - the density is --texels-per-meter, else the one whose packed atlas comes
//     closest to --lightmap-budget texels from below (else the scene's
//     extras.glim.texelsPerMeter, else the target's default budget), searched with
//     the policy below applied at every density tried; Scene::lightmapDensity keeps
//     it, and planBake's settings take it from there;
//   - each static instance is lightmapped unless extras.glim.lightmap (node, else
//     mesh) says false, or it is small (its world-space surface would cover fewer
//     than --lightmap-min-texels texels at the bake's density) or thin (narrower
//     than --lightmap-min-width texels across its second-longest principal axis);
//     extras.glim.lightmap true lightmaps it whatever its size;
//   - authored TEXCOORD_1 is checked (values outside [0, 1], overlapping
//     triangles: warnings naming the mesh);
//   - meshes of lightmapped instances get generated UVs (cooker/unwrap) as
//     --unwrap and extras.glim.unwrap say; an instance whose mesh ends up
//     without lightmap UVs is probe-lit.
// Sets Instance::lightmapped and Instance::lightmapReason (which planBake
// reports per instance), and replaces the unwrapped meshes' vertices.
#pragma once

#include <string>
#include <vector>

#include "cooker/import/scene.h"
#include "cooker/plan/bake_options.h"
#include "cooker/unwrap/unwrap.h"
#include "platform/result.h"

namespace glim::cook {

struct UnwrappedMesh {
  int mesh = -1;
  std::string why;     // "no TEXCOORD_1", "TEXCOORD_1 overlaps itself", ...
  UnwrapStats stats;
};

struct LightmapPreparation {
  LightmapDensity density;            // also in Scene::lightmapDensity
  std::vector<UnwrappedMesh> unwrapped;
  std::vector<std::string> warnings;  // each names the file and the mesh or instance
  double seconds = 0.0;
};

// What the policy measures of an instance, world space.
struct InstanceExtent {
  double area = 0.0;              // m²
  double extents[3] = {0, 0, 0};  // along the principal axes, largest first
};
InstanceExtent measureInstance(const Scene& scene, const Instance& instance);

// One line for glimcook plan / bake: "density 52.3 texels/m (the pc target's default
// lightmap budget, 1048576 texels; 5 densities tried): 1041233 texels on 1 page of 1232²,
// occupancy 68.6 %".
std::string describeDensity(const LightmapDensity& density);

// Errors: the options out of range (as planBake's).
Result<LightmapPreparation> prepareLightmaps(Scene& scene, const BakeOptions& options);

}  // namespace glim::cook
