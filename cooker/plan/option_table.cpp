#include "cooker/plan/option_table.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "cooker/pack/target_profile.h"
#include "cooker/plan/light_overrides.h"

namespace glim::cook {

namespace {

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.10g", v);
  return b;
}

bool parseLong(const std::string& s, long& out) {
  if (s.empty()) return false;
  char* end = nullptr;
  errno = 0;
  long v = std::strtol(s.c_str(), &end, 10);
  if (end == s.c_str() || *end != '\0' || errno != 0) return false;
  out = v;
  return true;
}

bool parseDouble(const std::string& s, double& out) {
  if (s.empty()) return false;
  char* end = nullptr;
  double v = std::strtod(s.c_str(), &end);
  if (end == s.c_str() || *end != '\0' || !std::isfinite(v)) return false;
  out = v;
  return true;
}

// The spec's range checks; the error is the allowed values.
Status checkInt(const BakeOptionSpec& s, const std::string& v, int& out) {
  long x = 0;
  if (!parseLong(v, x) || double(x) < s.min || double(x) > s.max) return makeError(allowedValues(s));
  out = int(x);
  return {};
}

Status checkNumber(const BakeOptionSpec& s, const std::string& v, double& out) {
  double x = 0.0;
  if (!parseDouble(v, x) || x < s.min || (s.minExclusive && x <= s.min) || x > s.max) return makeError(allowedValues(s));
  out = x;
  return {};
}

std::string intGiven(int v, int unset) { return v == unset ? "" : std::to_string(v); }
std::string numGiven(double v, double unset) { return v == unset ? "" : num(v); }

const char* samplerName(CaptureSampler s) { return s == CaptureSampler::Cube ? "cube" : "hemisphere"; }

const char* modeName(EffectMode m) { return m == EffectMode::On ? "on" : m == EffectMode::Off ? "off" : "auto"; }

std::vector<BakeOptionSpec> makeTable() {
  using O = BakeOptions;
  using S = BakeSettings;
  std::vector<BakeOptionSpec> t;
  t.push_back({"target", OptionType::Text, "ios|mac|pc[,...]", 0, 0, false, "ios|mac|pc",
               "Targets to pack. Several, comma-separated, bake the lighting once and pack each target from it "
               "(targets whose lightmap page limit gives another atlas are baked on their own); -o is then a "
               "directory that receives SCENE-TARGET.glim per target.",
               [](O& o, const std::string& v, const BakeOptionSpec&) -> Status {
                 std::vector<format::Target> ts;
                 size_t start = 0;
                 while (start <= v.size()) {
                   size_t comma = v.find(',', start);
                   std::string one = v.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
                   auto target = pack::parseTarget(one);
                   if (!target) return makeError("ios, mac or pc, or a comma-separated list of them");
                   for (format::Target x : ts)
                     if (x == *target) return makeError("ios, mac or pc, each at most once");
                   ts.push_back(*target);
                   if (comma == std::string::npos) break;
                   start = comma + 1;
                 }
                 o.targets = ts;
                 o.pack.target = ts.front();
                 return {};
               },
               [](const O& o) -> std::string {
                 std::string s;
                 for (format::Target x : o.targets) s += (s.empty() ? "" : ",") + std::string(format::targetName(x));
                 return s;
               },
               nullptr});
  t.push_back({"quality", OptionType::Choice, "draft|default|high", 0, 0, false, "draft|default|high",
               "The preset every unset option below takes its value from (docs/bake.md \"Quality presets\"). "
               "Default: default.",
               [](O& o, const std::string& v, const BakeOptionSpec& sp) -> Status {
                 if (v == "draft") o.quality = BakeQuality::Draft;
                 else if (v == "default") o.quality = BakeQuality::Default;
                 else if (v == "high") o.quality = BakeQuality::High;
                 else return makeError(allowedValues(sp));
                 return {};
               },
               [](const O& o) -> std::string { return qualityName(o.quality); },
               nullptr});
  t.push_back({"cube-res", OptionType::Int, "N", 1, 512, false, "",
               "Capture resolution: texels per cube face edge of the probes' captures, and the hemisphere "
               "sampler's rows (3N^2 rays per lightmap texel).",
               [](O& o, const std::string& v, const BakeOptionSpec& sp) { return checkInt(sp, v, o.cubeResolution); },
               [](const O& o) { return intGiven(o.cubeResolution, 0); },
               [](const S& s) { return std::to_string(s.cubeResolution); }});
  t.push_back({"sampler", OptionType::Choice, "cube|hemisphere", 0, 0, false, "cube|hemisphere",
               "How a lightmap texel's rays are chosen: one per cube-map texel above the surface, or the "
               "stratified, importance-sampled hemisphere (docs/bake.md \"Capture\").",
               [](O& o, const std::string& v, const BakeOptionSpec& sp) -> Status {
                 if (v == "cube") o.sampler = CaptureSampler::Cube;
                 else if (v == "hemisphere") o.sampler = CaptureSampler::Hemisphere;
                 else return makeError(allowedValues(sp));
                 return {};
               },
               [](const O& o) -> std::string { return o.sampler ? samplerName(*o.sampler) : ""; },
               [](const S& s) -> std::string { return samplerName(s.sampler); }});
  t.push_back({"cube-frame", OptionType::Choice, "world|normal|twist", 0, 0, false, "world|normal|twist",
               "How the cube sampler turns each texel's cube: the world's axes, +Z along the texel's normal "
               "(the horizon on texel edges, 3N^2 texels above it), or that turned about the normal by a "
               "seeded angle per texel so that the cube's aliasing becomes noise (docs/bake.md \"Cube "
               "frames\"). Only with the cube sampler.",
               [](O& o, const std::string& v, const BakeOptionSpec& sp) -> Status {
                 if (v == "world") o.cubeFrame = CubeFrame::World;
                 else if (v == "normal") o.cubeFrame = CubeFrame::Normal;
                 else if (v == "twist") o.cubeFrame = CubeFrame::Twisted;
                 else return makeError(allowedValues(sp));
                 return {};
               },
               [](const O& o) -> std::string { return o.cubeFrame ? cubeFrameName(*o.cubeFrame) : ""; },
               [](const S& s) -> std::string {
                 return s.sampler == CaptureSampler::Cube ? cubeFrameName(s.cubeFrame) : "twist (with --sampler cube or --capture gl)";
               }});
  t.push_back({"capture", OptionType::Choice, "embree|gl", 0, 0, false, "embree|gl",
               "Who captures the lightmap texels: rays through Embree on the CPU, or cube maps rendered with "
               "GL 3.3 on a headless context (a GPU where there is one, else Mesa's llvmpipe), the cube "
               "sampler at texel centres; shadow rays, metals' environments and probes stay on Embree "
               "(docs/bake.md \"GL raster capture\").",
               [](O& o, const std::string& v, const BakeOptionSpec& sp) -> Status {
                 if (v == "embree") o.capture = CaptureBackend::Embree;
                 else if (v == "gl") o.capture = CaptureBackend::Gl;
                 else return makeError(allowedValues(sp));
                 return {};
               },
               [](const O& o) -> std::string { return o.capture == CaptureBackend::Gl ? "gl" : ""; },
               [](const S& s) -> std::string { return s.capture == CaptureBackend::Gl ? "gl" : "embree"; }});
  t.push_back({"samples", OptionType::Int, "N", 1, 1 << 20, false, "",
               "Hemisphere rays per lightmap texel, rounded to 3R^2; unset: 3 x cube-res^2.",
               [](O& o, const std::string& v, const BakeOptionSpec& sp) { return checkInt(sp, v, o.hemisphereSamples); },
               [](const O& o) { return intGiven(o.hemisphereSamples, 0); },
               [](const S& s) { return std::to_string(s.raysPerPoint); }});
  t.push_back({"interpolation", OptionType::Int, "K", 0, 8, false, "",
               "Adaptive interpolation levels: capture every 2^K-th texel first, then interpolate the texels "
               "between whose neighbours agree (0: capture every texel).",
               [](O& o, const std::string& v, const BakeOptionSpec& sp) { return checkInt(sp, v, o.interpolationPasses); },
               [](const O& o) { return intGiven(o.interpolationPasses, -1); },
               [](const S& s) { return std::to_string(s.interpolationPasses); }});
  t.push_back({"interpolation-threshold", OptionType::Number, "T", 0, 10, false, "",
               "How far (relative to their L0 luma) neighbours may disagree and still be interpolated between "
               "(0: capture every texel).",
               [](O& o, const std::string& v, const BakeOptionSpec& sp) -> Status {
                 double x = 0;
                 if (Status s = checkNumber(sp, v, x); !s) return s;
                 o.interpolationThreshold = float(x);
                 return {};
               },
               [](const O& o) { return numGiven(o.interpolationThreshold, -1.0f); },
               [](const S& s) { return num(s.interpolationThreshold); }});
  t.push_back({"one-sided-interpolation", OptionType::Flag, "", 0, 0, false, "",
               "Also interpolate from pairs of neighbours at chart edges and holes (docs/bake.md \"Interpolation\").",
               [](O& o, const std::string&, const BakeOptionSpec&) -> Status { o.oneSidedInterpolation = true; return {}; },
               [](const O& o) -> std::string { return o.oneSidedInterpolation ? "on" : ""; },
               [](const S& s) -> std::string { return s.oneSidedInterpolation ? "on" : "off"; }});
  t.push_back({"linear-interpolation", OptionType::Flag, "", 0, 0, false, "",
               "Interpolate where a pair's neighbours and the two beyond them lie on a line, instead of where the "
               "pair agrees (docs/bake.md \"Adaptive interpolation\").",
               [](O& o, const std::string&, const BakeOptionSpec&) -> Status { o.linearInterpolation = true; return {}; },
               [](const O& o) -> std::string { return o.linearInterpolation ? "on" : ""; },
               [](const S& s) -> std::string { return s.linearInterpolation ? "on" : "off"; }});
  t.push_back({"adaptive-rays", OptionType::Flag, "", 0, 0, false, "",
               "Trace a quarter of a texel's rays first and the rest only where they disagree (hemisphere "
               "sampler only).",
               [](O& o, const std::string&, const BakeOptionSpec&) -> Status { o.adaptiveRays = true; return {}; },
               [](const O& o) -> std::string { return o.adaptiveRays ? "on" : ""; },
               [](const S& s) -> std::string { return s.adaptiveRays ? "on" : "off"; }});
  t.push_back({"adaptive-tolerance", OptionType::Number, "T", 0, 1, false, "",
               "--adaptive-rays: the first batch is kept when every ray is within T of the brightest.",
               [](O& o, const std::string& v, const BakeOptionSpec& sp) -> Status {
                 double x = 0;
                 if (Status s = checkNumber(sp, v, x); !s) return s;
                 o.adaptiveTolerance = float(x);
                 return {};
               },
               [](const O& o) { return numGiven(o.adaptiveTolerance, -1.0f); },
               [](const S& s) { return num(s.adaptiveTolerance); }});
  t.push_back({"bounces", OptionType::Int, "auto|N", 0, 1000, false, "auto",
               "Passes after the first; auto stops when a pass adds less than --bounce-epsilon of the "
               "accumulated energy (at most 100 passes).",
               [](O& o, const std::string& v, const BakeOptionSpec& sp) -> Status {
                 if (v == "auto") { o.bounces = -1; return {}; }
                 return checkInt(sp, v, o.bounces);
               },
               [](const O& o) { return o.bounces == -1 ? std::string() : std::to_string(o.bounces); },
               [](const S& s) { return s.bounces < 0 ? std::string("auto") : std::to_string(s.bounces); }});
  t.push_back({"bounce-epsilon", OptionType::Number, "E", 0, 0.5, true, "",
               "--bounces auto: the share of the accumulated energy below which a pass ends the bake.",
               [](O& o, const std::string& v, const BakeOptionSpec& sp) { return checkNumber(sp, v, o.autoEpsilon); },
               [](const O& o) { return numGiven(o.autoEpsilon, 0.0); },
               [](const S& s) { return num(s.autoEpsilon); }});
  t.push_back({"bounce-extrapolation", OptionType::Choice, "on|off", 0, 0, false, "on|off",
               "Add the bounces' geometric tail once the ratio of successive passes has settled, per instance "
               "and colour channel; --bounces auto then stops when the tail's error bound and what the other "
               "series would still add are below --bounce-epsilon (docs/bake.md \"Convergence of the bounces\").",
               [](O& o, const std::string& v, const BakeOptionSpec& sp) -> Status {
                 if (v == "on") o.bounceExtrapolation = true;
                 else if (v == "off") o.bounceExtrapolation = false;
                 else return makeError(allowedValues(sp));
                 return {};
               },
               [](const O& o) -> std::string { return o.bounceExtrapolation ? (*o.bounceExtrapolation ? "on" : "off") : ""; },
               [](const S& s) -> std::string { return s.bounceExtrapolation ? "on" : "off"; }});
  t.push_back({"later-pass-rays", OptionType::Number, "F", 0, 1, true, "",
               "Passes that see only reflected light (pass 2 without a sun, pass 3 on) trace F x the first "
               "pass's rays x their predicted energy relative to the brightest direct pass, at least 1/16 of "
               "them (1: every pass traces as many as the first).",
               [](O& o, const std::string& v, const BakeOptionSpec& sp) { return checkNumber(sp, v, o.laterPassRays); },
               [](const O& o) { return numGiven(o.laterPassRays, 0.0); },
               [](const S& s) { return num(s.laterPassRays); }});
  t.push_back({"texels-per-meter", OptionType::Number, "T", 0, 1e4, true, "",
               "Lightmap density, texels per metre; forces it (a node's extras.glim.texelsPerMeter still "
               "decides for its instances). Unset: the density that fills --lightmap-budget (docs/bake.md "
               "\"Density and probes\").",
               [](O& o, const std::string& v, const BakeOptionSpec& sp) -> Status {
                 double x = 0;
                 if (Status s = checkNumber(sp, v, x); !s) return s;
                 o.texelsPerMeter = float(x);
                 return {};
               },
               [](const O& o) { return numGiven(o.texelsPerMeter, 0.0f); },
               nullptr});
  t.push_back({"lightmap-budget", OptionType::Number, "TEXELS", 16, 1e9, false, "",
               "Valid lightmap texels to aim for: the density is searched (on the packed atlas's texel "
               "count) for the largest one that stays within it, after the lightmap-or-probes policy at that "
               "density. Unset: the scene's extras.glim.texelsPerMeter when it has one, else the target's "
               "default budget (ios 262144, mac and pc 1048576: one page of 512^2 / 1024^2; with several "
               "targets the smallest).",
               [](O& o, const std::string& v, const BakeOptionSpec& sp) { return checkNumber(sp, v, o.lightmapBudget); },
               [](const O& o) { return numGiven(o.lightmapBudget, 0.0); },
               nullptr});
  t.push_back({"shadow-map-res", OptionType::Int, "N", 16, 16384, false, "",
               "Texels per side of the sun's whole-level shadow map that the distance field and the probes' "
               "sun visibility are tested against.",
               [](O& o, const std::string& v, const BakeOptionSpec& sp) { return checkInt(sp, v, o.shadowMapResolution); },
               [](const O& o) { return intGiven(o.shadowMapResolution, 0); },
               [](const S& s) { return std::to_string(s.shadowMapResolution); }});
  t.push_back({"static-shadow", OptionType::Choice, "map|rays", 0, 0, false, "map|rays",
               "How the distance field's texels see the sun: through the shadow map, or by Embree rays (the "
               "reference mode; slower).",
               [](O& o, const std::string& v, const BakeOptionSpec& sp) -> Status {
                 if (v == "map") o.staticShadowRays = false;
                 else if (v == "rays") o.staticShadowRays = true;
                 else return makeError(allowedValues(sp));
                 return {};
               },
               [](const O& o) -> std::string { return o.staticShadowRays ? "rays" : ""; },
               [](const S& s) -> std::string { return s.staticShadowRays ? "rays" : "map"; }});
  t.push_back({"instancing", OptionType::Choice, "on|off", 0, 0, false, "on|off",
               "Trace a mesh that several static instances place (one of 256 triangles or more) as one shared "
               "ray-tracing sub-scene under each instance's transform, or (off) copy every instance's triangles "
               "into one world-space scene; the results differ by float rounding (docs/bake.md \"Scaling\"). "
               "Default: on.",
               [](O& o, const std::string& v, const BakeOptionSpec& sp) -> Status {
                 if (v == "on") o.instancing = true;
                 else if (v == "off") o.instancing = false;
                 else return makeError(allowedValues(sp));
                 return {};
               },
               [](const O& o) -> std::string { return o.instancing ? "" : "off"; },
               nullptr});
  t.push_back({"probe-spacing", OptionType::Number, "M", 0, 1000, true, "",
               "Metres between probes: of the default volume around probe-lit and dynamic content and, when "
               "given, of the volumes in extras.glim.probes too. Unset: the default volume's spacing comes "
               "from its size and --probe-budget.",
               [](O& o, const std::string& v, const BakeOptionSpec& sp) -> Status {
                 double x = 0;
                 if (Status s = checkNumber(sp, v, x); !s) return s;
                 o.probeSpacing = float(x);
                 return {};
               },
               [](const O& o) { return numGiven(o.probeSpacing, 0.0f); },
               [](const S& s) { return s.probeSpacing > 0.0f ? num(s.probeSpacing) : std::string("auto"); }});
  t.push_back({"probe-budget", OptionType::Int, "N", 1, 262144, false, "",
               "The most probes of the default volume: its spacing is the smallest (at least 0.1 m) whose "
               "lattice over the probe-lit and dynamic content's bounds, half a spacing beyond them, has at "
               "most N probes.",
               [](O& o, const std::string& v, const BakeOptionSpec& sp) { return checkInt(sp, v, o.probeBudget); },
               [](const O& o) { return intGiven(o.probeBudget, 0); },
               [](const S& s) { return std::to_string(s.probeBudget); }});
  t.push_back({"sky", OptionType::Text, "R,G,B|FILE", 0, 0, false, "",
               "Replace the scene's sky: a constant linear radiance, or an equirectangular HDR/EXR image (read "
               "with OpenImageIO) for the bake, the probes and the prefiltered sky. A scene with no light at all "
               "gets a constant 0.5 sky and a warning.",
               [](O& o, const std::string& v, const BakeOptionSpec&) -> Status {
                 if (std::string why = checkSkyOption(v); !why.empty()) return makeError(why);
                 o.sky = v;
                 return {};
               },
               [](const O& o) { return o.sky; },
               nullptr});
  t.push_back({"sun", OptionType::Text, "AZIMUTH,ELEVATION[,R,G,B]", 0, 0, false, "",
               "Replace the scene's directional light: azimuth in degrees from north (-Z) towards east (+X), "
               "elevation above the horizon in [0, 90], and a linear irradiance per channel (default the sample "
               "level's sun, 12 x (1, 0.93, 0.82)).",
               [](O& o, const std::string& v, const BakeOptionSpec&) -> Status {
                 if (std::string why = checkSunOption(v); !why.empty()) return makeError(why);
                 o.sun = v;
                 return {};
               },
               [](const O& o) { return o.sun; },
               nullptr});
  t.push_back({"unwrap", OptionType::Choice, "auto|always|never", 0, 0, false, "auto|always|never",
               "Which static meshes get generated lightmap UVs: auto, those without TEXCOORD_1 or whose "
               "TEXCOORD_1 overlaps itself (a mesh's extras.glim.unwrap true or false decides for it); always, "
               "every lightmapped one; never, none (docs/bake.md \"Unwrap\").",
               [](O& o, const std::string& v, const BakeOptionSpec& sp) -> Status {
                 if (v == "auto") o.unwrap = UnwrapMode::Auto;
                 else if (v == "always") o.unwrap = UnwrapMode::Always;
                 else if (v == "never") o.unwrap = UnwrapMode::Never;
                 else return makeError(allowedValues(sp));
                 return {};
               },
               [](const O& o) -> std::string { return o.unwrap == UnwrapMode::Auto ? "" : unwrapModeName(o.unwrap); },
               [](const S& s) -> std::string { return unwrapModeName(s.unwrap); }});
  t.push_back({"lightmap-min-texels", OptionType::Number, "N", 0, 1e6, false, "",
               "A static instance whose surface would cover fewer lightmap texels than N at the density is lit "
               "by the probes instead (0: no limit; extras.glim.lightmap true overrides; docs/bake.md \"Lightmap "
               "or probes\").",
               [](O& o, const std::string& v, const BakeOptionSpec& sp) { return checkNumber(sp, v, o.lightmapMinTexels); },
               [](const O& o) { return numGiven(o.lightmapMinTexels, -1.0); },
               [](const S& s) { return num(s.lightmapMinTexels); }});
  t.push_back({"lightmap-min-width", OptionType::Number, "W", 0, 1e4, false, "",
               "A static instance narrower than W texels across its second-longest axis (a pole, a cable, a "
               "rail) is lit by the probes instead (0: no limit; extras.glim.lightmap true overrides).",
               [](O& o, const std::string& v, const BakeOptionSpec& sp) { return checkNumber(sp, v, o.lightmapMinWidth); },
               [](const O& o) { return numGiven(o.lightmapMinWidth, -1.0); },
               [](const S& s) { return num(s.lightmapMinWidth); }});
  // Seams (docs/bake.md "Seams").
  t.push_back({"seam-stitch", OptionType::Choice, "on|off", 0, 0, false, "on|off",
               "Stitch chart seams: where a smooth surface is cut into two lightmap charts, the texels on both "
               "sides are solved by least squares (after the radiosity, and again in the encoded codes) so that "
               "the two lookups of a seam point agree and no seam shows; hard edges are left alone "
               "(docs/bake.md \"Seams\").",
               [](O& o, const std::string& v, const BakeOptionSpec& sp) -> Status {
                 if (v == "on") o.seamStitch = true;
                 else if (v == "off") o.seamStitch = false;
                 else return makeError(allowedValues(sp));
                 return {};
               },
               [](const O& o) -> std::string { return o.seamStitch ? "" : "off"; },
               [](const S& s) -> std::string { return s.seamStitch ? "on" : "off"; }});
  t.push_back({"effect", OptionType::List, "NAME=auto|on|off", 0, 0, false, "",
               "Force an effect on or off whatever the scene calls for (repeatable). NAME: emissive-pass, "
               "direct-light, bounces, lightmap, static-shadow, probes, skin, environment.",
               [](O& o, const std::string& v, const BakeOptionSpec&) -> Status {
                 const size_t eq = v.find('=');
                 const std::string name = v.substr(0, eq);
                 const std::string mode = eq == std::string::npos ? "" : v.substr(eq + 1);
                 auto e = parseEffect(name);
                 if (!e || *e == Effect::Metals || *e == Effect::DynamicShadow)
                   return makeError("NAME=auto|on|off with NAME one of emissive-pass, direct-light, bounces, lightmap, "
                                    "static-shadow, probes, skin, environment (got '" + name + "')");
                 if (mode == "auto") o.effects[size_t(*e)] = EffectMode::Auto;
                 else if (mode == "on") o.effects[size_t(*e)] = EffectMode::On;
                 else if (mode == "off") o.effects[size_t(*e)] = EffectMode::Off;
                 else return makeError(name + "=auto, " + name + "=on or " + name + "=off (got '" + v + "')");
                 return {};
               },
               [](const O& o) -> std::string {
                 std::string s;
                 for (size_t i = 0; i < kEffectCount; ++i)
                   if (o.effects[i] != EffectMode::Auto)
                     s += (s.empty() ? "" : ",") + std::string(effectName(Effect(i))) + "=" + modeName(o.effects[i]);
                 return s;
               },
               nullptr});
  t.push_back({"seed", OptionType::Int, "N", 1, 2147483647, false, "",
               "Seed of the captures' sample patterns (hemisphere jitter, cube jitter): another seed gives "
               "independent noise, the same seed the same bytes.",
               [](O& o, const std::string& v, const BakeOptionSpec& sp) -> Status {
                 int x = 0;
                 if (Status s = checkInt(sp, v, x); !s) return s;
                 o.seed = uint32_t(x);
                 return {};
               },
               [](const O& o) { return o.seed == 1 ? std::string() : std::to_string(o.seed); },
               [](const S& s) { return std::to_string(s.seed); }});
  t.push_back({"threads", OptionType::Int, "N", 1, 4096, false, "",
               "Worker threads; unset: all cores. The output does not depend on it.",
               [](O& o, const std::string& v, const BakeOptionSpec& sp) { return checkInt(sp, v, o.threads); },
               [](const O& o) { return intGiven(o.threads, 0); },
               nullptr});
  t.push_back({"dump", OptionType::Text, "DIR", 0, 0, false, "",
               "Write the bake's intermediate images (EXR/PNG per lightmap page, probes.csv) into DIR "
               "(docs/bake.md \"--dump DIR\").",
               [](O& o, const std::string& v, const BakeOptionSpec&) -> Status {
                 if (v.empty()) return makeError("a directory");
                 o.dumpDir = v;
                 return {};
               },
               [](const O& o) { return o.dumpDir; },
               nullptr});
  t.push_back({"work-dir", OptionType::Text, "DIR", 0, 0, false, "",
               "Bake through the distributed protocol in DIR (docs/distributed.md): every step's results are "
               "kept there, a bake that was killed goes on from them (--resume), and a bake run again redoes only "
               "the steps whose inputs changed. The levels are the same bytes as without it.",
               [](O& o, const std::string& v, const BakeOptionSpec&) -> Status {
                 if (v.empty()) return makeError("a directory");
                 o.workDir = v;
                 return {};
               },
               [](const O& o) { return o.workDir; },
               nullptr});
  t.push_back({"shards", OptionType::Int, "N", 1, 1024, false, "",
               "With --work-dir: split every capture step into N shards, each run by a worker process of its "
               "own on this machine (Slurm and Kubernetes run the same steps: docs/distributed.md).",
               [](O& o, const std::string& v, const BakeOptionSpec& sp) { return checkInt(sp, v, o.shards); },
               [](const O& o) { return intGiven(o.shards, 0); },
               nullptr});
  t.push_back({"resume", OptionType::Flag, "", 0, 0, false, "",
               "With --work-dir: continue the bake in DIR after its driver was killed; refused when DIR holds "
               "another bake (other scene, outputs or options).",
               [](O& o, const std::string&, const BakeOptionSpec&) -> Status { o.resume = true; return {}; },
               [](const O& o) -> std::string { return o.resume ? "on" : ""; },
               nullptr});
  return t;
}

// Word-wraps `text` to `width` columns with `indent` spaces before every line.
std::string wrap(const std::string& text, size_t indent, size_t width) {
  std::string out, line;
  size_t i = 0;
  auto flush = [&] {
    out += std::string(indent, ' ') + line + "\n";
    line.clear();
  };
  while (i < text.size()) {
    size_t j = text.find(' ', i);
    if (j == std::string::npos) j = text.size();
    std::string word = text.substr(i, j - i);
    if (!line.empty() && indent + line.size() + 1 + word.size() > width) flush();
    line += (line.empty() ? "" : " ") + word;
    i = j + 1;
  }
  if (!line.empty()) flush();
  return out;
}

}  // namespace

