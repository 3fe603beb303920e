// glimcook inspect SCENE [--json]: what the importer makes of a glTF file.
// Exit codes as commands.h: 0 ok, 1 usage, 2 bad input.
#include <cstdio>
#include <cstring>
#include <string>

#include "cooker/cli/commands.h"
#include "cooker/import/import.h"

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

void printJson(const cook::Scene& s, const Summary& r) {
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
  std::printf("  \"probeVolumes\": %zu,\n  \"cameras\": [", s.probeVolumes.size());
  for (size_t i = 0; i < s.cameras.size(); ++i) std::printf("%s%s", i ? ", " : "", jsonString(s.cameras[i].name).c_str());
  std::printf("],\n  \"draco\": %s,\n  \"dracoPrimitives\": %zu,\n", r.draco ? "true" : "false", r.draco);
  std::printf("  \"degenerateTrianglesDropped\": %zu,\n  \"warnings\": [", s.stats.degenerateTrianglesDropped);
  for (size_t i = 0; i < s.warnings.size(); ++i)
    std::printf("%s\n    %s", i ? "," : "", jsonString(s.warnings[i]).c_str());
  std::printf("%s]\n}\n", s.warnings.empty() ? "" : "\n  ");
}

void printText(const cook::Scene& s, const Summary& r) {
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
  std::printf("  materials    %zu (%zu skin)\n", s.materials.size(), r.skin);
  std::printf("  images       %zu (%zu decoded)\n", s.images.size(), r.imagesLoaded);
  std::printf("  lights       %zu directional, %zu point, %zu spot, %zu shapes\n", r.directional, r.point, r.spot,
              s.shapeLights.size());
  std::printf("  sky          %s\n", skyName(s.sky.type));
  if (s.texelsPerMeter) std::printf("  texels/m     %g\n", double(*s.texelsPerMeter));
  std::printf("  probes       %zu volumes\n", s.probeVolumes.size());
  std::printf("  cameras      %zu", s.cameras.size());
  for (const auto& c : s.cameras) std::printf(" '%s'", c.name.c_str());
  std::printf("\n  degenerate   %zu triangles dropped\n", s.stats.degenerateTrianglesDropped);
  std::printf("  warnings     %zu\n", s.warnings.size());
  for (const auto& w : s.warnings) std::printf("    %s\n", w.c_str());
}

}  // namespace

int runInspect(int argc, char** argv) {
  const char* path = nullptr;
  bool json = false;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--json") == 0) json = true;
    else if (argv[i][0] == '-' || path) {
      std::fprintf(stderr, "usage: glimcook inspect SCENE.gltf|.glb [--json]\n");
      return 1;
    } else path = argv[i];
  }
  if (!path) {
    std::fprintf(stderr, "usage: glimcook inspect SCENE.gltf|.glb [--json]\n");
    return 1;
  }
  auto scene = cook::importScene(path);
  if (!scene) {
    std::fprintf(stderr, "glimcook inspect: %s\n", scene.message().c_str());
    return 2;
  }
  const Summary r = summarise(scene.value());
  if (json) printJson(scene.value(), r);
  else printText(scene.value(), r);
  return 0;
}

}  // namespace glim::cli
