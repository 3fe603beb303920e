#include "cooker/probes/probes_csv.h"

#include <cstdio>
#include <filesystem>
#include <fstream>

namespace glim::cook {

Status writeProbesCsv(const std::string& path, const ProbeBake& bake) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    if (!f) return makeError(path + ": cannot open for writing");
    f << "index,x,y,z,valid,shadow";
    for (int k = 0; k < 4; ++k)
      for (const char* c : {"r", "g", "b"}) f << ",L" << k << "." << c;
    f << ",grid,backFaceShare\n";
    size_t index = 0;
    char buf[64];
    auto put = [&](double v) {
      std::snprintf(buf, sizeof buf, ",%.9g", v);
      f << buf;
    };
    for (size_t gi = 0; gi < bake.grids.size(); ++gi) {
      const BakedProbeGrid& g = bake.grids[gi];
      for (size_t i = 0; i < g.layout.probeCount(); ++i, ++index) {
        const glm::vec3 p = g.layout.position(i);
        f << index;
        put(p.x);
        put(p.y);
        put(p.z);
        f << "," << int(i < g.valid.size() && g.valid[i]);
        put(i < g.shadow.size() ? g.shadow[i] : 1.0);
        const math::Sh1Rgb sh = i < g.sh.size() ? g.sh[i] : math::Sh1Rgb{};
        for (int k = 0; k < 4; ++k)
          for (int c = 0; c < 3; ++c) put(sh.c[size_t(k)][c]);
        f << "," << gi;
        put(i < g.backFaceShare.size() ? g.backFaceShare[i] : 0.0);
        f << "\n";
      }
    }
    f.flush();
    if (!f) {
      f.close();
      std::error_code ignored;
      std::filesystem::remove(tmp, ignored);
      return makeError(path + ": write failed");
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);
    return makeError(path + ": rename failed: " + ec.message());
  }
  return {};
}

}  // namespace glim::cook
