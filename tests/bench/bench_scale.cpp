// Bake cost against scene size: lightmapper.h's gazebo (../shared/assets/gazebo) placed on an
// N × N grid in memory (one glTF mesh, N² instances, a gap between neighbours so that none
// overlaps), baked by bakeLevel (what `glimcook bake` runs) at the given quality and density.
// Prints one row per N and mode: valid texels, rays, time per stage, rays/s, time per valid
// texel, peak memory and memory per texel, and each row's time per texel against N = 1's.
//
// build/bin/bench_scale [--n 1,2,4,8] [--quality draft|default|high] [--texels-per-meter 64]
//                       [--threads 2] [--pitch M] [--modes instanced,flat] [--bounces N|auto] [--verbose]
//                       [--against-plain P]
//
// modes: "instanced" bakes with --instancing on (the repeated mesh is one Embree sub-scene
// referenced by every instance); "flat" with --instancing off (every instance's triangles copied
// into one world-space scene, the bake before instancing). A mode may end in "+settled": the bounce
// tail's earlier rule, under which only series whose ratio has settled get a tail (no ceiling from
// the scene's settled series: RadiosityOptions::tailCeiling off), kept as a row of the same run.
//
// --bounces N fixes the pass count (default auto, as the bake's): with a fixed count the time
// per ray is compared over the same passes, apart from the growth in passes as the grid closes in.
//
// --census (instead of bakes) traces, from 4,000 points on the gazebo nearest the grid's centre,
// 972 hemisphere rays each (the later passes' count at draft) and prints for every N and mode the
// share of rays that hit geometry and the CPU ns per ray of closest-hit rays (with a constant
// radiance at hits: traversal and the capture's own work, no shading) and of occlusion rays
// (pass 1's sky rays): what a ray costs as the neighbours close in, apart from the shading and the
// pass count. The last two columns trace 48 closest-hit rays a point (the later passes' count),
// in coherent packets and in incoherent ones (EmbreeSceneOptions::incoherentBelowRays).
//
// --verbose prints each bake's passes (rays, captured and interpolated texels) on stderr.
//
// --against-plain P bakes every row a second time as the plain series of P bounces (no tail,
// the same passes up to where the row's bake stopped: the same seeds and ray counts) and prints
// on stderr, per valid texel, the relative error of the row's irradiance (luma) against it: RMS,
// max, mean, and the error of the total. What the tail and the stopping rule leave, not noise.
//
// Times are CPU seconds of the whole process (all threads) divided by the thread count: on a
// shared machine they estimate the wall time of an idle one; the wall column shows the load.
//
// Every row runs in a child process of its own (this program again, with --child), so that its
// peak resident set (VmHWM) is that bake's alone. The memory columns: the child's peak, and the
// bake's share of it (peak − the resident set just before bakeLevel, with the scene built)
// divided by the valid texels.
#include <sys/resource.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include <atomic>

#include "cooker/bake/bake_level.h"
#include "cooker/capture/embree_capture.h"
#include "cooker/import/import.h"
#include "cooker/plan/lightmap_policy.h"
#include "tests/support/gazebo_grid.h"
#include "tests/support/lightmap_error.h"
#include "tests/support/surface_points.h"

