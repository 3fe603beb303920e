#include "cooker/pack/target_profile.h"

namespace glim::pack {

namespace {

// Reasons for each number: docs/targets.md.
constexpr TargetProfile kProfiles[] = {
    {format::Target::Ios, "ios", kDialectEssl100, 2048, 1024, 512, 1, false, 32},
    {format::Target::Mac, "mac", kDialectGlsl330 | kDialectEssl100, 4096, 2048, 1024, 1, true, 32},
    {format::Target::Pc, "pc", kDialectGlsl330 | kDialectEssl100, 8192, 4096, 1024, 1, true, 32},
};

}  // namespace

const TargetProfile& targetProfile(format::Target target) {
  for (const auto& p : kProfiles) if (p.target == target) return p;
  return kProfiles[2];
}

double defaultLightmapBudget(format::Target target) {
  const TargetProfile& p = targetProfile(target);
  return double(p.lightmapBudgetPages) * double(p.lightmapBudgetPage) * double(p.lightmapBudgetPage);
}

std::optional<format::Target> parseTarget(const std::string& name) {
  for (const auto& p : kProfiles) if (name == p.name) return p.target;
  return std::nullopt;
}

std::string dialectNames(uint32_t dialects) {
  std::string s;
  if (dialects & kDialectGlsl330) s += "glsl330";
  if (dialects & kDialectEssl100) s += s.empty() ? "essl100" : "+essl100";
  return s;
}

}  // namespace glim::pack
