#include "cooker/plan/light_overrides.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "cooker/import/sky_image.h"

namespace glim::cook {

namespace {

// Comma-separated finite numbers, or nothing when the text is not that.
std::vector<double> numbers(const std::string& text) {
  std::vector<double> out;
  size_t start = 0;
  while (start <= text.size()) {
    const size_t comma = text.find(',', start);
    const std::string one = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    char* end = nullptr;
    const double v = std::strtod(one.c_str(), &end);
    if (one.empty() || end != one.c_str() + one.size() || !std::isfinite(v)) return {};
    out.push_back(v);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

bool looksNumeric(const std::string& s) {
  return !s.empty() && (std::isdigit(static_cast<unsigned char>(s[0])) || s[0] == '-' || s[0] == '+' || s[0] == '.');
}

std::string sceneName(const Scene& scene) {
  return scene.sourcePath.empty() ? "scene" : std::filesystem::path(scene.sourcePath).filename().string();
}

}  // namespace

std::string checkSkyOption(const std::string& value) {
  if (value.empty()) return "R,G,B (linear radiance) or an equirectangular image file";
  if (!looksNumeric(value)) return "";  // a file: read when applied
  const std::vector<double> v = numbers(value);
  if (v.size() != 3 || v[0] < 0 || v[1] < 0 || v[2] < 0 || v[0] > 1e6 || v[1] > 1e6 || v[2] > 1e6)
    return "R,G,B (three linear radiances in [0, 1e6]) or an equirectangular image file";
  return "";
}

std::string checkSunOption(const std::string& value) {
  const std::vector<double> v = numbers(value);
  const char* allowed = "AZIMUTH,ELEVATION[,R,G,B]: degrees (elevation in [0, 90]) and a linear irradiance per channel in [0, 1e6]";
  if (v.size() != 2 && v.size() != 5) return allowed;
  if (v[1] < 0.0 || v[1] > 90.0) return allowed;
  for (size_t i = 2; i < v.size(); ++i)
    if (v[i] < 0.0 || v[i] > 1e6) return allowed;
  return "";
}

Status applyLightOverrides(Scene& scene, const BakeOptions& options, std::vector<std::string>& warnings) {
  const std::string name = sceneName(scene);
  if (!options.sky.empty()) {
    if (std::string why = checkSkyOption(options.sky); !why.empty()) return makeError("--sky must be " + why);
    Sky sky;
    if (looksNumeric(options.sky)) {
      const std::vector<double> v = numbers(options.sky);
      sky.type = SkyType::Constant;
      sky.radiance = glm::vec3(float(v[0]), float(v[1]), float(v[2]));
    } else {
      sky.type = SkyType::Image;
      sky.image = options.sky;
      sky.scale = 1.0f;
      if (Status s = detail::loadSkyImage(options.sky, sky); !s) return makeError("--sky " + options.sky + ": " + s.message());
    }
    sky.source = "--sky " + options.sky;
    if (scene.sky.type != SkyType::None) warnings.push_back(name + ": --sky replaces the scene's sky");
    scene.sky = std::move(sky);
  }
  if (!options.sun.empty()) {
    if (std::string why = checkSunOption(options.sun); !why.empty()) return makeError("--sun must be " + why);
    const std::vector<double> v = numbers(options.sun);
    const double az = v[0] * 3.14159265358979 / 180.0, el = v[1] * 3.14159265358979 / 180.0;
    // Azimuth from north (-Z) towards east (+X), elevation above the horizon (+Y up): the
    // direction towards the sun; light travels the other way.
    const glm::vec3 toSun(float(std::sin(az) * std::cos(el)), float(std::sin(el)), float(-std::cos(az) * std::cos(el)));
    PunctualLight sun;
    sun.name = "--sun";
    sun.type = PunctualType::Directional;
    sun.direction = -glm::normalize(toSun);
    if (v.size() == 5) {
      const float m = float(std::max({v[2], v[3], v[4]}));
      sun.intensity = m;
      sun.color = m > 0.0f ? glm::vec3(float(v[2]), float(v[3]), float(v[4])) / m : glm::vec3(1.0f);
    } else {
      sun.intensity = kDefaultSunIntensity;
      sun.color = glm::vec3(1.0f, 0.93f, 0.82f);
    }
    bool replaced = false;
    for (auto it = scene.lights.begin(); it != scene.lights.end();)
      if (it->type == PunctualType::Directional) {
        it = scene.lights.erase(it);
        replaced = true;
      } else {
        ++it;
      }
    if (replaced) warnings.push_back(name + ": --sun replaces the scene's directional light(s)");
    scene.lights.insert(scene.lights.begin(), sun);
  }
  // No light at all: the default sky, said aloud.
  bool emissive = false;
  for (const Material& m : scene.materials) emissive |= glm::any(glm::greaterThan(m.emissive, glm::vec3(0.0f)));
  if (scene.sky.type == SkyType::None && scene.lights.empty() && scene.shapeLights.empty() && !emissive) {
    scene.sky = Sky{};
    scene.sky.type = SkyType::Constant;
    scene.sky.radiance = glm::vec3(kDefaultSkyRadiance);
    scene.sky.source = "the default sky (the scene brings no light)";
    char b[256];
    std::snprintf(b, sizeof b,
                  "%s: the scene brings no light (no sky, light or emissive material): baking under the default "
                  "sky, constant radiance %g (--sky R,G,B|FILE and --sun AZIMUTH,ELEVATION choose others)",
                  name.c_str(), double(kDefaultSkyRadiance));
    warnings.push_back(b);
  }
  return {};
}

}  // namespace glim::cook
