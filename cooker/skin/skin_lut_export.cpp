// Writing the skin LUTs: OpenImageIO for images, plain text for tables.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include <OpenImageIO/imageio.h>

#include "cooker/skin/skin_lut.h"

namespace glim::cook::skin {
namespace {

constexpr double kIndirectPngMin = 0.75;
constexpr double kIndirectPngMax = 1.05;

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// Writes float RGB pixels (row-major, 3 per pixel) as EXR float or PNG uint16.
Status writeImage(const std::string& path, int width, int height, const std::vector<float>& rgb) {
  const bool exr = endsWith(path, ".exr");
  if (!exr && !endsWith(path, ".png")) {
    return makeError(path + ": unsupported image extension (use .exr or .png)");
  }
  const std::string tmp = path + ".tmp" + (exr ? ".exr" : ".png");
  auto out = OIIO::ImageOutput::create(tmp);
  if (!out) return makeError(path + ": cannot create image writer: " + OIIO::geterror());
  OIIO::ImageSpec spec(width, height, 3, exr ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::UINT16);
  spec.attribute("oiio:ColorSpace", "Linear");
  if (!out->open(tmp, spec)) return makeError(path + ": " + out->geterror());
  // Both formats take the float pixels; OIIO converts to uint16 for PNG.
  const bool wrote = out->write_image(OIIO::TypeDesc::FLOAT, rgb.data());
  const bool closed = out->close();
  if (!wrote || !closed) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    return makeError(path + ": " + out->geterror());
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) return makeError(path + ": rename failed: " + ec.message());
  return {};
}

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

// A C++ float literal: "%.9g" round-trips a float; "1" needs its ".0".
std::string cppFloat(float v) {
  std::string s = fmt(double(v));
  if (s.find_first_of(".en") == std::string::npos) s += ".0";
  return s + "f";
}

}  // namespace

Status writeTextFileAtomically(const std::string& path, const std::string& contents) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    if (!f) return makeError(path + ": cannot open for writing");
    f << contents;
    f.close();
    if (!f) {
      std::error_code ec;
      std::filesystem::remove(tmp, ec);
      return makeError(path + ": write failed");
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) return makeError(path + ": rename failed: " + ec.message());
  return {};
}

Status writeDirectLutImage(const SkinLut& lut, const std::string& path) {
  const int w = int(lut.grid.ndotl.size()), h = int(lut.grid.radiiMm.size());
  std::vector<float> rgb;
  rgb.reserve(size_t(w) * h * 3);
  for (int j = 0; j < h; ++j) {
    for (int i = 0; i < w; ++i) {
      const glm::dvec3& d = lut.directAt(j, i);
      rgb.insert(rgb.end(), {float(d.x), float(d.y), float(d.z)});
    }
  }
  return writeImage(path, w, h, rgb);
}

Status writeIndirectLutImage(const SkinLut& lut, const std::string& path) {
  const bool png = endsWith(path, ".png");
  const int w = int(lut.zonal.size());
  std::vector<float> rgb(size_t(w) * 2 * 3);
  for (int row = 0; row < 2; ++row) {
    for (int j = 0; j < w; ++j) {
      const glm::dvec3 v = row == 0 ? lut.zonal[j].zh0 : lut.zonal[j].zh1;
      for (int k = 0; k < 3; ++k) {
        double stored = v[k];
        if (png) {
          stored = (v[k] - kIndirectPngMin) / (kIndirectPngMax - kIndirectPngMin);
          if (stored < 0.0 || stored > 1.0) {
            return makeError(path + ": ZH" + std::to_string(row) + " at curvature row " +
                             std::to_string(j) + " is " + fmt(v[k]) +
                             ", outside the PNG range [0.75, 1.05]; write .exr");
          }
        }
        rgb[(size_t(row) * w + j) * 3 + k] = float(stored);
      }
    }
  }
  return writeImage(path, w, 2, rgb);
}

Status writeDirectLutCsv(const SkinLut& lut, const std::string& path) {
  std::ostringstream o;
  o << "curvature,radius_mm,ndotl,r,g,b\n";
  for (size_t j = 0; j < lut.grid.radiiMm.size(); ++j) {
    const double c = curvatureFromRadius(lut.grid.radiiMm[j]);
    for (size_t i = 0; i < lut.grid.ndotl.size(); ++i) {
      const glm::dvec3& d = lut.directAt(j, i);
      o << fmt(c) << ',' << fmt(lut.grid.radiiMm[j]) << ',' << fmt(lut.grid.ndotl[i]) << ','
        << fmt(d.x) << ',' << fmt(d.y) << ',' << fmt(d.z) << '\n';
    }
  }
  return writeTextFileAtomically(path, o.str());
}

Status writeIndirectLutCsv(const SkinLut& lut, const std::string& path) {
  std::ostringstream o;
  o << "curvature,radius_mm,zh0_r,zh0_g,zh0_b,zh1_r,zh1_g,zh1_b\n";
  for (size_t j = 0; j < lut.zonal.size(); ++j) {
    const ZonalCoefficients& z = lut.zonal[j];
    o << fmt(curvatureFromRadius(lut.grid.radiiMm[j])) << ',' << fmt(lut.grid.radiiMm[j]) << ','
      << fmt(z.zh0.x) << ',' << fmt(z.zh0.y) << ',' << fmt(z.zh0.z) << ',' << fmt(z.zh1.x) << ','
      << fmt(z.zh1.y) << ',' << fmt(z.zh1.z) << '\n';
  }
  return writeTextFileAtomically(path, o.str());
}

Status writeLutCppTable(const SkinLut& lut, const std::string& path, const std::string& symbol) {
  const size_t w = lut.grid.ndotl.size(), h = lut.grid.radiiMm.size();
  std::ostringstream o;
  o << "// Pre-integrated skin LUT (" << conventionName(lut.convention)
    << " convention), written by glim-skin-lut. Rows: curvature c_j = j / "
    << (h - 1) << "; columns: N.L_i = -1 + 2 i / " << (w - 1) << ".\n"
    << "#pragma once\n\nnamespace " << symbol << " {\n\n"
    << "constexpr int kNdotlSamples = " << w << ";\nconstexpr int kCurvatureSamples = " << h
    << ";\n\n// [row * kNdotlSamples + column][rgb]\nconstexpr float kDirect[" << w * h
    << "][3] = {\n";
  for (size_t j = 0; j < h; ++j) {
    for (size_t i = 0; i < w; ++i) {
      const glm::dvec3& d = lut.directAt(j, i);
      o << "  {" << cppFloat(float(d.x)) << ", " << cppFloat(float(d.y)) << ", " << cppFloat(float(d.z)) << "},\n";
    }
  }
  o << "};\n\n// [row][zh0 rgb, zh1 rgb]\nconstexpr float kZonal[" << h << "][6] = {\n";
  for (const ZonalCoefficients& z : lut.zonal) {
    o << "  {" << cppFloat(float(z.zh0.x)) << ", " << cppFloat(float(z.zh0.y)) << ", " << cppFloat(float(z.zh0.z))
      << ", " << cppFloat(float(z.zh1.x)) << ", " << cppFloat(float(z.zh1.y)) << ", "
      << cppFloat(float(z.zh1.z)) << "},\n";
  }
  o << "};\n\n}  // namespace " << symbol << "\n";
  return writeTextFileAtomically(path, o.str());
}

}  // namespace glim::cook::skin
