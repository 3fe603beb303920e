// bench_frame: frame times of the runtime renderer on a cooked level, for each
// feature level (gles2, gl3) x shadow tier (esm, hard, static) [x device profile],
// and of the ESM tier on gl3 against the dynamic shadow map's size. Every
// configuration keeps its own context and renderer alive and the measured frames
// go round-robin over them, so a change in the machine's load during the run hits
// every configuration alike and the ratios between tiers come from one run.
// Prints markdown tables (docs/frame-times.md). Exit codes: 0 ok, 1 usage,
// 2 bad input, no context or a failed frame.
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "platform/gl.h"
#include "runtime/format/reader.h"
#include "runtime/gfx/shader_key.h"
#include "runtime/render/view_setup.h"
#include "samples/common/cli_args.h"

namespace {

using namespace glim;

const char* kUsage =
    "usage: bench_frame (LEVEL.glim | --cook DIR) [--api gles2|gl3]... [--tier esm|hard|static]...\n"
    "                   [--device PROFILE|native]... [--frames N] [--warmup N] [--size WxH]\n"
    "                   [--camera NAME] [--map-sizes N,N,...|none]\n"
    "  --cook DIR   generate the courtyard sample into DIR with glim-make-sample and bake it with\n"
    "               glimcook --quality draft (both from this program's directory), then measure it\n"
    "  --api        feature levels to measure (repeatable), default gles2 and gl3\n"
    "  --tier       shadow tiers to request (repeatable), default esm, hard and static\n"
    "  --device     device profiles to clamp to (repeatable); 'native' = this context unclamped;\n"
    "               default native only\n"
    "  --frames     measured frames per configuration, default 30\n"
    "  --warmup     frames drawn before measuring, default 3\n"
    "  --size       viewport, default 1280x720\n"
    "  --camera     a camera of the level (default: its first, else a view of the whole level)\n"
    "  --map-sizes  shadow map sizes for the ESM/gl3 table, default 512,1024,2048; none skips it\n";

int usage(const std::string& message) {
  std::fprintf(stderr, "bench_frame: %s\n%s", message.c_str(), kUsage);
  return 1;
}

bool parseCount(const char* v, long lo, long hi, int& out) {
  if (!v) return false;
  char* end = nullptr;
  long n = std::strtol(v, &end, 10);
  if (end == v || *end != '\0' || n < lo || n > hi) return false;
  out = int(n);
  return true;
}

// Nearest-rank 90th percentile.
double p90(std::vector<double> v) {
  if (v.empty()) return -1.0;
  std::sort(v.begin(), v.end());
  size_t rank = size_t(std::ceil(0.9 * double(v.size())));
  return v[std::max<size_t>(rank, 1) - 1];
}

std::string ms(double v) {
  if (v < 0.0) return "n/a";
  char b[32];
  std::snprintf(b, sizeof b, "%.2f", v);
  return b;
}

std::string ratio(double a, double b) {
  if (a < 0.0 || !(b > 0.0)) return "n/a";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", a / b);
  return buf;
}

// Runs argv[0] with argv, waits; an error names the command and how it ended.
Status runTool(const std::vector<std::string>& args) {
  std::string line;
  for (const std::string& a : args) line += (line.empty() ? "" : " ") + a;
  std::printf("$ %s\n", line.c_str());
  std::fflush(stdout);
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = fork();
  if (pid < 0) return makeError("cannot start " + args[0]);
  if (pid == 0) {
    execv(argv[0], argv.data());
    std::fprintf(stderr, "bench_frame: cannot run %s\n", argv[0]);
    _exit(127);
  }
  int status = 0;
  if (waitpid(pid, &status, 0) < 0) return makeError("lost " + args[0]);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    return makeError("'" + line + "' failed (" +
                     (WIFEXITED(status) ? "exit " + std::to_string(WEXITSTATUS(status))
                                        : "signal " + std::to_string(WTERMSIG(status))) +
                     ")");
  return {};
}

// glim-make-sample courtyard + glimcook bake --quality draft into dir; returns the level's path.
Result<std::string> cookSample(const std::string& dir) {
  std::error_code ec;
  std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) return makeError("cannot find this program's directory: " + ec.message());
  const std::filesystem::path bin = self.parent_path();
  const std::string makeSample = (bin / "glim-make-sample").string(), cook = (bin / "glimcook").string();
  for (const std::string& tool : {makeSample, cook})
    if (access(tool.c_str(), X_OK) != 0)
      return makeError(tool + " not found (build the glim-make-sample and glimcook targets)");
  std::filesystem::create_directories(dir, ec);
  if (ec) return makeError(dir + ": " + ec.message());
  if (Status s = runTool({makeSample, "courtyard", "-o", dir}); !s) return s.error();
  const std::string gltf = (std::filesystem::path(dir) / "courtyard.gltf").string();
  const std::string level = (std::filesystem::path(dir) / "courtyard.glim").string();
  if (Status s = runTool({cook, "bake", gltf, "-o", level, "--quality", "draft"}); !s) return s.error();
  return level;
}

