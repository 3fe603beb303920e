// glimcook inspect SCENE [--json] [bake options]: what the importer makes of a glTF file,
// and each instance's lighting (lightmap or probes, and why) under the bake options given.
// Exit codes as commands.h: 0 ok, 1 usage, 2 bad input.
#include <cstdio>
#include <cstring>
#include <string>

#include "cooker/cli/commands.h"
#include "cooker/import/import.h"
#include "cooker/plan/lightmap_policy.h"
#include "cooker/plan/option_table.h"

namespace glim::cli {
namespace {

struct Summary {
  size_t triangles = 0, primitives = 0, draco = 0, lightmapped = 0, probeLit = 0, dynamic = 0, skin = 0;
  size_t directional = 0, point = 0, spot = 0, imagesLoaded = 0;
};

Summary summarise(const cook::Scene& s) {
  Summary r;
  for (const auto& m : s.meshes)
    for (const auto& p : m.primitives) {
      r.triangles += p.triangleCount();
      ++r.primitives;
      r.draco += p.draco ? 1 : 0;
    }
  for (const auto& i : s.instances) {
    if (i.dynamic) ++r.dynamic;
    if (i.lightmapped) ++r.lightmapped;
    else ++r.probeLit;
  }
  for (const auto& m : s.materials) r.skin += m.skin ? 1 : 0;
  for (const auto& l : s.lights) {
    if (l.type == cook::PunctualType::Directional) ++r.directional;
    else if (l.type == cook::PunctualType::Point) ++r.point;
    else ++r.spot;
  }
  for (const auto& im : s.images) r.imagesLoaded += im.loaded() ? 1 : 0;
  return r;
}

const char* skyName(cook::SkyType t) {
  switch (t) {
    case cook::SkyType::Constant: return "constant";
    case cook::SkyType::Gradient: return "gradient";
    case cook::SkyType::Image: return "image";
    default: return "none";
  }
}

std::string jsonString(const std::string& s) {
  std::string out = "\"";
  for (unsigned char c : s) {
    if (c == '"' || c == '\\') { out += '\\'; out += char(c); }
    else if (c < 0x20) { char buf[8]; std::snprintf(buf, sizeof buf, "\\u%04x", c); out += buf; }
    else out += char(c);
  }
  return out + "\"";
}

void printJson(const cook::Scene& s, const Summary& r, const std::vector<std::string>& warnings) {
  // Instance triangles count each placement: what the bake rasterises.
  size_t instanceTriangles = 0;
  for (const auto& i : s.instances)
    for (const auto& p : s.meshes[size_t(i.mesh)].primitives) instanceTriangles += p.triangleCount();
  std::printf("{\n  \"file\": %s,\n", jsonString(s.sourcePath).c_str());
  std::printf("  \"meshes\": %zu,\n  \"primitives\": %zu,\n  \"triangles\": %zu,\n  \"instanceTriangles\": %zu,\n",
              s.meshes.size(), r.primitives, r.triangles, instanceTriangles);
  std::printf("  \"instances\": %zu,\n  \"lightmappedInstances\": %zu,\n  \"probeLitInstances\": %zu,\n"
              "  \"dynamicInstances\": %zu,\n",
              s.instances.size(), r.lightmapped, r.probeLit, r.dynamic);
  std::printf("  \"materials\": %zu,\n  \"skinMaterials\": %zu,\n  \"images\": %zu,\n  \"imagesLoaded\": %zu,\n",
              s.materials.size(), r.skin, s.images.size(), r.imagesLoaded);
  std::printf("  \"lights\": {\"directional\": %zu, \"point\": %zu, \"spot\": %zu, \"shapes\": %zu},\n", r.directional,
              r.point, r.spot, s.shapeLights.size());
  std::printf("  \"sky\": %s,\n", jsonString(skyName(s.sky.type)).c_str());
  if (s.texelsPerMeter) std::printf("  \"texelsPerMeter\": %g,\n", double(*s.texelsPerMeter));
  if (s.lightmapDensity) {
    const cook::LightmapDensity& d = *s.lightmapDensity;
    std::printf("  \"lightmapDensity\": {\"texelsPerMeter\": %g, \"source\": %s, \"budget\": %.0f, \"texels\": %zu, "
                "\"pages\": %d, \"pageSize\": %d, \"occupancy\": %.4f},\n",
                double(d.texelsPerMeter), jsonString(d.source).c_str(), d.budget, d.texels, d.pages, d.pageSize, d.occupancy);
  }
  std::printf("  \"probeVolumes\": %zu,\n  \"cameras\": [", s.probeVolumes.size());
  for (size_t i = 0; i < s.cameras.size(); ++i) std::printf("%s%s", i ? ", " : "", jsonString(s.cameras[i].name).c_str());
  std::printf("],\n  \"draco\": %s,\n  \"dracoPrimitives\": %zu,\n", r.draco ? "true" : "false", r.draco);
  std::printf("  \"instanceLighting\": [");
  for (size_t i = 0; i < s.instances.size(); ++i) {
    const auto& inst = s.instances[i];
    std::printf("%s\n    {\"name\": %s, \"lighting\": %s, \"reason\": %s}", i ? "," : "", jsonString(inst.name).c_str(),
                jsonString(inst.dynamic ? "dynamic" : inst.lightmapped ? "lightmap" : "probes").c_str(),
                jsonString(inst.lightmapReason).c_str());
  }
  std::printf("%s],\n", s.instances.empty() ? "" : "\n  ");
  std::printf("  \"degenerateTrianglesDropped\": %zu,\n  \"warnings\": [", s.stats.degenerateTrianglesDropped);
  for (size_t i = 0; i < warnings.size(); ++i)
    std::printf("%s\n    %s", i ? "," : "", jsonString(warnings[i]).c_str());
  std::printf("%s]\n}\n", warnings.empty() ? "" : "\n  ");
}

void printText(const cook::Scene& s, const Summary& r, const std::vector<std::string>& warnings) {
  std::printf("%s\n", s.sourcePath.c_str());
  std::printf("  meshes       %zu (%zu primitives, %zu triangles%s)\n", s.meshes.size(), r.primitives, r.triangles,
              r.draco ? ", Draco" : "");
  for (size_t i = 0; i < s.meshes.size(); ++i) {
    size_t t = 0;
    for (const auto& p : s.meshes[i].primitives) t += p.triangleCount();
    std::printf("    [%zu] %-24s %zu triangles%s\n", i, s.meshes[i].name.c_str(), t,
                s.meshes[i].hasLightmapUV() ? ", lightmap UVs" : "");
  }
  std::printf("  instances    %zu (%zu lightmapped, %zu probe-lit, %zu dynamic)\n", s.instances.size(), r.lightmapped,
              r.probeLit, r.dynamic);
  for (size_t i = 0; i < s.instances.size(); ++i) {
    const auto& inst = s.instances[i];
    std::printf("    [%zu] %-24s %s - %s\n", i, inst.name.c_str(),
                inst.dynamic ? "dynamic" : inst.lightmapped ? "lightmap" : "probes", inst.lightmapReason.c_str());
  }
  std::printf("  materials    %zu (%zu skin)\n", s.materials.size(), r.skin);
  std::printf("  images       %zu (%zu decoded)\n", s.images.size(), r.imagesLoaded);
  std::printf("  lights       %zu directional, %zu point, %zu spot, %zu shapes\n", r.directional, r.point, r.spot,
              s.shapeLights.size());
  std::printf("  sky          %s\n", skyName(s.sky.type));
  if (s.texelsPerMeter) std::printf("  texels/m     %g\n", double(*s.texelsPerMeter));
  if (s.lightmapDensity) std::printf("  lightmap     %s\n", cook::describeDensity(*s.lightmapDensity).c_str());
  std::printf("  probes       %zu volumes\n", s.probeVolumes.size());
  std::printf("  cameras      %zu", s.cameras.size());
  for (const auto& c : s.cameras) std::printf(" '%s'", c.name.c_str());
  std::printf("\n  degenerate   %zu triangles dropped\n", s.stats.degenerateTrianglesDropped);
  std::printf("  warnings     %zu\n", warnings.size());
  for (const auto& w : warnings) std::printf("    %s\n", w.c_str());
}

}  // namespace

namespace {

constexpr const char* kUsage =
    "usage: glimcook inspect SCENE.gltf|.glb [--json] [bake options]\n"
    "What the importer makes of the file, and per instance lightmap or probes and why under the bake\n"
    "options given (--texels-per-meter, --unwrap, --lightmap-min-texels, ...; glimcook bake --help).\n";

}  // namespace

int runInspect(int argc, char** argv) {
  cook::BakeOptions options;
  std::vector<std::string> rest;
  if (Status st = cook::parseBakeArgs(argc, argv, 1, options, rest, {}, {"--json", "-h", "--help"}); !st) {
    std::fprintf(stderr, "glimcook inspect: %s\n%s", st.message().c_str(), kUsage);
    return 1;
  }
  const char* path = nullptr;
  bool json = false;
  for (const std::string& a : rest) {
    if (a == "--json") {
      json = true;
    } else if (a == "-h" || a == "--help") {
      std::printf("%s", kUsage);
      return 0;
    } else if (a[0] == '-' || path) {
      std::fprintf(stderr, "%s", kUsage);
      return 1;
    } else {
      path = a.c_str();
    }
  }
  if (!path) {
    std::fprintf(stderr, "%s", kUsage);
    return 1;
  }
  auto scene = cook::importScene(path);
  if (!scene) {
    std::fprintf(stderr, "glimcook inspect: %s\n", scene.message().c_str());
    return 2;
  }
  auto prepared = cook::prepareLightmaps(*scene, options);
  if (!prepared) {
    std::fprintf(stderr, "glimcook inspect: %s\n", prepared.message().c_str());
    return 1;
  }
  std::vector<std::string> warnings = scene->warnings;
  warnings.insert(warnings.end(), prepared->warnings.begin(), prepared->warnings.end());
  const Summary r = summarise(scene.value());
  if (json) printJson(scene.value(), r, warnings);
  else printText(scene.value(), r, warnings);
  return 0;
}

}  // namespace glim::cli
