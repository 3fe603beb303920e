// Device profile file parser, the builtin table and clampCaps.
#include "runtime/quality/device_profile.h"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <map>

namespace glim::quality {

// Defined in the file CMake generates from device_profiles.txt.
namespace embedded {
extern const char kDeviceProfilesText[];
extern const char kDeviceProfilesName[];
}  // namespace embedded

namespace {

enum class FieldType { Text, Word, Bool, Int, Tier };

struct Field {
  const char* key;
  FieldType type;
  int minValue = 0;  // Int: accepted range
  int maxValue = 0;
  bool optional = false;  // may be left out (finish() gives the default)
};

// Every key is required but textureNpot; the order is the order docs/tiers.md describes them.
const Field kFields[] = {
    {"description", FieldType::Text},
    {"platform", FieldType::Word},
    {"gl3", FieldType::Bool},
    {"maxFragmentTextureUnits", FieldType::Int, 1, 256},
    {"maxTextureSize", FieldType::Int, 64, 65536},
    {"maxVertexTextureUnits", FieldType::Int, 0, 256},
    {"fragmentMediumpFloatBits", FieldType::Int, 10, 23},
    {"depthTexture", FieldType::Bool},
    {"depth24", FieldType::Bool},
    {"halfFloatTexture", FieldType::Bool},
    {"halfFloatLinear", FieldType::Bool},
    {"halfFloatRenderable", FieldType::Bool},
    {"floatTexture", FieldType::Bool},
    {"floatLinear", FieldType::Bool},
    {"floatRenderable", FieldType::Bool},
    {"fragmentHighp", FieldType::Bool},
    {"standardDerivatives", FieldType::Bool},
    {"shadowSamplers", FieldType::Bool},
    {"textureLod", FieldType::Bool},
    {"textureNpot", FieldType::Bool, 0, 0, true},
    {"preferredTier", FieldType::Tier},
    {"shadowMapSize", FieldType::Int, 64, 16384},
    {"reason", FieldType::Text},
};

const Field* findField(std::string_view key) {
  for (const Field& f : kFields)
    if (key == f.key) return &f;
  return nullptr;
}

std::string_view trim(std::string_view s) {
  const auto isSpace = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; };
  while (!s.empty() && isSpace(s.front())) s.remove_prefix(1);
  while (!s.empty() && isSpace(s.back())) s.remove_suffix(1);
  return s;
}

bool isWord(std::string_view s) {
  if (s.empty() || s.front() == '-' || s.back() == '-') return false;
  return std::all_of(s.begin(), s.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-';
  });
}

bool isPowerOfTwo(int v) { return v > 0 && (v & (v - 1)) == 0; }

std::string quoted(std::string_view s) {
  std::string out;
  out.reserve(s.size() + 2);
  out.push_back('\'');
  out.append(s);
  out.push_back('\'');
  return out;
}

struct Pending {
  DeviceProfile profile;
  std::map<std::string, int, std::less<>> keyLines;  // key -> line it was set on
};

class Parser {
 public:
  explicit Parser(std::string_view source) : source_(source) {}

  Error error(int line, const std::string& message) const {
    return makeError(std::string(source_) + ":" + std::to_string(line) + ": " + message);
  }
  std::string where(const Pending& p) const { return "profile " + quoted(p.profile.name) + ": "; }