struct Samples {
  std::vector<double> cpu, gpu, wall;
  int draws = 0, casters = 0;
};

// Times one frame: the renderer's own CPU (submission) and GPU (timer query) times,
// and the wall time from the call to the frame being complete (renderFrame, then
// glFinish, so no work of this frame spills into the next configuration's).
Status timeFrame(render::Renderer& r, const render::CameraView& cam, int w, int h, GLuint fbo, Samples* out) {
  auto t0 = std::chrono::steady_clock::now();
  auto stats = r.renderFrame(cam, w, h, fbo);
  glFinish();
  auto t1 = std::chrono::steady_clock::now();
  if (!stats) return stats.error();
  if (out) {
    out->cpu.push_back(stats->cpuMs);
    if (stats->gpuMs >= 0.0) out->gpu.push_back(stats->gpuMs);
    out->wall.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
    out->draws = stats->draws;
    out->casters = stats->shadowDraws;
  }
  return {};
}

struct Config {
  std::string device;  // "" = native
  gfx::FeatureLevel api = gfx::FeatureLevel::Gl3;
  quality::TierRequest tier = quality::TierRequest::Esm;
  std::optional<render::ViewSetup> view;
  std::string error;  // why the configuration cannot run (setupView's message)
  Samples samples;
  // After the run: every compiled permutation (entry [key] -> samplers).
  std::vector<std::pair<std::string, int>> permutations;
  size_t programs = 0;
  int maxSamplers = 0;

  std::string deviceName() const { return device.empty() ? "native" : device; }
  std::string name() const {
    return deviceName() + " " + gfx::featureLevelName(api) + " " + quality::requestName(tier);
  }
};

void destroy(render::ViewSetup& v) {
  if (v.context) v.context->makeCurrent();
  v.renderer.reset();
  v.target.reset();
  v.context.reset();
}

}  // namespace

