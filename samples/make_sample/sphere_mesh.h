// Spheres centred on the origin, built as a cube projected onto the sphere
// (equal-angle spacing) so each of the six faces is one lightmap chart with a
// nearly uniform texel density, no poles and no overlapping UVs. Smooth normals.
#pragma once

#include "samples/make_sample/lightmap_uv.h"
#include "samples/make_sample/mesh_data.h"

namespace glim::sample {

// subdivisions: quads along each cube-face edge (>= 1); 6*2*n^2 triangles.
// TEXCOORD_0 is each cube face's [0,1]^2.
MeshData buildSphereMesh(float radius, int subdivisions, const LightmapUV& lightmap);

}  // namespace glim::sample