  Result<void> setField(Pending& p, const Field& f, std::string_view value, int line) {
    DeviceProfile& d = p.profile;
    const std::string k = f.key;
    auto bad = [&](const std::string& expected) {
      return error(line, where(p) + "key " + quoted(k) + ": bad value " + quoted(value) + " (expected " +
                             expected + ")");
    };
    switch (f.type) {
      case FieldType::Text:
        if (value.empty()) return bad("a non-empty text");
        (k == "description" ? d.description : d.reason) = std::string(value);
        return {};
      case FieldType::Word:
        if (!isWord(value)) return bad("a lowercase word of [a-z0-9-]");
        d.platform = std::string(value);
        return {};
      case FieldType::Bool: {
        bool b = false;
        if (value == "true") b = true;
        else if (value == "false") b = false;
        else return bad("true or false");
        bool* target = k == "gl3"                   ? &d.gl3
                       : k == "depthTexture"        ? &d.depthTexture
                       : k == "depth24"             ? &d.depth24
                       : k == "halfFloatTexture"    ? &d.halfFloatTexture
                       : k == "halfFloatLinear"     ? &d.halfFloatLinear
                       : k == "halfFloatRenderable" ? &d.halfFloatRenderable
                       : k == "floatTexture"        ? &d.floatTexture
                       : k == "floatLinear"         ? &d.floatLinear
                       : k == "floatRenderable"     ? &d.floatRenderable
                       : k == "fragmentHighp"       ? &d.fragmentHighp
                       : k == "standardDerivatives" ? &d.standardDerivatives
                       : k == "shadowSamplers"      ? &d.shadowSamplers
                       : k == "textureNpot"         ? &d.textureNpot
                                                    : &d.textureLod;
        *target = b;
        return {};
      }
      case FieldType::Int: {
        int v = 0;
        const char* first = value.data();
        const char* last = value.data() + value.size();
        const auto [ptr, ec] = std::from_chars(first, last, v);
        const std::string range =
            "an integer in [" + std::to_string(f.minValue) + ", " + std::to_string(f.maxValue) + "]";
        if (value.empty() || ec != std::errc() || ptr != last) return bad(range);
        if (v < f.minValue || v > f.maxValue) return bad(range);
        if ((k == "maxTextureSize" || k == "shadowMapSize") && !isPowerOfTwo(v))
          return bad("a power of two in [" + std::to_string(f.minValue) + ", " +
                     std::to_string(f.maxValue) + "]");
        int* target = k == "maxFragmentTextureUnits"    ? &d.maxFragmentTextureUnits
                      : k == "maxTextureSize"           ? &d.maxTextureSize
                      : k == "maxVertexTextureUnits"    ? &d.maxVertexTextureUnits
                      : k == "fragmentMediumpFloatBits" ? &d.fragmentMediumpFloatBits
                                                        : &d.shadowMapSize;
        *target = v;
        return {};
      }
      case FieldType::Tier:
        if (value == "none") {
          d.preferredTier.reset();
          return {};
        }
        if (auto tier = parseTierName(value)) {
          d.preferredTier = *tier;
          return {};
        }
        return bad("static+esm, static+hard, static or none");
    }
    return {};
  }

  // All keys present and the combinations make sense.
  Result<void> finish(Pending& p) const {
    for (const Field& f : kFields)
      if (!f.optional && p.keyLines.find(f.key) == p.keyLines.end())
        return error(p.profile.line, where(p) + "missing key " + quoted(f.key));
    if (p.keyLines.find("textureNpot") == p.keyLines.end()) p.profile.textureNpot = p.profile.gl3;
    const DeviceProfile& d = p.profile;
    auto needs = [&](const char* key, bool value, const char* required, bool requiredValue) -> Result<void> {
      if (value && !requiredValue)
        return error(p.keyLines.find(key)->second,
                     where(p) + "key " + quoted(key) + ": true needs " + quoted(required) + " = true");
      return {};
    };
    for (auto r : {needs("halfFloatLinear", d.halfFloatLinear, "halfFloatTexture", d.halfFloatTexture),
                   needs("halfFloatRenderable", d.halfFloatRenderable, "halfFloatTexture", d.halfFloatTexture),
                   needs("floatLinear", d.floatLinear, "floatTexture", d.floatTexture),
                   needs("floatRenderable", d.floatRenderable, "floatTexture", d.floatTexture)})
      if (!r) return r;
    if (d.shadowMapSize > d.maxTextureSize)
      return error(p.keyLines.find("shadowMapSize")->second,
                   where(p) + "key 'shadowMapSize': " + std::to_string(d.shadowMapSize) +
                       " is larger than maxTextureSize " + std::to_string(d.maxTextureSize));
    return {};
  }

