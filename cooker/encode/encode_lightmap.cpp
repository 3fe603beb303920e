#include "cooker/encode/encode_lightmap.h"

#include "runtime/math/color.h"
#include "runtime/math/lightmap_codec.h"

namespace glim::cook {

float lightmapLumaRange(const LightmapLighting& lighting, const TexelSet& texels, const LumaRangeOptions& range) {
  if (range.fixed > 0.0f) return chooseLumaRange({}, range);
  std::vector<float> l0;
  for (size_t pg = 0; pg < lighting.sh.size(); ++pg)
    for (size_t i = 0; i < lighting.sh[pg].size(); ++i)
      if (texels.pages[pg].texels[i].valid()) l0.push_back(math::luma(lighting.sh[pg][i].c[0]));
  return chooseLumaRange(std::move(l0), range);
}

EncodedLightmap encodeLightmap(const LightmapLighting& lighting, const TexelSet& texels,
                               const std::vector<std::vector<uint8_t>>& shadowDf, const LumaRangeOptions& range) {
  EncodedLightmap out;
  out.maxLuma = lightmapLumaRange(lighting, texels, range);

  for (size_t pg = 0; pg < lighting.sh.size(); ++pg) {
    EncodedLightmapPage page;
    page.size = lighting.pageSize;
    const size_t n = lighting.sh[pg].size();
    page.image0.resize(n * 4);
    page.image1.resize(n * 4);
    for (size_t i = 0; i < n; ++i) {
      math::LightmapTexel8 t;  // empty texels keep the codec's neutral defaults
      uint8_t df = shadowDf.empty() ? 255 : shadowDf[pg][i];
      t.b[2] = df;
      if (lighting.valid[pg][i]) {
        glm::vec3 normal = texels.pages[pg].texels[i].normal;
        if (normal == glm::vec3(0.0f)) normal = glm::vec3(0.0f, 1.0f, 0.0f);  // dilated padding
        math::LightmapEncodeFlags flags;
        t = math::encodeLightmapTexel(lighting.sh[pg][i], normal, out.maxLuma, df, &flags);
        if (texels.pages[pg].texels[i].valid()) {
          out.clippedL0 += flags.clippedL0;
          out.clippedL1 += flags.clippedL1;
          ++out.encodedTexels;
        }
      }
      for (int c = 0; c < 4; ++c) {
        page.image0[i * 4 + size_t(c)] = t.a[size_t(c)];
        page.image1[i * 4 + size_t(c)] = t.b[size_t(c)];
      }
    }
    out.pages.push_back(std::move(page));
  }
  return out;
}

}  // namespace glim::cook
