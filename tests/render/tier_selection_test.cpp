// Tier selection end to end: setupView(level, {device = PROFILE}) for every
// builtin profile, on the API the profile picks, gives the feature level, tier,
// storage, exponent and map size that docs/tiers.md's profile table documents (the
// table is read from the doc itself), the renderer draws that tier (its
// permutations and caster draws say so), and forced tiers fall back as the doc's
// "Forced requests" paragraph says.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <sstream>

#include "runtime/quality/device_profile.h"
#include "tests/render/tier_level.h"

namespace glim::test {
namespace {

using quality::ShadowTier;
using quality::TierRequest;

struct DocRow {
  std::string featureLevel;  // "GL3" / "GLES2"
  std::string storage;       // storageName
  float exponent = 0.0f;     // 0 where the doc says '–'
  int mapSize = 0;           // 0 where the doc says '–'
  int samplers = 0;
};

std::string trim(const std::string& s) {
  size_t a = s.find_first_not_of(" \t`*"), b = s.find_last_not_of(" \t`*");
  return a == std::string::npos ? std::string() : s.substr(a, b - a + 1);
}

int leadingInt(const std::string& s) {
  std::string t = trim(s);
  return !t.empty() && std::isdigit(static_cast<unsigned char>(t[0])) ? std::stoi(t) : 0;
}

// The "## Profiles" table of docs/tiers.md:
// | name | description | feature level | preferred tier | storage | c | shadow map | samplers |
Result<std::map<std::string, DocRow>> documentedProfiles() {
  const std::string path = std::string(GLIM_SOURCE_DIR) + "/docs/tiers.md";
  std::ifstream in(path);
  if (!in) return makeError(path + ": cannot open");
  std::map<std::string, DocRow> rows;
  std::string line;
  bool inSection = false;
  int lineNo = 0;
  while (std::getline(in, line)) {
    ++lineNo;
    if (line.rfind("## ", 0) == 0) inSection = line == "## Profiles";
    if (!inSection || line.rfind("| `", 0) != 0) continue;
    std::vector<std::string> cells;
    std::stringstream ss(line.substr(1));
    std::string cell;
    while (std::getline(ss, cell, '|')) cells.push_back(cell);
    if (cells.size() < 8) return makeError(path + ":" + std::to_string(lineNo) + ": profile row with " +
                                           std::to_string(cells.size()) + " cells, expected 8");
    DocRow r;
    r.featureLevel = trim(cells[2]);
    r.storage = trim(cells[4]);
    r.exponent = float(leadingInt(cells[5]));
    r.mapSize = leadingInt(cells[6]);
    r.samplers = leadingInt(cells[7]);
    rows[trim(cells[0])] = r;
  }
  if (rows.empty()) return makeError(path + ": no profile table under '## Profiles'");
  return rows;
}

ShadowTier tierOfStorage(const std::string& storage) {
  if (storage.rfind("esm-", 0) == 0) return ShadowTier::StaticEsm;
  if (storage.rfind("hard-", 0) == 0) return ShadowTier::StaticHard;
  return ShadowTier::StaticOnly;
}

// What a frame of this renderer shows about its tier: main-pass permutations with
// esm / hard, caster draws.
struct DrawnTier {
  bool esmKey = false, hardKey = false;
  int shadowDraws = 0;
};

DrawnTier drawOne(render::ViewSetup& view) {
  DrawnTier d;
  render::FrameStats stats;
  auto image = renderRgb(view, mainCamera(1.0f), &stats);
  EXPECT_TRUE(image.ok()) << image.message();
  d.shadowDraws = stats.shadowDraws;
  for (const std::string& line : view.renderer->permutationReport()) {
    if (line.find("depth-only") != std::string::npos || line.find("mesh.frag") == std::string::npos) continue;
    const std::string key = line.substr(line.find('['));
    d.esmKey |= key.find("esm") != std::string::npos;
    d.hardKey |= key.find("hard") != std::string::npos;
  }
  return d;
}

TEST(TierSelection, EveryBuiltinProfileGetsItsDocumentedTierThroughSetupView) {
  const auto& level = tierLevel();
  ASSERT_TRUE(level.ok()) << level.message();
  auto docs = documentedProfiles();
  ASSERT_TRUE(docs.ok()) << docs.message();
  EXPECT_EQ(docs->size(), quality::builtinProfiles().size()) << "docs/tiers.md lists a different set of profiles";
  int checked = 0;
  for (const quality::DeviceProfile& p : quality::builtinProfiles()) {
    SCOPED_TRACE(p.name);
    ASSERT_TRUE(docs->count(p.name)) << "profile " << p.name << " is not in docs/tiers.md's table";
    const DocRow& row = docs->at(p.name);
    const platform::Api api = p.gl3 ? platform::Api::GL3 : platform::Api::GLES2;
    std::string why;
    if (!haveContext(api, &why)) {
      std::printf("%s: skipped, no %s context: %s\n", p.name.c_str(), platform::apiName(api), why.c_str());
      continue;
    }
    render::ViewRequest req = viewRequest();  // api empty: the profile decides, as --device does
    req.device = p.name;
    req.width = req.height = 64;
    auto view = render::setupView(*level, req);
    ASSERT_TRUE(view.ok()) << view.message();
    std::string levelName = gfx::featureLevelName(view->level.level);
    for (char& ch : levelName) ch = char(std::toupper(static_cast<unsigned char>(ch)));
    EXPECT_EQ(levelName, row.featureLevel);
    EXPECT_EQ(view->tier.tier, tierOfStorage(row.storage)) << quality::tierName(view->tier.tier);
    EXPECT_EQ(quality::storageName(view->tier.storage), row.storage);
    EXPECT_EQ(view->tier.esmExponent, row.exponent);
    EXPECT_EQ(view->tier.shadowMapSize, row.mapSize);
    EXPECT_EQ(view->tier.samplersNeeded, row.samplers);
    EXPECT_EQ(view->renderer->settings().tier.tier, view->tier.tier);
    const DrawnTier drawn = drawOne(*view);
    EXPECT_EQ(drawn.esmKey, view->tier.tier == ShadowTier::StaticEsm);
    EXPECT_EQ(drawn.hardKey, view->tier.tier == ShadowTier::StaticHard);
    EXPECT_EQ(drawn.shadowDraws > 0, view->tier.tier != ShadowTier::StaticOnly) << drawn.shadowDraws;
    ++checked;
  }
  std::printf("%d profiles checked through setupView\n", checked);
  if (checked == 0) GTEST_SKIP() << "no context for any profile's API";
}

struct Forced {
  ShadowTier tier;
  std::string storage;
  float exponent;  // < 0: do not check
};

// docs/tiers.md, "Forced requests on the same profiles", and the rules: static is
// always honoured, hard always runs (RGBA8 packing where there is no depth texture),
// esm runs where the profile's caps have an ESM storage.
// OSMesa's GLES2 stand-in is a desktop context without the half-float enums (docs/tiers.md,
// "Unknown devices"): there ios-sgx543's forced ESM takes the RGBA8 storage.
Forced expectedForced(const quality::DeviceProfile& p, const DocRow& row, TierRequest request, bool esContext) {
  if (request == TierRequest::Static) return {ShadowTier::StaticOnly, "none", 0.0f};
  const std::string hardStorage = p.name == "gles2-floor" ? "hard-rgba8" : "hard-depth-texture";
  if (request == TierRequest::Hard) return {ShadowTier::StaticHard, hardStorage, 0.0f};
  if (p.name == "ios-sgx535") return {ShadowTier::StaticEsm, "esm-rgba8", -1.0f};
  if (p.name == "ios-sgx543")
    return esContext ? Forced{ShadowTier::StaticEsm, "esm-half16", 63.0f} : Forced{ShadowTier::StaticEsm, "esm-rgba8", 80.0f};
  if (p.name == "gles2-floor") return {ShadowTier::StaticHard, "hard-rgba8", 0.0f};
  return {ShadowTier::StaticEsm, row.storage, row.exponent};  // profiles whose Auto is already ESM
}

TEST(TierSelection, ForcedTiersFallBackAsDocumented) {
  const auto& level = tierLevel();
  ASSERT_TRUE(level.ok()) << level.message();
  auto docs = documentedProfiles();
  ASSERT_TRUE(docs.ok()) << docs.message();
  int checked = 0;
  for (const quality::DeviceProfile& p : quality::builtinProfiles()) {
    const platform::Api api = p.gl3 ? platform::Api::GL3 : platform::Api::GLES2;
    if (!haveContext(api, nullptr) || !docs->count(p.name)) continue;
    ++checked;
    for (TierRequest request : {TierRequest::Esm, TierRequest::Hard, TierRequest::Static}) {
      SCOPED_TRACE(p.name + " --tier " + quality::requestName(request));
      render::ViewRequest req = viewRequest();
      req.device = p.name;
      req.tier = request;
      req.width = req.height = 64;
      auto view = render::setupView(*level, req);
      ASSERT_TRUE(view.ok()) << view.message();
      const Forced want = expectedForced(p, docs->at(p.name), request, view->realCaps.es);
      EXPECT_EQ(view->tier.tier, want.tier) << quality::tierName(view->tier.tier);
      EXPECT_EQ(quality::storageName(view->tier.storage), want.storage);
      if (want.exponent >= 0.0f) {
        EXPECT_EQ(view->tier.esmExponent, want.exponent);
      }
      const bool fellBack = (request == TierRequest::Esm && want.tier != ShadowTier::StaticEsm);
      bool saysFallingBack = false;
      for (const std::string& r : view->tier.reasons) saysFallingBack |= r.find("falling back") != std::string::npos;
      EXPECT_EQ(saysFallingBack, fellBack);
      const DrawnTier drawn = drawOne(*view);
      EXPECT_EQ(drawn.esmKey, want.tier == ShadowTier::StaticEsm);
      EXPECT_EQ(drawn.hardKey, want.tier == ShadowTier::StaticHard);
    }
  }
  if (checked == 0) GTEST_SKIP() << "no context for any profile's API";
}

TEST(TierSelection, Gl3IsRefusedOnAGles2OnlyProfile) {
  const auto& level = tierLevel();
  ASSERT_TRUE(level.ok()) << level.message();
  render::ViewRequest req = viewRequest();
  req.api = gfx::FeatureLevel::Gl3;
  req.device = "ios-sgx543";
  auto view = render::setupView(*level, req);
  ASSERT_FALSE(view.ok());
  EXPECT_NE(view.message().find("ios-sgx543"), std::string::npos) << view.message();
}

}  // namespace
}  // namespace glim::test