  Result<std::vector<DeviceProfile>> run(std::string_view text) {
    std::vector<DeviceProfile> out;
    std::optional<Pending> current;
    auto close = [&]() -> Result<void> {
      if (!current) return {};
      if (auto r = finish(*current); !r) return r;
      out.push_back(std::move(current->profile));
      current.reset();
      return {};
    };
    int lineNo = 0;
    std::size_t pos = 0;
    while (pos <= text.size()) {
      const std::size_t end = std::min(text.find('\n', pos), text.size());
      const std::string_view raw = text.substr(pos, end - pos);
      pos = end + 1;
      ++lineNo;
      const std::string_view line = trim(raw);
      if (line.empty() || line.front() == '#') {
        if (end == text.size()) break;
        continue;
      }
      if (line.front() == '[') {
        if (line.back() != ']' || line.size() < 2)
          return error(lineNo, "malformed profile header " + quoted(line) + " (expected [name])");
        const std::string_view name = trim(line.substr(1, line.size() - 2));
        if (!isWord(name))
          return error(lineNo, "bad profile name " + quoted(name) + " (expected lowercase [a-z0-9-])");
        if (auto r = close(); !r) return r.error();
        for (const DeviceProfile& seen : out)
          if (seen.name == name)
            return error(lineNo, "duplicate profile name " + quoted(name) + " (first defined at line " +
                                     std::to_string(seen.line) + ")");
        current.emplace();
        current->profile.name = std::string(name);
        current->profile.line = lineNo;
      } else {
        const std::size_t eq = line.find('=');
        if (eq == std::string_view::npos)
          return error(lineNo, (current ? where(*current) : std::string()) + "malformed line " +
                                   quoted(line) + " (expected key = value)");
        const std::string_view key = trim(line.substr(0, eq));
        const std::string_view value = trim(line.substr(eq + 1));
        if (!current) return error(lineNo, "key " + quoted(key) + " before any [profile] header");
        const Field* field = findField(key);
        if (field == nullptr) return error(lineNo, where(*current) + "unknown key " + quoted(key));
        if (auto it = current->keyLines.find(key); it != current->keyLines.end())
          return error(lineNo, where(*current) + "key " + quoted(key) + " set twice (first at line " +
                                   std::to_string(it->second) + ")");
        current->keyLines.emplace(std::string(key), lineNo);
        if (auto r = setField(*current, *field, value, lineNo); !r) return r.error();
      }
      if (end == text.size()) break;
    }
    if (auto r = close(); !r) return r.error();
    return out;
  }

 private:
  std::string_view source_;
};

// Removes `name` from the extension list when the profile takes the feature away.
void dropExtension(platform::DeviceCaps& caps, bool keep, std::initializer_list<const char*> names) {
  if (keep) return;
  for (const char* name : names)
    caps.extensions.erase(std::remove(caps.extensions.begin(), caps.extensions.end(), name),
                          caps.extensions.end());
}

}  // namespace

Result<std::vector<DeviceProfile>> parseDeviceProfiles(std::string_view text, std::string_view sourceName) {
  return Parser(sourceName).run(text);
}

std::string_view builtinProfilesText() { return embedded::kDeviceProfilesText; }

const std::vector<DeviceProfile>& builtinProfiles() {
  static const std::vector<DeviceProfile> profiles = [] {
    auto parsed = parseDeviceProfiles(embedded::kDeviceProfilesText, embedded::kDeviceProfilesName);
    if (!parsed) {
      // The file is part of the source tree and test_quality parses it; reaching this is a
      // broken build, not bad user input.
      std::fprintf(stderr, "glim: builtin device profiles: %s\n", parsed.message().c_str());
      std::abort();
    }
    return std::move(parsed).value();
  }();
  return profiles;
}

const DeviceProfile* findProfile(std::string_view name) {
  for (const DeviceProfile& p : builtinProfiles())
    if (p.name == name) return &p;
  return nullptr;
}