int main(int argc, char** argv) {
  std::string input, cookDir, camera;
  std::vector<gfx::FeatureLevel> apis;
  std::vector<quality::TierRequest> tiers;
  std::vector<std::string> devices;
  std::vector<int> mapSizes = {512, 1024, 2048};
  int frames = 30, warmup = 3, width = 1280, height = 720;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> const char* { return i + 1 < argc ? argv[++i] : nullptr; };
    if (a == "-h" || a == "--help") {
      std::fputs(kUsage, stdout);
      return 0;
    } else if (a == "--cook") {
      const char* v = value();
      if (!v) return usage("--cook needs a directory");
      cookDir = v;
    } else if (a == "--api") {
      const char* v = value();
      auto level = v ? gfx::parseFeatureLevel(v) : std::nullopt;
      if (!level) return usage("--api takes gles2 or gl3");
      if (std::find(apis.begin(), apis.end(), *level) == apis.end()) apis.push_back(*level);
    } else if (a == "--tier") {
      const char* v = value();
      auto t = v ? quality::parseTierRequest(v) : std::nullopt;
      if (!t || *t == quality::TierRequest::Auto) return usage("--tier takes esm, hard or static");
      if (std::find(tiers.begin(), tiers.end(), *t) == tiers.end()) tiers.push_back(*t);
    } else if (a == "--device") {
      const char* v = value();
      if (!v) return usage("--device needs a profile name or 'native'");
      std::string d = std::string(v) == "native" ? "" : v;
      if (std::find(devices.begin(), devices.end(), d) == devices.end()) devices.push_back(d);
    } else if (a == "--frames") {
      if (!parseCount(value(), 1, 100000, frames)) return usage("--frames takes 1..100000");
    } else if (a == "--warmup") {
      if (!parseCount(value(), 0, 1000, warmup)) return usage("--warmup takes 0..1000");
    } else if (a == "--size") {
      const char* v = value();
      if (!v || !samples::parseSize(v, width, height)) return usage("--size takes WxH, 1..16384 each");
    } else if (a == "--camera") {
      const char* v = value();
      if (!v) return usage("--camera needs a name");
      camera = v;
    } else if (a == "--map-sizes") {
      const char* v = value();
      if (!v) return usage("--map-sizes takes a comma-separated list or none");
      mapSizes.clear();
      std::string list = v;
      if (list != "none") {
        size_t start = 0;
        while (start <= list.size()) {
          size_t comma = list.find(',', start);
          std::string item = list.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
          int n = 0;
          if (!parseCount(item.c_str(), 16, 16384, n) || (n & (n - 1)))
            return usage("--map-sizes: '" + item + "' is not a power of two in 16..16384");
          mapSizes.push_back(n);
          if (comma == std::string::npos) break;
          start = comma + 1;
        }
      }
    } else if (!a.empty() && a[0] == '-') {
      return usage("unknown option " + a);
    } else if (input.empty()) {
      input = a;
    } else {
      return usage("one level at a time");
    }
  }
  if (input.empty() == cookDir.empty()) return usage("give a level or --cook DIR (one of them)");
  if (apis.empty()) apis = {gfx::FeatureLevel::Gles2, gfx::FeatureLevel::Gl3};
  if (tiers.empty()) tiers = {quality::TierRequest::Esm, quality::TierRequest::Hard, quality::TierRequest::Static};
  if (devices.empty()) devices = {""};

  if (!cookDir.empty()) {
    auto cooked = cookSample(cookDir);
    if (!cooked) {
      std::fprintf(stderr, "bench_frame: %s\n", cooked.message().c_str());
      return 2;
    }
    input = *cooked;
  }
  auto level = format::loadLevelFile(input);
  if (!level) {
    std::fprintf(stderr, "bench_frame: %s\n", level.message().c_str());
    return 2;
  }
  auto cam = render::findCameraView(*level, camera, float(width) / float(height));
  if (!cam) {
    std::fprintf(stderr, "bench_frame: %s: %s\n", input.c_str(), cam.message().c_str());
    return 2;
  }

  // --- API x tier x device ---------------------------------------------------------------
  std::vector<Config> configs;
  for (const std::string& device : devices)
    for (gfx::FeatureLevel api : apis)
      for (quality::TierRequest tier : tiers) {
        Config c;
        c.device = device;
        c.api = api;
        c.tier = tier;
        configs.push_back(std::move(c));
      }
  std::string rendererString;
  int runnable = 0;
  for (Config& c : configs) {
    render::ViewRequest request;
    request.api = c.api;
    request.tier = c.tier;
    request.device = c.device;
    request.width = width;
    request.height = height;
    auto view = render::setupView(*level, request);
    if (!view) {
      c.error = view.message();
      std::printf("%s: cannot run: %s\n", c.name().c_str(), c.error.c_str());
      continue;
    }
    c.view = std::move(*view);
    rendererString = c.view->realCaps.renderer;
    ++runnable;
  }
  if (runnable == 0) {
    std::fprintf(stderr, "bench_frame: no configuration could run\n");
    return 2;
  }
  auto frameOf = [&](Config& c, Samples* out) -> bool {
    if (!c.view->context->makeCurrent()) {
      std::fprintf(stderr, "bench_frame: %s: cannot make its context current\n", c.name().c_str());
      return false;
    }
    if (Status s = timeFrame(*c.view->renderer, *cam, width, height, c.view->target->framebuffer(), out); !s) {
      std::fprintf(stderr, "bench_frame: %s: %s: %s\n", input.c_str(), c.name().c_str(), s.message().c_str());
      return false;
    }
    return true;
  };
  auto fail = [&]() {
    for (auto it = configs.rbegin(); it != configs.rend(); ++it)
      if (it->view) destroy(*it->view);
    return 2;
  };
  for (Config& c : configs)
    for (int f = 0; f < warmup && c.view; ++f)
      if (!frameOf(c, nullptr)) return fail();
  for (int f = 0; f < frames; ++f)
    for (Config& c : configs)
      if (c.view && !frameOf(c, &c.samples)) return fail();
  for (Config& c : configs) {
    if (!c.view) continue;
    const gfx::ProgramCache& cache = c.view->renderer->programs();
    c.programs = cache.size();
    for (const auto& [id, prog] : cache.programs()) {
      std::string entry = prog->entries();
      entry.replace(entry.find('|'), 1, " + ");  // "mesh.vert + mesh.frag" (markdown-safe)
      c.permutations.emplace_back(entry + " [" + gfx::describeKey(prog->key()) + "]", prog->samplerCount());
      c.maxSamplers = std::max(c.maxSamplers, prog->samplerCount());
    }
  }

  std::printf("\nlevel %s, %dx%d, %d warm-up + %d measured frames per configuration, round-robin; %s\n",
              input.c_str(), width, height, warmup, frames, rendererString.c_str());
  std::printf("cpu = submission (culling, uniforms, draw calls, and any wait the driver makes inside them); gpu = "
              "timer query as the driver reports it; frame = wall time from the call to glFinish returning; "
              "ms, median unless marked; ratios are of frame medians\n\n");
  std::printf("| device | API | tier asked | tier ran | storage | map | cpu med | cpu p90 | gpu med | frame med | "
              "frame / static | draws | casters | programs | max units / budget |\n");
  std::printf("|---|---|---|---|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  for (const Config& c : configs) {
    if (!c.view) {
      std::printf("| %s | %s | %s | cannot run: %s | | | | | | | | | | | |\n", c.deviceName().c_str(),
                  gfx::featureLevelName(c.api), quality::requestName(c.tier), c.error.c_str());
      continue;
    }
    double frameStatic = -1.0;
    for (const Config& s : configs)
      if (s.view && s.device == c.device && s.api == c.api && s.view->tier.tier == quality::ShadowTier::StaticOnly)
        frameStatic = samples::median(s.samples.wall, -1.0);
    const quality::TierChoice& t = c.view->tier;
    std::printf("| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %d | %d | %zu | %d / %d |\n",
                c.deviceName().c_str(), gfx::featureLevelName(c.view->level.level), quality::requestName(c.tier),
                quality::tierName(t.tier), quality::storageName(t.storage),
                t.shadowMapSize ? std::to_string(t.shadowMapSize).c_str() : "-", ms(samples::median(c.samples.cpu, -1.0)).c_str(),
                ms(p90(c.samples.cpu)).c_str(), ms(samples::median(c.samples.gpu, -1.0)).c_str(),
                ms(samples::median(c.samples.wall, -1.0)).c_str(), ratio(samples::median(c.samples.wall, -1.0), frameStatic).c_str(), c.samples.draws,
                c.samples.casters, c.programs, c.maxSamplers, gfx::fragmentSamplerBudget(c.view->level.level));
  }
  // One row per (device, tier that ran, permutation), one column per API: the same permutation
  // must need the same units in both dialects.
  std::printf("\nTexture units per compiled permutation (fragment samplers, one unit each; - = not compiled):\n\n");
  std::printf("| device | tier ran | permutation |");
  for (gfx::FeatureLevel api : apis) std::printf(" %s |", gfx::featureLevelName(api));
  std::printf("\n|---|---|---|");
  for (size_t i = 0; i < apis.size(); ++i) std::printf("---:|");
  std::printf("\n");
  struct UnitRow {
    std::string device, tier, permutation;
    std::map<gfx::FeatureLevel, int> units;
  };
  std::vector<UnitRow> unitRows;
  for (const Config& c : configs) {
    if (!c.view) continue;
    for (const auto& [perm, units] : c.permutations) {
      const std::string tier = quality::tierName(c.view->tier.tier);
      auto it = std::find_if(unitRows.begin(), unitRows.end(), [&](const UnitRow& r) {
        return r.device == c.deviceName() && r.tier == tier && r.permutation == perm;
      });
      if (it == unitRows.end()) it = unitRows.insert(unitRows.end(), UnitRow{c.deviceName(), tier, perm, {}});
      it->units[c.view->level.level] = units;
    }
  }
  for (const UnitRow& r : unitRows) {
    std::printf("| %s | %s | %s |", r.device.c_str(), r.tier.c_str(), r.permutation.c_str());
    for (gfx::FeatureLevel api : apis) {
      auto u = r.units.find(api);
      std::printf(" %s |", u == r.units.end() ? "-" : std::to_string(u->second).c_str());
    }
    std::printf("\n");
  }
  std::printf("\n");
  for (const Config& c : configs) {
    if (!c.view) continue;
    for (const std::string& line : c.view->explanation())
      if (line.rfind("  because", 0) == 0 || line.rfind("shadow tier", 0) == 0)
        std::printf("%s: %s\n", c.name().c_str(), line.c_str());
  }
  for (auto it = configs.rbegin(); it != configs.rend(); ++it)
    if (it->view) destroy(*it->view);
  configs.clear();

  // --- ESM on gl3: shadow map size ----------------------------------------------------------
  if (mapSizes.empty()) return 0;
  render::ViewRequest request;
  request.api = gfx::FeatureLevel::Gl3;
  request.tier = quality::TierRequest::Esm;
  request.device = devices.front();
  request.width = width;
  request.height = height;
  auto view = render::setupView(*level, request);
  if (!view) {
    std::fprintf(stderr, "bench_frame: esm on gl3 (%s): %s\n", request.device.empty() ? "native" : request.device.c_str(),
                 view.message().c_str());
    return 2;
  }
  if (view->tier.tier != quality::ShadowTier::StaticEsm)
    std::printf("\nnote: esm on gl3 falls back to %s on this device\n", quality::tierName(view->tier.tier));
  struct SizeRun {
    int size = 0;
    std::unique_ptr<render::Renderer> renderer;
    Samples samples;
  };
  std::vector<SizeRun> runs;
  for (int size : mapSizes) {
    if (size > view->caps.maxTextureSize) {
      std::printf("map size %d: above this device's maximum texture size %d, skipped\n", size,
                  view->caps.maxTextureSize);
      continue;
    }
    render::RenderSettings settings = view->renderer->settings();
    settings.tier.shadowMapSize = size;
    auto r = render::Renderer::create(*level, settings);
    if (!r) {
      std::fprintf(stderr, "bench_frame: %s: map size %d: %s\n", input.c_str(), size, r.message().c_str());
      destroy(*view);
      return 2;
    }
    runs.push_back({size, std::move(*r), {}});
  }
  view->renderer.reset();  // the one setupView made (the profile's map size) is not measured
  const GLuint fbo = view->target->framebuffer();
  for (int pass = 0; pass < 2; ++pass)
    for (int f = 0; f < (pass == 0 ? warmup : frames); ++f)
      for (SizeRun& run : runs)
        if (Status s = timeFrame(*run.renderer, *cam, width, height, fbo, pass ? &run.samples : nullptr); !s) {
          std::fprintf(stderr, "bench_frame: %s: map size %d: %s\n", input.c_str(), run.size, s.message().c_str());
          runs.clear();
          destroy(*view);
          return 2;
        }
  std::printf("\n%s on gl3 (%s, %s), %dx%d, %d measured frames per size, round-robin:\n\n",
              quality::tierName(view->tier.tier), request.device.empty() ? "native" : request.device.c_str(),
              quality::storageName(view->tier.storage), width, height, frames);
  std::printf("| map | texel (m) | cpu med | cpu p90 | gpu med | frame med | frame / first row | casters |\n");
  std::printf("|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  const double frameFirst = runs.empty() ? -1.0 : samples::median(runs.front().samples.wall, -1.0);
  for (const SizeRun& run : runs) {
    char texel[32];
    std::snprintf(texel, sizeof texel, "%.3f", double(run.renderer->shadowProjection().texelWorld));
    std::printf("| %d | %s | %s | %s | %s | %s | %s | %d |\n", run.size, texel, ms(samples::median(run.samples.cpu, -1.0)).c_str(),
                ms(p90(run.samples.cpu)).c_str(), ms(samples::median(run.samples.gpu, -1.0)).c_str(),
                ms(samples::median(run.samples.wall, -1.0)).c_str(), ratio(samples::median(run.samples.wall, -1.0), frameFirst).c_str(),
                run.samples.casters);
  }
  view->context->makeCurrent();
  runs.clear();
  destroy(*view);
  return 0;
}
