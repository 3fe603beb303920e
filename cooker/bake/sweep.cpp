#include "cooker/bake/sweep.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>

#include "cooker/bake/bake_level.h"
#include "cooker/capture/embree_capture.h"
#include "cooker/pack/write_level_file.h"
#include "cooker/plan/option_table.h"
#include "runtime/format/crc32.h"
#include "runtime/math/lightmap_codec.h"
#include "runtime/math/probe_sampling.h"
#include "runtime/math/static_shadow.h"

namespace glim::cook {

namespace {

constexpr char kMagic[8] = {'G', 'L', 'I', 'M', 'S', 'W', 'R', 'F'};
constexpr uint32_t kVersion = 2;  // 2: covered texels only
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

float luma(const glm::vec3& c) { return 0.2126f * c.r + 0.7152f * c.g + 0.0722f * c.b; }

const glm::vec3 kAxes[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};

uint64_t fnv(const void* data, size_t n, uint64_t h = 1469598103934665603ull) {
  const auto* p = static_cast<const uint8_t*>(data);
  for (size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 1099511628211ull;
  return h;
}

std::string hex(uint64_t v) {
  char b[20];
  std::snprintf(b, sizeof b, "%016llx", static_cast<unsigned long long>(v));
  return b;
}

// The lightmap UV of a texel's surface point.
glm::vec2 texelUv1(const Scene& scene, const LightmapTexel& t) {
  const Primitive& p = scene.meshes[size_t(scene.instances[size_t(t.instance)].mesh)].primitives[size_t(t.primitive)];
  const uint32_t* idx = &p.indices[size_t(t.triangle) * 3];
  return p.uv1[idx[0]] * t.barycentric.x + p.uv1[idx[1]] * t.barycentric.y + p.uv1[idx[2]] * t.barycentric.z;
}

// Bilinear lookup of a per-texel value at a page UV, over the texels where `valid` is set.
template <typename T, typename Valid>
bool bilinear(int size, const glm::vec2& uv, const Valid& valid, const std::function<T(size_t)>& value, T& out) {
  const glm::vec2 p = uv * float(size) - 0.5f;
  const int x0 = int(std::floor(p.x)), y0 = int(std::floor(p.y));
  const float fx = p.x - float(x0), fy = p.y - float(y0);
  T sum{};
  float w = 0.0f;
  for (int dy = 0; dy < 2; ++dy)
    for (int dx = 0; dx < 2; ++dx) {
      const int x = std::clamp(x0 + dx, 0, size - 1), y = std::clamp(y0 + dy, 0, size - 1);
      const size_t i = size_t(y) * size_t(size) + size_t(x);
      if (!valid(i)) continue;
      const float wi = (dx ? fx : 1.0f - fx) * (dy ? fy : 1.0f - fy);
      if (wi <= 0.0f) continue;
      sum = sum + value(i) * wi;
      w += wi;
    }
  if (w <= 0.0f) return false;
  out = sum * (1.0f / w);
  return true;
}

struct Metrics {
  double rmse = kNaN, max = kNaN, shadowEdge = kNaN, probeRmse = kNaN;
  size_t missing = 0;  // reference texels the setting has no value for
};

Metrics compare(const ReferenceBake& ref, const format::Level& level, const BakeDetail& d,
                bool encoded8) {
  Metrics m;
  double meanRef = 0.0, se = 0.0, maxErr = 0.0;
  size_t n = 0, mismatched = 0, edges = 0, dfCompared = 0;
  const int size = d.atlas.pageSize;
  for (const ReferenceBake::Texel& t : ref.texels) {
    if (t.instance < 0 || size_t(t.instance) >= d.atlas.entryOfInstance.size()) { ++m.missing; continue; }
    const int e = d.atlas.entryOfInstance[size_t(t.instance)];
    if (e < 0) { ++m.missing; continue; }
    const AtlasEntry& entry = d.atlas.entries[size_t(e)];
    const glm::vec2 uv = t.uv1 * entry.scale + entry.offset;
    const size_t pg = size_t(entry.page);
    float value = 0.0f;
    bool ok = false;
    if (encoded8) {
      const format::LightmapPage& page = level.lightmapPages[pg];
      ok = bilinear<float>(size, uv, [&](size_t i) { return d.lighting.valid[pg][i] != 0; },
                           [&](size_t i) {
                             math::LightmapTexel8 t8;
                             std::memcpy(t8.a.data(), &page.image0[i * 4], 4);
                             std::memcpy(t8.b.data(), &page.image1[i * 4], 4);
                             return luma(math::lightmapIrradiance(math::decodeLightmapTexel(t8, level.meta.lumaMax), t.normal));
                           },
                           value);
    } else {
      ok = bilinear<float>(size, uv, [&](size_t i) { return d.lighting.valid[pg][i] != 0; },
                           [&](size_t i) {
                             return luma(glm::max(math::shIrradiance(d.lighting.sh[pg][i], t.normal), glm::vec3(0.0f)));
                           },
                           value);
    }
    if (!ok) { ++m.missing; continue; }
    const double diff = double(value) - double(t.luma);
    meanRef += t.luma;
    se += diff * diff;
    maxErr = std::max(maxErr, std::abs(diff));
    ++n;
    if (t.df >= 0.0f && d.distanceField) {
      float df = 0.0f;
      const auto& dfPage = d.distanceField->pages[pg];
      if (bilinear<float>(size, uv, [&](size_t i) { return d.lighting.valid[pg][i] != 0; },
                          [&](size_t i) { return float(dfPage[i]) / 255.0f; }, df)) {
        ++dfCompared;
        mismatched += (df >= math::kStaticShadowEdge) != (t.df >= math::kStaticShadowEdge);
      }
      edges += t.edge;
    }
  }
  if (n > 0 && meanRef > 0.0) {
    meanRef /= double(n);
    m.rmse = std::sqrt(se / double(n)) / meanRef;
    m.max = maxErr / meanRef;
  }
  if (dfCompared > 0 && edges > 0) m.shadowEdge = double(mismatched) / double(edges);
  if (!ref.probes.empty() && !level.probeGrids.empty()) {
    double pse = 0.0, pmean = 0.0;
    size_t pn = 0;
    for (const ReferenceBake::ProbePoint& p : ref.probes) {
      const math::ProbeSample s = math::sampleProbes(level.probeGrids, p.position);
      for (int a = 0; a < 6; ++a) {
        const double v = luma(glm::max(math::shIrradiance(s.sh, kAxes[a]), glm::vec3(0.0f)));
        pse += (v - p.luma[a]) * (v - p.luma[a]);
        pmean += p.luma[a];
        ++pn;
      }
    }
    if (pn > 0 && pmean > 0.0) m.probeRmse = std::sqrt(pse / double(pn)) / (pmean / double(pn));
  }
  return m;
}

template <typename T>
void put(std::vector<uint8_t>& b, const T& v) {
  const auto* p = reinterpret_cast<const uint8_t*>(&v);
  b.insert(b.end(), p, p + sizeof(T));
}

template <typename T>
bool get(const std::vector<uint8_t>& b, size_t& at, T& v) {
  if (at + sizeof(T) > b.size()) return false;
  std::memcpy(&v, &b[at], sizeof(T));
  at += sizeof(T);
  return true;
}

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", v);
  return b;
}

}  // namespace

BakeOptions referenceOptions(const BakeOptions& base, int cubeRes) {
  BakeOptions o = base;
  o.quality = BakeQuality::High;
  o.cubeResolution = cubeRes;
  o.sampler = CaptureSampler::Hemisphere;
  o.hemisphereSamples = 0;
  o.interpolationPasses = 0;
  o.interpolationThreshold = 0.0f;
  o.oneSidedInterpolation = false;
  o.linearInterpolation = false;
  o.adaptiveRays = false;
  if (o.bounces < 0) o.autoEpsilon = 1e-5;  // an explicit bounce count (--bounces 0: sky visibility) is kept
  o.staticShadowRays = true;
  // Its own sample patterns: a setting at the reference's resolution must not share its rays
  // (the same noise would cancel in the difference).
  o.seed = base.seed + 1000003u;
  o.dumpDir.clear();
  o.targets.clear();
  return o;
}

Result<ReferenceBake> bakeReference(const Scene& scene, const BakeOptions& options, const std::string& key) {
  ReferenceBake ref;
  ref.key = key;
  BakeReport report;
  BakeDetail d;
  const auto t0 = std::chrono::steady_clock::now();
  auto level = bakeLevel(scene, options, report, &d);
  if (!level) return makeError("reference bake: " + level.message());
  ref.rays = report.rays;
  const int size = d.atlas.pageSize;
  for (size_t pg = 0; pg < d.texels.pages.size(); ++pg) {
    const TexelPage& page = d.texels.pages[pg];
    auto lit = [&](size_t i) { return d.distanceField->pages[pg][i] >= uint8_t(128); };
    for (size_t i = 0; i < page.texels.size(); ++i) {
      const LightmapTexel& t = page.texels[i];
      // Covered texels only: their surface point is the texel's centre, so a setting with the
      // same atlas is compared texel for texel. A conservative texel's point is the nearest one
      // on its triangle, off its centre: looking it up would measure the lookup, not the bake.
      if (t.state != TexelState::Covered) continue;
      ReferenceBake::Texel r;
      r.instance = t.instance;
      r.uv1 = texelUv1(scene, t);
      r.normal = t.normal;
      r.luma = luma(glm::max(math::shIrradiance(d.lighting.sh[pg][i], t.normal), glm::vec3(0.0f)));
      if (d.distanceField) {
        r.df = float(d.distanceField->pages[pg][i]) / 255.0f;
        const int x = int(i % size_t(size)), y = int(i / size_t(size));
        const int nx[4] = {x - 1, x + 1, x, x}, ny[4] = {y, y, y - 1, y + 1};
        for (int k = 0; k < 4; ++k) {
          if (nx[k] < 0 || ny[k] < 0 || nx[k] >= size || ny[k] >= size) continue;
          const size_t j = size_t(ny[k]) * size_t(size) + size_t(nx[k]);
          if (page.texels[j].valid() && page.texels[j].instance == t.instance && lit(j) != lit(i)) r.edge = 1;
        }
      }
      ref.texels.push_back(r);
    }
  }
  // Held-out probe points: the reference grid's cell centres (at most 512, evenly picked),
  // captured with the reference's final lighting.
  std::vector<CapturePoint> points;
  for (const format::ProbeGrid& g : d.probeGrids) {
    for (uint32_t z = 0; z + 1 < std::max(g.counts[2], 2u); ++z)
      for (uint32_t y = 0; y + 1 < std::max(g.counts[1], 2u); ++y)
        for (uint32_t x = 0; x + 1 < std::max(g.counts[0], 2u); ++x) {
          CapturePoint p;
          p.position = glm::vec3(g.origin[0], g.origin[1], g.origin[2]) +
                       (glm::vec3(float(x), float(y), float(z)) + 0.5f) * glm::vec3(g.spacing[0], g.spacing[1], g.spacing[2]);
          p.fullSphere = true;
          points.push_back(p);
        }
  }
  if (points.size() > 512) {
    std::vector<CapturePoint> picked;
    for (size_t i = 0; i < 512; ++i) picked.push_back(points[i * points.size() / 512]);
    points = std::move(picked);
  }
  for (size_t i = 0; i < points.size(); ++i) points[i].sampleKey = i;
  if (!points.empty()) {
    auto capture = makeEmbreeCapture(scene);
    if (!capture) return makeError("reference bake: " + capture.message());
    CaptureOptions co;
    co.cubeResolution = std::max(32, options.cubeResolution / 2);
    co.jitter = true;
    co.threads = options.threads;
    co.normalOffset = defaultNormalOffset(scene);
    CaptureResult r = (*capture)->capture(points, finalRadiance(scene, d.atlas, d.lighting), co);
    ref.rays += r.stats.rays;
    for (size_t i = 0; i < points.size(); ++i) {
      if (r.backFaceFraction[i] > 0.1f) continue;  // inside geometry: no probe is meant to be there
      ReferenceBake::ProbePoint p;
      p.position = points[i].position;
      for (int a = 0; a < 6; ++a) p.luma[a] = luma(glm::max(math::shIrradiance(r.sh[i], kAxes[a]), glm::vec3(0.0f)));
      ref.probes.push_back(p);
    }
  }
  ref.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return ref;
}

Status saveReference(const ReferenceBake& ref, const std::string& path) {
  std::vector<uint8_t> b(kMagic, kMagic + 8);
  put(b, kVersion);
  put(b, uint32_t(ref.key.size()));
  b.insert(b.end(), ref.key.begin(), ref.key.end());
  put(b, ref.seconds);
  put(b, ref.rays);
  put(b, uint64_t(ref.texels.size()));
  for (const auto& t : ref.texels) {
    put(b, int32_t(t.instance));
    put(b, t.uv1);
    put(b, t.normal);
    put(b, t.luma);
    put(b, t.df);
    put(b, t.edge);
  }
  put(b, uint64_t(ref.probes.size()));
  for (const auto& p : ref.probes) {
    put(b, p.position);
    for (float l : p.luma) put(b, l);
  }
  put(b, format::crc32(b.data(), b.size()));
  return pack::writeFileAtomically(path, b);
}

Result<ReferenceBake> loadReference(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return makeError(path + ": cannot open the reference");
  std::vector<uint8_t> b((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  auto bad = [&](const std::string& what) { return makeError(path + ": not a glim sweep reference: " + what); };
  if (b.size() < 8 + 4 + 4 || std::memcmp(b.data(), kMagic, 8) != 0) return bad("wrong magic");
  uint32_t crc = 0;
  std::memcpy(&crc, &b[b.size() - 4], 4);
  if (crc != format::crc32(b.data(), b.size() - 4)) return bad("checksum mismatch (truncated or corrupted)");
  b.resize(b.size() - 4);
  size_t at = 8;
  uint32_t version = 0, keyLen = 0;
  get(b, at, version);
  if (version != kVersion) return bad("version " + std::to_string(version) + ", this glimcook reads " + std::to_string(kVersion));
  ReferenceBake ref;
  if (!get(b, at, keyLen) || at + keyLen > b.size()) return bad("truncated key");
  ref.key.assign(reinterpret_cast<const char*>(&b[at]), keyLen);
  at += keyLen;
  uint64_t count = 0;
  if (!get(b, at, ref.seconds) || !get(b, at, ref.rays) || !get(b, at, count) || count > b.size()) return bad("truncated header");
  ref.texels.resize(size_t(count));
  for (auto& t : ref.texels) {
    int32_t inst = 0;
    if (!get(b, at, inst) || !get(b, at, t.uv1) || !get(b, at, t.normal) || !get(b, at, t.luma) || !get(b, at, t.df) ||
        !get(b, at, t.edge))
      return bad("truncated texels");
    t.instance = inst;
  }
  if (!get(b, at, count) || count > b.size()) return bad("truncated probe count");
  ref.probes.resize(size_t(count));
  for (auto& p : ref.probes) {
    if (!get(b, at, p.position)) return bad("truncated probes");
    for (float& l : p.luma)
      if (!get(b, at, l)) return bad("truncated probes");
  }
  if (at != b.size()) return bad("trailing bytes");
  return ref;
}

Result<std::string> sceneContentKey(const std::string& scenePath) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path file(scenePath);
  std::vector<fs::path> files = {file};
  for (const auto& e : fs::directory_iterator(file.parent_path().empty() ? fs::path(".") : file.parent_path(), ec)) {
    const std::string ext = e.path().extension().string();
    if (e.path() != file && (ext == ".bin" || ext == ".png" || ext == ".jpg" || ext == ".hdr" || ext == ".exr"))
      files.push_back(e.path());
  }
  std::sort(files.begin() + 1, files.end());
  uint64_t h = 1469598103934665603ull;
  for (const fs::path& p : files) {
    std::ifstream in(p, std::ios::binary);
    if (!in) return makeError(p.string() + ": cannot read");
    std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::string name = p.filename().string();
    h = fnv(name.data(), name.size(), h);
    h = fnv(bytes.data(), bytes.size(), h);
  }
  return hex(h);
}

Result<SweepResult> runSweep(const Scene& scene, const SweepOptions& options) {
  auto say = [&](const std::string& l) { if (options.progress) options.progress(l); };
  // Every knob names a table option (or encoding) and every value parses, before any bake.
  for (const SweepKnob& k : options.knobs) {
    if (k.values.empty()) return makeError("--vary " + k.name + ": no values");
    if (k.name == "encoding") {
      for (const std::string& v : k.values)
        if (v != "float" && v != "8bit") return makeError("--vary encoding: values must be float or 8bit, got '" + v + "'");
      continue;
    }
    const BakeOptionSpec* spec = findBakeOption(k.name);
    if (!spec || spec->type == OptionType::Text || spec->type == OptionType::List)
      return makeError("--vary " + k.name + ": not a knob (a numeric or choice bake option, a flag, or encoding)");
    for (const std::string& v : k.values) {
      BakeOptions scratch = options.base;
      if (spec->type == OptionType::Flag) {
        if (v != "on" && v != "off") return makeError("--vary " + k.name + ": a flag takes on or off, got '" + v + "'");
      } else if (Status s = applyBakeOption(scratch, *spec, v); !s) {
        return makeError("--vary: " + s.message());
      }
    }
  }
  size_t settings = 1;
  for (const SweepKnob& k : options.knobs) settings *= k.values.size();
  if (settings > 256) return makeError("--vary: " + std::to_string(settings) + " settings; at most 256");

  std::error_code ec;
  std::filesystem::create_directories(options.outDir, ec);
  if (ec) return makeError(options.outDir + ": cannot create: " + ec.message());

  SweepResult out;
  BakeOptions refOptions = referenceOptions(options.base, options.referenceCubeRes);
  // Varied densities are measured against a reference at the finest of them: a coarse setting's
  // blur is then part of its error, and a fine one is not penalised for detail the reference lacks.
  for (const SweepKnob& k : options.knobs)
    if (k.name == "texels-per-meter")
      for (const std::string& v : k.values) {
        BakeOptions scratch;
        if (applyBakeOption(scratch, *findBakeOption(k.name), v).ok())
          refOptions.texelsPerMeter = std::max(refOptions.texelsPerMeter, scratch.texelsPerMeter);
      }
  auto refPlan = planBake(scene, refOptions);
  if (!refPlan) return refPlan.error();
  const std::string key = options.sceneKey.empty() ? "" : options.sceneKey + "-" + hex(fnv(refPlan->json(0).data(), refPlan->json(0).size()));
  ReferenceBake ref;
  const std::string cache = options.referenceFile.empty() ? options.outDir + "/reference.bin" : options.referenceFile;
  bool have = false;
  if (!options.referenceFile.empty() || (!key.empty() && std::filesystem::exists(cache))) {
    auto loaded = loadReference(cache);
    if (!loaded && !options.referenceFile.empty()) return loaded.error();
    if (loaded && (!options.referenceFile.empty() || loaded->key == key)) {
      ref = std::move(*loaded);
      have = true;
      out.referenceReused = true;
      say("reference: " + cache + " (reused: " + std::to_string(ref.texels.size()) + " texels, baked in " + num(ref.seconds) + " s)");
    }
  }
  if (!have) {
    say("reference: baking (cube-res " + std::to_string(options.referenceCubeRes) + ", every texel captured, bounces to 1e-5, DF by rays)");
    auto baked = bakeReference(scene, refOptions, key);
    if (!baked) return baked.error();
    ref = std::move(*baked);
    if (!key.empty())
      if (Status s = saveReference(ref, cache); !s) return s.error();
    say("reference: " + std::to_string(ref.texels.size()) + " texels, " + std::to_string(ref.probes.size()) +
        " held-out probe points, " + num(ref.seconds) + " s");
  }
  SweepRow refRow;
  refRow.label = "reference";
  refRow.reference = true;
  refRow.seconds = ref.seconds;
  refRow.rays = ref.rays;
  refRow.knobs.emplace_back("cube-res", std::to_string(options.referenceCubeRes));
  out.rows.push_back(refRow);

  for (size_t s = 0; s < settings; ++s) {
    BakeOptions o = options.base;
    o.dumpDir.clear();
    o.targets.clear();
    bool encoded8 = false;
    SweepRow row;
    size_t rem = s;
    std::vector<size_t> pick(options.knobs.size());
    for (size_t k = options.knobs.size(); k-- > 0;) {
      pick[k] = rem % options.knobs[k].values.size();
      rem /= options.knobs[k].values.size();
    }
    for (size_t k = 0; k < options.knobs.size(); ++k) {
      const SweepKnob& knob = options.knobs[k];
      const std::string& v = knob.values[pick[k]];
      row.knobs.emplace_back(knob.name, v);
      row.label += (row.label.empty() ? "" : " ") + knob.name + "=" + v;
      if (knob.name == "encoding") {
        encoded8 = v == "8bit";
        continue;
      }
      const BakeOptionSpec* spec = findBakeOption(knob.name);
      if (spec->type == OptionType::Flag) {
        if (v == "on") (void)applyBakeOption(o, *spec, "");
      } else {
        (void)applyBakeOption(o, *spec, v);
      }
    }
    if (row.label.empty()) row.label = "base";
    BakeReport report;
    BakeDetail d;
    const auto t0 = std::chrono::steady_clock::now();
    auto level = bakeLevel(scene, o, report, &d);
    row.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (!level) return makeError(row.label + ": " + level.message());
    row.rays = report.rays;
    const Metrics m = compare(ref, *level, d, encoded8);
    row.metrics = {{"rmse", m.rmse}, {"max", m.max}, {"shadow_edge", m.shadowEdge}, {"probe_rmse", m.probeRmse}};
    char line[256];
    std::snprintf(line, sizeof line, "[%zu/%zu] %s: %.3g s, %llu rays, rmse %.4g, max %.4g, shadow edge %.3g texels, probes %.4g",
                  s + 1, settings, row.label.c_str(), row.seconds, static_cast<unsigned long long>(row.rays), m.rmse,
                  m.max, m.shadowEdge, m.probeRmse);
    say(line);
    out.rows.push_back(std::move(row));
  }
  return out;
}

}  // namespace glim::cook