platform::DeviceCaps clampCaps(const platform::DeviceCaps& caps, const DeviceProfile& profile) {
  platform::DeviceCaps c = caps;
  const auto clampInt = [](int& value, int limit) { value = std::min(value, limit); };
  // Limits.
  clampInt(c.maxFragmentTextureUnits, profile.maxFragmentTextureUnits);
  clampInt(c.maxVertexTextureUnits, profile.maxVertexTextureUnits);
  clampInt(c.maxCombinedTextureUnits, profile.maxFragmentTextureUnits + profile.maxVertexTextureUnits);
  clampInt(c.maxTextureSize, profile.maxTextureSize);
  // One size limit per profile: renderbuffers and cube maps are held to it as well.
  clampInt(c.maxCubeMapTextureSize, profile.maxTextureSize);
  clampInt(c.maxRenderbufferSize, profile.maxTextureSize);
  clampInt(c.fragmentMediumpFloatBits, profile.fragmentMediumpFloatBits);

  // Fragment precision.
  if (!profile.fragmentHighp) {
    c.fragmentHighpFloat = false;
    c.fragmentHighpInt = false;
    c.fragmentHighpFloatBits = 0;
  }

  // Extension booleans and renderability.
  platform::ExtensionSupport& e = c.ext;
  e.OES_depth_texture = e.OES_depth_texture && profile.depthTexture;
  c.renderableDepthTexture = c.renderableDepthTexture && profile.depthTexture;
  e.OES_depth24 = e.OES_depth24 && profile.depth24;
  e.OES_texture_half_float = e.OES_texture_half_float && profile.halfFloatTexture;
  e.OES_texture_half_float_linear = e.OES_texture_half_float_linear && profile.halfFloatLinear;
  e.EXT_color_buffer_half_float = e.EXT_color_buffer_half_float && profile.halfFloatRenderable;
  c.renderableHalfFloat = c.renderableHalfFloat && profile.halfFloatRenderable;
  e.OES_texture_float = e.OES_texture_float && profile.floatTexture;
  e.OES_texture_float_linear = e.OES_texture_float_linear && profile.floatLinear;
  e.EXT_color_buffer_float = e.EXT_color_buffer_float && profile.floatRenderable;
  c.renderableFloat = c.renderableFloat && profile.floatRenderable;
  e.OES_standard_derivatives = e.OES_standard_derivatives && profile.standardDerivatives;
  e.EXT_shadow_samplers = e.EXT_shadow_samplers && profile.shadowSamplers;
  c.textureNpot = c.textureNpot && profile.textureNpot;

  dropExtension(c, profile.depthTexture, {"GL_OES_depth_texture", "GL_ANGLE_depth_texture"});
  dropExtension(c, profile.depth24, {"GL_OES_depth24"});
  dropExtension(c, profile.halfFloatTexture, {"GL_OES_texture_half_float"});
  dropExtension(c, profile.halfFloatLinear, {"GL_OES_texture_half_float_linear"});
  dropExtension(c, profile.halfFloatRenderable, {"GL_EXT_color_buffer_half_float"});
  dropExtension(c, profile.floatTexture, {"GL_OES_texture_float", "GL_ARB_texture_float"});
  dropExtension(c, profile.floatLinear, {"GL_OES_texture_float_linear"});
  dropExtension(c, profile.floatRenderable, {"GL_EXT_color_buffer_float"});
  dropExtension(c, profile.standardDerivatives, {"GL_OES_standard_derivatives"});
  dropExtension(c, profile.shadowSamplers, {"GL_EXT_shadow_samplers"});
  dropExtension(c, profile.textureNpot, {"GL_OES_texture_npot"});
  // No ExtensionSupport boolean: the string is the only record of explicit-LOD lookups on ES.
  dropExtension(c, profile.textureLod, {"GL_EXT_shader_texture_lod", "GL_ARB_shader_texture_lod"});
  return c;
}

int fragmentSamplersNeeded(ShadowTier tier) {
  // base colour, ORM, normal, emissive, lightmap 0, lightmap 1, environment.
  constexpr int kMaterialAndLighting = 7;
  return tier == ShadowTier::StaticOnly ? kMaterialAndLighting : kMaterialAndLighting + 1;
}

}  // namespace glim::quality
