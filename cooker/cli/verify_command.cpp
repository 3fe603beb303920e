// glimcook verify LEVEL.glim [--json]
// Validates a cooked level with the runtime's own reader and prints its
// sections and compactness figures. Exit 0 valid, 1 usage, 2 invalid file.
#include <cstdio>
#include <string>

#include <nlohmann/json.hpp>

#include "cooker/cli/commands.h"
#include "runtime/format/reader.h"

namespace glim::cli {

namespace {

struct Figures {
  uint64_t vertices = 0, triangles = 0, vertexBytes = 0, indexBytes = 0;
  uint64_t lightmapTexels = 0, lightmapBytes = 0;
  uint64_t probes = 0, probeBytes = 0;
  uint64_t textureBytes = 0, primitives = 0;
};

Figures figuresOf(const format::Level& level, const format::LevelFileInfo& info) {
  using namespace format;
  Figures f;
  for (const auto& m : level.meshes) {
    for (const auto& p : m.primitives) {
      ++f.primitives;
      f.vertices += p.vertexCount;
      f.triangles += p.indexCount() / 3;
      for (uint32_t s = 0; s < kStreamIndex; ++s) f.vertexBytes += uint64_t{p.vertexCount} * streamStride(static_cast<StreamSlot>(s), p.flags);
      f.indexBytes += p.indexCount() * streamStride(kStreamIndex, p.flags);
    }
  }
  for (const auto& pg : level.lightmapPages) f.lightmapTexels += uint64_t{pg.width} * pg.height;
  for (const auto& g : level.probeGrids) f.probes += g.probes.size();
  for (const auto& s : info.sections) {
    if (s.id == static_cast<uint32_t>(SectionId::LightmapPages)) f.lightmapBytes = s.size;
    if (s.id == static_cast<uint32_t>(SectionId::ProbeGrids)) f.probeBytes = s.size;
    if (s.id == static_cast<uint32_t>(SectionId::Textures)) f.textureBytes = s.size;
  }
  return f;
}

double per(uint64_t bytes, uint64_t n) { return n > 0 ? static_cast<double>(bytes) / static_cast<double>(n) : 0.0; }

std::string jsonString(const std::string& s) {
  std::string out = "\"";
  for (unsigned char c : s) {
    if (c == '"' || c == '\\') { out += '\\'; out += static_cast<char>(c); }
    else if (c < 0x20) { char buf[8]; std::snprintf(buf, sizeof buf, "\\u%04x", c); out += buf; }
    else out += static_cast<char>(c);
  }
  return out + "\"";
}

// The bake plan stored in META (cooker/plan/bake_plan.h BakePlan::json): one line per effect.
void printPlan(const std::string& text) {
  const nlohmann::ordered_json plan = nlohmann::ordered_json::parse(text, nullptr, false);
  if (plan.is_discarded() || !plan.contains("effects") || !plan["effects"].is_object()) {
    std::printf("meta plan: %s\n", text.c_str());  // not one this glimcook can read: as it is
    return;
  }
  std::printf("plan:\n");
  for (const auto& [name, e] : plan["effects"].items()) {
    const bool on = e.value("on", false), forced = e.value("forced", false);
    std::printf("  %s: %s%s - %s\n", name.c_str(), on ? "on" : "off", forced ? " (forced)" : "",
                e.value("reason", std::string()).c_str());
  }
}

void printText(const std::string& path, const format::Level& level, const format::LevelFileInfo& info, const Figures& f) {
  std::printf("%s: valid .glim %u.%u, target %s, %llu bytes, %zu sections\n", path.c_str(), info.major, info.minor,
              format::targetName(info.target), static_cast<unsigned long long>(info.fileSize), info.sections.size());
  std::printf("  %-6s %10s %10s %8s %7s\n", "id", "offset", "bytes", "records", "");
  for (const auto& s : info.sections) {
    std::printf("  %-6s %10llu %10llu %8u %7s\n", format::sectionName(s.id).c_str(),
                static_cast<unsigned long long>(s.offset), static_cast<unsigned long long>(s.size), s.count,
                s.skipped ? "skipped" : "");
  }
  std::printf("geometry: %zu meshes, %llu primitives, %llu vertices, %llu triangles\n", level.meshes.size(),
              static_cast<unsigned long long>(f.primitives), static_cast<unsigned long long>(f.vertices),
              static_cast<unsigned long long>(f.triangles));
  std::printf("  %.2f bytes per vertex (vertex streams), %.2f bytes per triangle (indices)\n", per(f.vertexBytes, f.vertices),
              per(f.indexBytes, f.triangles));
  std::printf("scene: %zu materials, %zu textures (%llu bytes), %zu instances, %zu cameras, %zu skin materials%s\n",
              level.materials.size(), level.textures.size(), static_cast<unsigned long long>(f.textureBytes),
              level.instances.size(), level.cameras.size(), level.skins.size(), level.hasStaticShadow ? ", sun" : "");
  if (f.lightmapTexels > 0) {
    std::printf("lightmap: %zu pages, %llu texels, %.2f bytes per texel\n", level.lightmapPages.size(),
                static_cast<unsigned long long>(f.lightmapTexels), per(f.lightmapBytes, f.lightmapTexels));
  } else {
    std::printf("lightmap: none\n");
  }
  if (f.probes > 0) {
    std::printf("probes: %zu grids, %llu probes, %.2f bytes per probe\n", level.probeGrids.size(),
                static_cast<unsigned long long>(f.probes), per(f.probeBytes, f.probes));
  } else {
    std::printf("probes: none\n");
  }
  if (level.hasEnvironment) {
    const auto& e = level.environment;
    std::printf("environment: %ux%u octahedral, %u levels (roughness", e.size, e.size, e.levelCount);
    for (float r : e.roughness) std::printf(" %g", static_cast<double>(r));
    std::printf("), RGBM8 range %g, %zu bytes\n", static_cast<double>(e.rgbmRange), e.rgba.size());
  } else {
    std::printf("environment: none\n");
  }
  for (const auto& [k, v] : level.meta.entries) {
    if (k == "plan") printPlan(v);
    else std::printf("meta %s: %s\n", k.c_str(), v.c_str());
  }
}

void printJson(const std::string& path, const format::Level& level, const format::LevelFileInfo& info, const Figures& f) {
  std::printf("{\n  \"file\": %s,\n  \"valid\": true,\n  \"version\": \"%u.%u\",\n  \"target\": \"%s\",\n  \"bytes\": %llu,\n",
              jsonString(path).c_str(), info.major, info.minor, format::targetName(info.target),
              static_cast<unsigned long long>(info.fileSize));
  std::printf("  \"sections\": [");
  for (size_t i = 0; i < info.sections.size(); ++i) {
    const auto& s = info.sections[i];
    std::printf("%s\n    {\"id\": %s, \"offset\": %llu, \"bytes\": %llu, \"records\": %u, \"skipped\": %s}", i ? "," : "",
                jsonString(format::sectionName(s.id)).c_str(), static_cast<unsigned long long>(s.offset),
                static_cast<unsigned long long>(s.size), s.count, s.skipped ? "true" : "false");
  }
  std::printf("\n  ],\n");
  std::printf("  \"counts\": {\"meshes\": %zu, \"primitives\": %llu, \"vertices\": %llu, \"triangles\": %llu, "
              "\"materials\": %zu, \"textures\": %zu, \"instances\": %zu, \"cameras\": %zu, \"lightmapPages\": %zu, "
              "\"lightmapTexels\": %llu, \"probes\": %llu, \"skins\": %zu, \"sun\": %s},\n",
              level.meshes.size(), static_cast<unsigned long long>(f.primitives),
              static_cast<unsigned long long>(f.vertices), static_cast<unsigned long long>(f.triangles),
              level.materials.size(), level.textures.size(), level.instances.size(), level.cameras.size(),
              level.lightmapPages.size(), static_cast<unsigned long long>(f.lightmapTexels),
              static_cast<unsigned long long>(f.probes), level.skins.size(), level.hasStaticShadow ? "true" : "false");
  std::printf("  \"compactness\": {\"bytesPerVertex\": %.3f, \"indexBytesPerTriangle\": %.3f, "
              "\"bytesPerLightmapTexel\": %.3f, \"bytesPerProbe\": %.3f},\n",
              per(f.vertexBytes, f.vertices), per(f.indexBytes, f.triangles), per(f.lightmapBytes, f.lightmapTexels),
              per(f.probeBytes, f.probes));
  if (level.hasEnvironment) {
    const auto& e = level.environment;
    std::printf("  \"environment\": {\"size\": %u, \"levels\": %u, \"roughness\": [", e.size, e.levelCount);
    for (size_t k = 0; k < e.roughness.size(); ++k) std::printf("%s%g", k ? ", " : "", static_cast<double>(e.roughness[k]));
    std::printf("], \"rgbmRange\": %g, \"bytes\": %zu},\n", static_cast<double>(e.rgbmRange), e.rgba.size());
  } else {
    std::printf("  \"environment\": null,\n");
  }
  std::printf("  \"meta\": [");
  for (size_t i = 0; i < level.meta.entries.size(); ++i) {
    std::printf("%s\n    [%s, %s]", i ? "," : "", jsonString(level.meta.entries[i].first).c_str(),
                jsonString(level.meta.entries[i].second).c_str());
  }
  std::printf("\n  ]");
  for (const auto& [k, v] : level.meta.entries) {
    if (k != "plan") continue;
    const nlohmann::ordered_json plan = nlohmann::ordered_json::parse(v, nullptr, false);
    if (!plan.is_discarded()) std::printf(",\n  \"plan\": %s", plan.dump().c_str());
  }
  std::printf("\n}\n");
}

}  // namespace

int runVerify(int argc, char** argv) {
  std::string path;
  bool json = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--json") json = true;
    else if (a == "-h" || a == "--help") { std::printf("usage: glimcook verify LEVEL.glim [--json]\n"); return 0; }
    else if (path.empty() && (a.empty() || a[0] != '-')) path = a;
    else { std::fprintf(stderr, "glimcook verify: unexpected argument %s\nusage: glimcook verify LEVEL.glim [--json]\n", a.c_str()); return 1; }
  }
  if (path.empty()) {
    std::fprintf(stderr, "usage: glimcook verify LEVEL.glim [--json]\n");
    return 1;
  }
  format::LevelFileInfo info;
  auto level = format::loadLevelFile(path, &info);
  if (!level) {
    if (json) std::printf("{\"file\": %s, \"valid\": false, \"error\": %s}\n", jsonString(path).c_str(), jsonString(level.message()).c_str());
    std::fprintf(stderr, "glimcook verify: %s\n", level.message().c_str());
    return 2;
  }
  const Figures f = figuresOf(*level, info);
  if (json) printJson(path, *level, info, f); else printText(path, *level, info, f);
  return 0;
}

}  // namespace glim::cli