const std::vector<BakeOptionSpec>& bakeOptionTable() {
  static const std::vector<BakeOptionSpec> table = makeTable();
  return table;
}

const BakeOptionSpec* findBakeOption(std::string_view name) {
  if (name.substr(0, 2) == "--") name.remove_prefix(2);
  for (const BakeOptionSpec& s : bakeOptionTable())
    if (s.name == name) return &s;
  return nullptr;
}

std::string allowedValues(const BakeOptionSpec& s) {
  auto choices = [&](std::string_view c) {
    std::string out;
    std::vector<std::string> words;
    size_t i = 0;
    while (i <= c.size()) {
      size_t j = c.find('|', i);
      if (j == std::string_view::npos) j = c.size();
      words.emplace_back(c.substr(i, j - i));
      i = j + 1;
    }
    for (size_t k = 0; k < words.size(); ++k)
      out += (k == 0 ? "" : k + 1 == words.size() ? " or " : ", ") + words[k];
    return out;
  };
  switch (s.type) {
    case OptionType::Int:
      return (s.choices.empty() ? "" : choices(s.choices) + " or ") + "an integer in [" + num(s.min) + ", " +
             num(s.max) + "]";
    case OptionType::Number:
      return std::string("a number in ") + (s.minExclusive ? "(" : "[") + num(s.min) + ", " + num(s.max) + "]";
    case OptionType::Choice: return choices(s.choices);
    case OptionType::Flag: return "no value";
    case OptionType::Text: return std::string(s.metavar);
    case OptionType::List: return std::string(s.metavar);
  }
  return "";
}

