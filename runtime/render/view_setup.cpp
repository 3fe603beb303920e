#include "runtime/render/view_setup.h"

namespace glim::render {

std::vector<std::string> ViewSetup::explanation() const {
  std::vector<std::string> lines;
  lines.push_back(std::string("device: ") + (profile ? profile->name + " (" + profile->description + ")" :
                                                       "this context, unclamped (" + realCaps.renderer + ")"));
  lines.push_back(std::string("feature level: ") + gfx::featureLevelName(level.level) + " — " + level.reason);
  std::string tierLine = std::string("shadow tier: ") + quality::tierName(tier.tier) + " (" +
                         quality::storageName(tier.storage);
  if (tier.tier == quality::ShadowTier::StaticEsm) tierLine += ", exponent " + std::to_string(tier.esmExponent);
  if (tier.shadowMapSize) tierLine += ", " + std::to_string(tier.shadowMapSize) + "² map";
  tierLine += ")";
  lines.push_back(tierLine);
  for (const std::string& r : tier.reasons) lines.push_back("  because: " + r);
  return lines;
}

Result<ViewSetup> setupView(const format::Level& level, const ViewRequest& request) {
  ViewSetup v;
  if (!request.device.empty()) {
    v.profile = quality::findProfile(request.device);
    if (!v.profile) {
      std::string names;
      for (const quality::DeviceProfile& p : quality::builtinProfiles()) names += (names.empty() ? "" : ", ") + p.name;
      return makeError("unknown device profile \"" + request.device + "\" (known: " + names + ")");
    }
  }
  std::optional<gfx::ProfileLevels> levels;
  if (v.profile) levels = gfx::ProfileLevels{v.profile->name, v.profile->description, v.profile->gl3};
  const gfx::ProfileLevels* profileLevels = levels ? &*levels : nullptr;
  auto chosen = gfx::chooseFeatureLevel(profileLevels, request.api);
  if (!chosen) return chosen.error();
  platform::ContextOptions options;
  options.width = 16;
  options.height = 16;
  if (!request.providers.empty()) options.order = request.providers;
  auto context = platform::createHeadlessContext(gfx::contextApi(*chosen), options);
  if (!context) return context.error();
  v.context = std::move(*context);
  v.realCaps = platform::queryDeviceCaps();
  v.caps = v.profile ? quality::clampCaps(v.realCaps, *v.profile) : v.realCaps;
  auto resolved = gfx::resolveFeatureLevel(v.caps, profileLevels, request.api);
  if (!resolved) return resolved.error();
  v.level = *resolved;
  v.tier = quality::selectShadowTier(v.caps, v.profile, request.tier);

  RenderSettings settings;
  settings.level = v.level.level;
  settings.caps = v.caps;
  settings.tier = v.tier;
  settings.exposure = request.exposure;
  settings.skinLut = request.skinLut;
  auto renderer = Renderer::create(level, settings);
  if (!renderer) return renderer.error();
  v.renderer = std::move(*renderer);
  auto target = OffscreenTarget::create(request.width, request.height, v.caps);
  if (!target) return target.error();
  v.target = std::move(*target);
  return v;
}

}  // namespace glim::render