namespace {

using namespace glim::cook;

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  for (std::string item; std::getline(ss, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

// A "Vm...:" line of /proc/self/status, in KiB (0 where there is none).
long statusKiB(const char* key) {
  std::ifstream in("/proc/self/status");
  std::string line;
  const size_t n = std::strlen(key);
  while (std::getline(in, line))
    if (line.compare(0, n, key) == 0) return std::atol(line.c_str() + n);
  return 0;
}

double cpuSeconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) + 1e-6 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

int usage(const char* why) {
  std::fprintf(stderr,
               "bench_scale: %s\nusage: bench_scale [--n 1,2,4,8] [--quality draft|default|high] "
               "[--texels-per-meter T] [--threads T] [--pitch M] [--modes instanced,flat] [--bounces N|auto] "
               "[--verbose]\n",
               why);
  return 1;
}

struct Config {
  BakeQuality quality = BakeQuality::Draft;
  float texelsPerMeter = 64.0f;
  int threads = 2;
  float pitch = 0.0f;  // metres between instance origins; 0 = 1.5 × the gazebo's footprint
  int bounces = -1;    // -1 = auto
  int againstPlain = 0;  // --against-plain P; 0 = none
};

// One bake of the N × N grid; prints "row KEY=VALUE ..." on stdout.
int runCensus(const Scene& scene, int n, bool instancing, int threads);

int runChild(const Config& cfg, int n, bool instancing, bool tailCeiling, bool verbose, bool census) {
  const std::string path = GLIM_SHARED_DIR "/assets/gazebo/gazebo.gltf";
  auto imported = importScene(path);
  if (!imported) {
    std::fprintf(stderr, "bench_scale: %s\n", imported.message().c_str());
    return 2;
  }
  Scene scene = std::move(*imported);
  const float pitch = glim::test::gridTheGazebo(scene, n, cfg.pitch);
  if (!(pitch > 0.0f)) {
    std::fprintf(stderr, "bench_scale: %s: expected one node with the gazebo mesh, found %zu\n", path.c_str(),
                 scene.instances.size());
    return 2;
  }
  size_t triangles = 0;
  for (const Instance& inst : scene.instances)
    for (const Primitive& p : scene.meshes[size_t(inst.mesh)].primitives) triangles += p.triangleCount();

  if (census) return runCensus(scene, n, instancing, cfg.threads);

  BakeOptions options;
  options.quality = cfg.quality;
  options.texelsPerMeter = cfg.texelsPerMeter;
  options.threads = cfg.threads;
  options.instancing = instancing;
  options.bounces = cfg.bounces;
  auto prepared = prepareLightmaps(scene, options);
  if (!prepared) {
    std::fprintf(stderr, "bench_scale: %s\n", prepared.message().c_str());
    return 2;
  }
  const long rssBefore = statusKiB("VmRSS:");
  const double cpuBefore = cpuSeconds();
  BakeReport report;
  BakeHooks hooks;
  hooks.adjustRadiosity = [tailCeiling](RadiosityOptions& ro) { ro.tailCeiling = tailCeiling; };
  std::vector<BakeReport> reports;
  BakeDetail detail;
  auto levels = bakeLevels(scene, options, {options.pack.target}, reports, cfg.againstPlain > 0 ? &detail : nullptr, &hooks);
  if (!levels) {
    std::fprintf(stderr, "bench_scale: %s\n", levels.message().c_str());
    return 2;
  }
  report = std::move(reports.front());
  // The row's own cost, before the comparison's bake.
  const double cpu = cpuSeconds() - cpuBefore;
  const long hwm = statusKiB("VmHWM:");
  if (cfg.againstPlain > 0) {
    BakeHooks plainHooks;
    plainHooks.adjustRadiosity = [&cfg](RadiosityOptions& ro) {
      ro.bounceExtrapolation = false;
      ro.bounces = cfg.againstPlain;
    };
    BakeDetail plain;
    std::vector<BakeReport> plainReports;
    auto plainLevels = bakeLevels(scene, options, {options.pack.target}, plainReports, &plain, &plainHooks);
    if (!plainLevels) {
      std::fprintf(stderr, "bench_scale: the plain series: %s\n", plainLevels.message().c_str());
      return 2;
    }
    const glim::test::RelativeError e = glim::test::relativeIrradianceError(detail, plain);
    std::fprintf(stderr, "  N=%d against the plain series of %d bounces (%zu passes here): %zu texels, relative error RMS %.3f %%, "
                 "max %.3f %%, mean %+.3f %%, of the total %+.3f %%\n",
                 n, cfg.againstPlain, report.passes.size(), e.texels, 100.0 * e.rms, 100.0 * e.worst, 100.0 * e.mean,
                 100.0 * e.total);
  }
  std::map<std::string, double> wall, cpuOf;
  for (const BakeStage& s : report.stages) {
    wall[s.name] += s.seconds;
    cpuOf[s.name] += s.cpuSeconds;
  }
  const uint64_t lightmapRays = report.work.emissiveRays + report.work.bounceRays;
  if (verbose)
    for (const PassReport& p : report.passes)
      std::fprintf(stderr, "  N=%d pass %d: %llu rays (%.0f per captured point), %zu captured (%zu at edges, %zu by value), "
                   "%zu interpolated, %.3g %% of the energy, %.2f s wall, %.0f wall ns per ray\n",
                   n, p.pass, (unsigned long long)p.rays, p.captured ? double(p.rays) / double(p.captured) : 0.0, p.captured,
                   p.refinedAtEdges, p.refinedByValue, p.interpolated, 100.0 * p.relativeGain, p.seconds,
                   p.rays ? 1e9 * p.seconds / double(p.rays) : 0.0);
  if (verbose)
    for (const std::string& note : report.notes) std::fprintf(stderr, "  N=%d note: %s\n", n, note.c_str());
  std::printf("row n=%d instancing=%d instances=%zu triangles=%zu pitch=%.4f valid=%zu pages=%d pagesize=%d "
              "rays=%llu probe_rays=%llu passes=%zu scene_s=%.4f texels_s=%.4f radiosity_s=%.4f total_s=%.4f "
              "scene_cpu=%.4f texels_cpu=%.4f radiosity_cpu=%.4f cpu_s=%.4f rss_before_kib=%ld hwm_kib=%ld\n",
              n, instancing ? 1 : 0, scene.instances.size(), triangles, double(pitch), report.validTexels, report.pages,
              report.pageSize, (unsigned long long)lightmapRays, (unsigned long long)report.work.probeRays,
              report.passes.size(), wall["ray-tracing scene"], wall["texels"], wall["radiosity"], report.seconds,
              cpuOf["ray-tracing scene"], cpuOf["texels"], cpuOf["radiosity"], cpu, rssBefore, hwm);
  return 0;
}

// --census: rays from the centre gazebo into the grid (see the header).
int runCensus(const Scene& scene, int n, bool instancing, int threads) {
  const size_t centre = size_t(n / 2) * size_t(n) + size_t(n / 2);
  const Instance& inst = scene.instances[centre];
  std::vector<CapturePoint> points;
  for (const Primitive& p : scene.meshes[size_t(inst.mesh)].primitives)
    for (CapturePoint c : glim::test::surfacePoints(p, 4000)) {
      c.position = glm::vec3(inst.transform * glm::vec4(c.position, 1.0f));
      c.normal = glm::normalize(glm::mat3(inst.transform) * c.normal);
      points.push_back(c);
    }
  EmbreeSceneOptions eo;
  eo.instancing = instancing;
  eo.incoherentBelowRays = 0;  // every packet coherent (the sparse comparison below sets it)
  auto capture = makeEmbreeCapture(scene, eo);
  if (!capture) {
    std::fprintf(stderr, "bench_scale: %s\n", capture.message().c_str());
    return 2;
  }
  CaptureOptions co;
  co.sampler = CaptureSampler::Hemisphere;
  co.hemisphereSamples = 3 * 18 * 18;
  co.threads = threads;
  std::atomic<uint64_t> hits{0}, all{0};
  const RadianceFn count = [&](const SurfaceHit& h, const glm::vec3&) {
    ++all;
    if (h.kind != SurfaceHit::Kind::Miss) ++hits;
    return glm::vec3(1.0f);
  };
  (*capture)->capture(points, count, co);
  const RadianceFn constant = [](const SurfaceHit&, const glm::vec3&) { return glm::vec3(1.0f); };
  double t0 = cpuSeconds();
  const CaptureResult closest = (*capture)->capture(points, constant, co);
  const double closestS = cpuSeconds() - t0;
  co.occlusionOnly = true;
  t0 = cpuSeconds();
  const CaptureResult occl = (*capture)->capture(points, constant, co);
  const double occlS = cpuSeconds() - t0;
  // Sparse points (the later passes' 48 rays at draft), closest hits: coherent packets, then
  // incoherent ones (EmbreeSceneOptions::incoherentBelowRays).
  co.occlusionOnly = false;
  co.hemisphereSamples = 48;
  t0 = cpuSeconds();
  const CaptureResult sparseCoherent = (*capture)->capture(points, constant, co);
  const double sparseCoherentS = cpuSeconds() - t0;
  eo.incoherentBelowRays = 100;
  auto incoherent = makeEmbreeCapture(scene, eo);
  if (!incoherent) return 2;
  t0 = cpuSeconds();
  const CaptureResult sparseIncoherent = (*incoherent)->capture(points, constant, co);
  const double sparseIncoherentS = cpuSeconds() - t0;
  auto perRay = [](double s, const CaptureResult& r) { return 1e9 * s / double(std::max<uint64_t>(1, r.stats.rays)); };
  std::printf("| %d | %s | %zu | %llu | %.1f %% | %.1f | %.1f | %.1f | %.1f |\n", n, instancing ? "instanced" : "flat",
              points.size(), (unsigned long long)closest.stats.rays,
              100.0 * double(hits) / double(std::max<uint64_t>(1, all)), perRay(closestS, closest), perRay(occlS, occl),
              perRay(sparseCoherentS, sparseCoherent), perRay(sparseIncoherentS, sparseIncoherent));
  return 0;
}

struct Row {
  std::map<std::string, double> v;
  double operator[](const char* k) const {
    auto it = v.find(k);
    return it == v.end() ? 0.0 : it->second;
  }
};

bool parseRow(const std::string& line, Row& row) {
  if (line.compare(0, 4, "row ") != 0) return false;
  std::stringstream ss(line.substr(4));
  for (std::string kv; ss >> kv;) {
    const size_t eq = kv.find('=');
    if (eq != std::string::npos) row.v[kv.substr(0, eq)] = std::atof(kv.c_str() + eq + 1);
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  Config cfg;
  std::vector<int> sizes = {1, 2, 4, 8};
  std::vector<std::string> modes = {"instanced", "flat"};
  int childN = 0;
  bool verbose = false, census = false;
  std::string childMode, qualityName = "draft";
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--verbose") {
      verbose = true;
      continue;
    }
    if (a == "--census") {
      census = true;
      continue;
    }
    const char* v = i + 1 < argc ? argv[i + 1] : nullptr;
    if (!v) return usage(("missing value after " + a).c_str());
    ++i;
    if (a == "--n") {
      sizes.clear();
      for (const std::string& s : split(v)) sizes.push_back(std::max(1, std::atoi(s.c_str())));
    } else if (a == "--quality") {
      qualityName = v;
      if (qualityName == "draft") cfg.quality = BakeQuality::Draft;
      else if (qualityName == "default") cfg.quality = BakeQuality::Default;
      else if (qualityName == "high") cfg.quality = BakeQuality::High;
      else return usage("--quality must be draft, default or high");
    } else if (a == "--texels-per-meter") {
      cfg.texelsPerMeter = float(std::atof(v));
    } else if (a == "--threads") {
      cfg.threads = std::max(1, std::atoi(v));
    } else if (a == "--bounces") {
      if (std::string(v) == "auto") cfg.bounces = -1;
      else if ((cfg.bounces = std::atoi(v)) < 1) return usage("--bounces takes a count of at least 1 or auto");
    } else if (a == "--against-plain") {
      if ((cfg.againstPlain = std::atoi(v)) < 1) return usage("--against-plain takes a bounce count of at least 1");
    } else if (a == "--pitch") {
      cfg.pitch = float(std::atof(v));
    } else if (a == "--modes") {
      modes = split(v);
      for (const std::string& m : modes)
        if (m != "instanced" && m != "flat" && m != "instanced+settled" && m != "flat+settled")
          return usage("--modes takes instanced and/or flat, each optionally with +settled");
    } else if (a == "--child") {
      childN = std::max(1, std::atoi(v));
    } else if (a == "--child-mode") {
      childMode = v;
    } else {
      return usage(("unknown option " + a).c_str());
    }
  }
  if (!(cfg.texelsPerMeter > 0.0f)) return usage("--texels-per-meter must be positive");
  if (childN > 0)
    return runChild(cfg, childN, childMode.rfind("flat", 0) != 0, childMode.find("+settled") == std::string::npos, verbose,
                    census);
  if (census) {
    std::printf("bench_scale --census: rays from the centre gazebo, 972 hemisphere rays per point, %d threads, CPU time\n",
                cfg.threads);
    std::printf("| N | mode | points | rays | hit geometry | closest-hit ns per ray | occlusion ns per ray | "
                "48 rays a point: coherent ns per ray | incoherent ns per ray |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|\n");
    std::fflush(stdout);
    const std::string self = std::filesystem::canonical("/proc/self/exe").string();
    for (int n : sizes)
      for (const std::string& mode : modes) {
        const std::string cmd = "'" + self + "' --census --child " + std::to_string(n) + " --child-mode " + mode +
                                " --threads " + std::to_string(cfg.threads) + " --pitch " + std::to_string(cfg.pitch);
        if (std::system(cmd.c_str()) != 0) return 2;
        std::fflush(stdout);
      }
    return 0;
  }

  if (!std::filesystem::exists(GLIM_SHARED_DIR "/assets/gazebo/gazebo.gltf")) {
    std::printf("bench_scale: skipped, %s is absent (../shared not checked out)\n",
                GLIM_SHARED_DIR "/assets/gazebo/gazebo.gltf");
    return 0;
  }
  std::printf("bench_scale: gazebo on an N x N grid, %s, %.0f texels/m, %d threads, bounces %s, one child process per row\n",
              qualityName.c_str(), double(cfg.texelsPerMeter), cfg.threads,
              cfg.bounces < 0 ? "auto" : std::to_string(cfg.bounces).c_str());
  // The machine is shared: CPU seconds (all threads) / threads estimate the wall time on an idle
  // one, so the per-texel and per-ray figures are CPU ones; the wall column shows the load.
  std::printf("| N | mode | instances | triangles | valid texels | rays | rays per texel | passes | texels s | "
              "radiosity s | total s | total wall s | Mrays/s | µs per valid texel | ÷ first N | ns per ray | "
              "peak RSS MB | bake bytes per texel |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  std::fflush(stdout);
  std::map<std::string, double> perTexelAtOne;  // mode -> µs per texel at the smallest N
  const std::string self = std::filesystem::canonical("/proc/self/exe").string();
  for (int n : sizes) {
    for (const std::string& mode : modes) {
      char cmd[1024];
      std::snprintf(cmd, sizeof cmd, "'%s' --child %d --child-mode %s --quality %s --texels-per-meter %g --threads %d --pitch %g --bounces %s%s%s",
                    self.c_str(), n, mode.c_str(), qualityName.c_str(), double(cfg.texelsPerMeter), cfg.threads,
                    double(cfg.pitch), cfg.bounces < 0 ? "auto" : std::to_string(cfg.bounces).c_str(), verbose ? " --verbose" : "",
                    cfg.againstPlain > 0 ? (" --against-plain " + std::to_string(cfg.againstPlain)).c_str() : "");
      FILE* pipe = popen(cmd, "r");
      if (!pipe) {
        std::fprintf(stderr, "bench_scale: cannot run %s\n", cmd);
        return 2;
      }
      Row row;
      bool found = false;
      char buf[4096];
      while (std::fgets(buf, sizeof buf, pipe))
        if (parseRow(buf, row)) found = true;
      const int status = pclose(pipe);
      if (!found || status != 0) {
        std::fprintf(stderr, "bench_scale: the child for N=%d (%s) failed (status %d)\n", n, mode.c_str(), status);
        return 2;
      }
      const double t = double(cfg.threads);
      const double valid = row["valid"], rays = row["rays"];
      const double texelsS = row["texels_cpu"] / t, radiosityS = row["radiosity_cpu"] / t, totalS = row["cpu_s"] / t;
      const double perTexel = valid > 0 ? 1e6 * totalS / valid : 0.0;
      if (!perTexelAtOne.count(mode)) perTexelAtOne[mode] = perTexel;
      const double bakeBytes = 1024.0 * (row["hwm_kib"] - row["rss_before_kib"]);
      std::printf("| %d | %s | %.0f | %.0f | %.0f | %.1f M | %.0f | %.0f | %.2f | %.2f | %.2f | %.1f | %.2f | %.1f | %.2f | "
                  "%.0f | %.0f | %.0f |\n",
                  n, mode.c_str(), row["instances"], row["triangles"], valid, rays * 1e-6, valid > 0 ? rays / valid : 0.0,
                  row["passes"], texelsS, radiosityS, totalS, row["total_s"], radiosityS > 0 ? rays / radiosityS * 1e-6 : 0.0,
                  perTexel, perTexelAtOne[mode] > 0 ? perTexel / perTexelAtOne[mode] : 0.0,
                  rays > 0 ? 1e9 * row["radiosity_cpu"] / rays : 0.0, row["hwm_kib"] / 1024.0,
                  valid > 0 ? bakeBytes / valid : 0.0);
      std::fflush(stdout);
    }
  }
  return 0;
}
