// Whether a generated mesh gets lightmap UVs (TEXCOORD_1), and at what texel
// density its gutters are sized. Dynamic objects are probe-lit and get none.
#pragma once

namespace glim::sample {

struct LightmapUV {
  bool enabled = false;
  double texelsPerMeter = 6.0;  // the scene's extras.glim.texelsPerMeter

  static LightmapUV none() { return {}; }
  static LightmapUV atDensity(double texelsPerMeter) { return {true, texelsPerMeter}; }
};

}  // namespace glim::sample
