// The "courtyard" sample level: a 40 m x 40 m walled courtyard with a roofed
// arcade along its north side, lit by a low sun and a gradient sky, with
// static lamps under the arcade, a metallic panel, dynamic props and a row of
// skin spheres. Metres, +Y up, the courtyard centred on the origin.
#pragma once

#include <array>

#include "samples/make_sample/sample_scene.h"

namespace glim::sample {

// Skin curvature mapping. The pre-integrated skin model covers ring radii r
// in [2, 16] of its units (mm in the d'Eon profile), and the runtime's
// skin shader maps curvature c in [0,1] to 1/r = c * (1/2 - 1/16) + 1/16
// (docs/skin.md, "Curvature from the mesh"). The cooker
// (cooker/skin/mesh_curvature.h) turns a mesh's mean curvature |H| in 1/m
// into 1/r in the model's units as |H| * curvatureScale / 1000. The skin
// spheres are 2-16 cm, large enough to see from a camera, so curvatureScale
// is 10: one unit of the skin model is a world centimetre in this level.
inline constexpr float kSkinCurvatureScale = 10.0f;
inline constexpr float kSkinRadiusMinUnits = 2.0f;
inline constexpr float kSkinRadiusMaxUnits = 16.0f;

// The skin spheres sit at c = 1, 0.75, 0.5, 0.25, 0: both ends and the middle
// of the curvature range, i.e. radii 2, 2.56, 3.56, 5.82 and 16 cm.
inline constexpr std::array<float, 5> kSkinCurvatures = {1.0f, 0.75f, 0.5f, 0.25f, 0.0f};
float skinSphereRadiusMetres(float curvature);

SampleScene buildCourtyard();

}  // namespace glim::sample