Status applyBakeOption(BakeOptions& options, const BakeOptionSpec& spec, const std::string& value) {
  Status st = spec.set(options, value, spec);
  if (!st) return makeError("--" + std::string(spec.name) + " must be " + st.message() + ", got '" + value + "'");
  return {};
}

Status validateBakeOptions(const BakeOptions& options) {
  for (const BakeOptionSpec& spec : bakeOptionTable()) {
    if (spec.type != OptionType::Int && spec.type != OptionType::Number) continue;
    const std::string given = spec.given(options);
    if (given.empty() || given == spec.choices) continue;
    BakeOptions scratch;
    if (Status s = applyBakeOption(scratch, spec, given); !s) return s;
  }
  if (options.texelsPerMeter > 0.0f && options.lightmapBudget > 0.0)
    return makeError("--texels-per-meter and --lightmap-budget both decide the lightmap density: give one of them");
  if (options.adaptiveRays && options.sampler && *options.sampler != CaptureSampler::Hemisphere)
    return makeError("--adaptive-rays needs the hemisphere sampler (--sampler hemisphere)");
  if (options.cubeFrame && resolveSettings(options).sampler != CaptureSampler::Cube)
    return makeError("--cube-frame turns the cube sampler's cubes: this bake uses the hemisphere sampler (add --sampler cube "
                     "or --capture gl)");
  if (options.capture == CaptureBackend::Gl) {
    if (options.sampler && *options.sampler == CaptureSampler::Hemisphere)
      return makeError("--capture gl renders cube texels: --sampler hemisphere needs --capture embree");
    if (options.hemisphereSamples > 0) return makeError("--capture gl renders cube texels: --samples needs --capture embree");
    if (options.adaptiveRays) return makeError("--capture gl renders every cube texel: --adaptive-rays needs --capture embree");
  }
  return {};
}

std::string bakeOptionsHelp(int width) {
  std::string out;
  BakeSettings preset[3];
  for (int q = 0; q < 3; ++q) {
    BakeOptions o;
    o.quality = BakeQuality(q);
    preset[q] = resolveSettings(o);
  }
  for (const BakeOptionSpec& s : bakeOptionTable()) {
    out += "  --" + std::string(s.name) + (s.metavar.empty() ? "" : " " + std::string(s.metavar)) + "\n";
    std::string text(s.help);
    if (s.resolved) {
      const std::string d = s.resolved(preset[0]), m = s.resolved(preset[1]), h = s.resolved(preset[2]);
      text += (d == m && m == h) ? " Default: " + d + "." : " Default: draft " + d + ", default " + m + ", high " + h + ".";
    } else if (s.type == OptionType::Flag) {
      text += " Default: off.";
    }
    if (s.type != OptionType::Flag && s.type != OptionType::Text) text += " Allowed: " + allowedValues(s) + ".";
    out += wrap(text, 6, size_t(width));
  }
  return out;
}

Status parseBakeArgs(int argc, char** argv, int first, BakeOptions& options, std::vector<std::string>& rest,
                     const std::vector<std::string>& ownWithValue, const std::vector<std::string>& ownFlags) {
  auto member = [](const std::vector<std::string>& v, const std::string& a) {
    for (const std::string& x : v)
      if (x == a) return true;
    return false;
  };
  for (int i = first; i < argc; ++i) {
    const std::string a = argv[i];
    if (member(ownWithValue, a)) {
      if (i + 1 >= argc) return makeError(a + " needs a value");
      rest.push_back(a);
      rest.push_back(argv[++i]);
      continue;
    }
    if (member(ownFlags, a) || a.size() < 2 || a[0] != '-' || a == "-") {
      rest.push_back(a);
      continue;
    }
    const BakeOptionSpec* spec = a.size() > 2 && a[1] == '-' ? findBakeOption(a) : nullptr;
    if (!spec) return makeError("unknown option " + a);
    std::string value;
    if (spec->type != OptionType::Flag) {
      if (i + 1 >= argc) return makeError(a + " needs a value: " + allowedValues(*spec));
      value = argv[++i];
    }
    if (Status s = applyBakeOption(options, *spec, value); !s) return s;
  }
  return {};
}

}  // namespace glim::cook
