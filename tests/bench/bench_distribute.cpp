// The distributed bake's wall time on this machine (docs/distributed.md "Measured"): a 4×4 grid
// of the gazebo (../shared/assets/gazebo, one mesh, 16 instances) baked by glimcook without
// the protocol and with --work-dir --shards N for each N, the levels compared byte for byte;
// per step the shard processes' and the merge's wall time, and a projection to more nodes
// from them.
//   build/bin/bench_distribute [--shards 1,2,4] [--nodes 16,64] [-- bake options]
// (default bake options: --quality draft --texels-per-meter 24 --bounces 2)
#include <sys/resource.h>
#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace {

namespace fs = std::filesystem;

struct Proc {
  int code = -1;
  std::string out;
  double seconds = 0.0;
  double cpu = 0.0;  // user + system of the command and everything it waited for
};

double childrenCpu() {
  rusage u{};
  getrusage(RUSAGE_CHILDREN, &u);
  return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) + 1e-6 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

Proc sh(const std::string& command) {
  Proc r;
  const double cpu0 = childrenCpu();
  const auto start = std::chrono::steady_clock::now();
  FILE* p = popen((command + " 2>/dev/null").c_str(), "r");
  if (!p) return r;
  char buf[4096];
  size_t n = 0;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) r.out.append(buf, n);
  const int status = pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  r.cpu = childrenCpu() - cpu0;
  return r;
}

std::string bytesOf(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::vector<int> parseList(const std::string& s) {
  std::vector<int> out;
  std::stringstream in(s);
  std::string item;
  while (std::getline(in, item, ',')) out.push_back(std::atoi(item.c_str()));
  return out;
}

// The gazebo's glTF with its one node placed 16 times, 1.5 m apart, and its buffer beside it.
bool writeGrid(const std::string& source, const std::string& dir) {
  std::ifstream in(source);
  nlohmann::json g = nlohmann::json::parse(in, nullptr, false);
  if (g.is_discarded()) return false;
  const nlohmann::json node = g["nodes"][0];
  g["nodes"] = nlohmann::json::array();
  nlohmann::json roots = nlohmann::json::array();
  for (int z = 0; z < 4; ++z)
    for (int x = 0; x < 4; ++x) {
      nlohmann::json n = node;
      n["name"] = "gazebo_" + std::to_string(x) + "_" + std::to_string(z);
      n["translation"] = {1.5 * (x - 1.5), 0.0, 1.5 * (z - 1.5)};
      roots.push_back(int(g["nodes"].size()));
      g["nodes"].push_back(n);
    }
  g["scenes"][0]["nodes"] = roots;
  std::error_code ec;
  fs::create_directories(dir, ec);
  fs::copy_file(fs::path(source).parent_path() / "gazebo.bin", fs::path(dir) / "gazebo.bin",
                fs::copy_options::overwrite_existing, ec);
  if (ec) return false;
  std::ofstream(dir + "/gazebo_4x4.gltf") << g.dump(1);
  return true;
}

struct StepTime {
  std::string label;
  int width = 0;
  double shards = 0.0, merge = 0.0;                 // wall
  double cpuMax = 0.0, cpuSum = 0.0, cpuMerge = 0.0;  // user + system
};

// "step 4 2 pass 2 round 0: shards 1.23 s, merge 0.45 s"
std::vector<StepTime> parseSteps(const std::string& out) {
  std::vector<StepTime> steps;
  std::stringstream in(out);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("step ", 0) != 0) continue;
    const size_t colon = line.find(": shards ");
    if (colon == std::string::npos) continue;
    StepTime s;
    std::istringstream head(line.substr(5, colon - 5));
    long ordinal = 0;
    int width = 0;
    head >> ordinal >> width;
    s.width = width;
    std::getline(head >> std::ws, s.label);
    std::sscanf(line.c_str() + colon, ": shards %lf s, merge %lf s; cpu: shards max %lf s, sum %lf s, merge %lf s",
                &s.shards, &s.merge, &s.cpuMax, &s.cpuSum, &s.cpuMerge);
    steps.push_back(s);
  }
  return steps;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<int> shardCounts = {1, 2, 4}, nodes = {16, 64};
  std::string options = "--quality draft --texels-per-meter 24 --bounces 2";
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--shards" && i + 1 < argc) {
      shardCounts = parseList(argv[++i]);
    } else if (a == "--nodes" && i + 1 < argc) {
      nodes = parseList(argv[++i]);
    } else if (a == "--") {
      options.clear();
      for (++i; i < argc; ++i) options += std::string(options.empty() ? "" : " ") + argv[i];
    } else {
      std::fprintf(stderr, "usage: bench_distribute [--shards 1,2,4] [--nodes 16,64] [-- bake options]\n");
      return 1;
    }
  }
  const std::string source = GLIM_SHARED_DIR "/assets/gazebo/gazebo.gltf";
  if (!fs::exists(source)) {
    std::printf("bench_distribute: skipped, %s is absent (../shared not checked out)\n", source.c_str());
    return 0;
  }
  char tmpl[] = "/tmp/glim-bench-distribute-XXXXXX";
  const std::string root = mkdtemp(tmpl);
  if (!writeGrid(source, root + "/scene")) {
    std::fprintf(stderr, "bench_distribute: cannot write the 4x4 gazebo scene into %s\n", root.c_str());
    return 2;
  }
  const std::string glimcook = std::string(GLIM_BIN_DIR) + "/glimcook", scene = root + "/scene/gazebo_4x4.gltf";
  std::printf("bench_distribute: 4x4 gazebo, bake options: %s\n", options.c_str());
  const Proc plain = sh(glimcook + " bake '" + scene + "' -o '" + root + "/plain.glim' " + options);
  if (plain.code != 0) {
    std::fprintf(stderr, "bench_distribute: the plain bake failed (exit %d)\n", plain.code);
    return 2;
  }
  const std::string plainBytes = bytesOf(root + "/plain.glim");
  std::printf("plain bake (no protocol): wall %.1f s, cpu %.1f s\n\n", plain.seconds, plain.cpu);
  std::printf("| shards | wall (s) | wall vs plain | cpu (s) | cpu vs plain | steps | shard cpu, critical path (s) | merges cpu (s) | protocol's share of the cpu | identical |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|\n");
  std::map<int, std::vector<StepTime>> perShards;
  std::map<int, double> walls;
  for (int n : shardCounts) {
    const std::string work = root + "/work" + std::to_string(n), out = root + "/s" + std::to_string(n) + ".glim";
    const Proc r = sh(glimcook + " bake '" + scene + "' -o '" + out + "' " + options + " --work-dir '" + work +
                      "' --shards " + std::to_string(n));
    if (r.code != 0) {
      std::fprintf(stderr, "bench_distribute: --shards %d failed (exit %d)\n", n, r.code);
      return 2;
    }
    const auto steps = parseSteps(r.out);
    double critical = 0.0, merges = 0.0;
    for (const StepTime& st : steps) {
      critical += st.cpuMax;
      merges += st.cpuMerge;
    }
    perShards[n] = steps;
    walls[n] = r.seconds;
    // What the protocol adds to the bake's work (start-ups, replays, merges, file I/O), as a
    // share of the protocol bake's cpu.
    const double overhead = r.cpu > 0 ? std::max(0.0, r.cpu - plain.cpu) / r.cpu : 0.0;
    std::printf("| %d | %.1f | %.2f× | %.1f | %.2f× | %zu | %.1f | %.1f | %.0f %% | %s |\n", n, r.seconds,
                r.seconds / plain.seconds, r.cpu, r.cpu / plain.cpu, steps.size(), critical, merges, 100.0 * overhead,
                bytesOf(out) == plainBytes ? "yes" : "NO");
  }
  // Projection from cpu times (steadier than wall times on a shared machine): per step, a
  // shard's cpu = fixed (start-up, import, replay) + work / shards. The fit takes the 1-shard
  // run and the run with the most shards; nodes like this one (2 cores, one shard each,
  // perfect threading of the captures, the fixed part serial), merges on one of them.
  const int most = shardCounts.empty() ? 1 : *std::max_element(shardCounts.begin(), shardCounts.end());
  if (most > 1 && perShards.count(1) && perShards.count(most) && perShards[1].size() == perShards[most].size()) {
    double fixed = 0.0, work = 0.0, merges = 0.0;
    for (size_t i = 0; i < perShards[1].size(); ++i) {
      const StepTime& a = perShards[1][i];
      const StepTime& b = perShards[most][i];
      const double one = a.cpuSum, mean = b.width > 0 ? b.cpuSum / double(b.width) : b.cpuSum;
      const double k = double(std::max(1, b.width));
      const double w = k > 1.0 ? std::max(0.0, (one - mean) / (1.0 - 1.0 / k)) : 0.0;
      work += w;
      fixed += std::max(0.0, one - w);
      merges += a.cpuMerge;
    }
    std::printf("\nfit from 1 and %d shards (cpu): fixed per-process part %.1f s over all steps, divisible capture work "
                "%.1f s, merges %.1f s\n\n| nodes (2 cores each) | projected wall (s) | vs the plain bake on one node |\n|---|---|---|\n",
                most, fixed, work, merges);
    for (int n : nodes) {
      const double t = fixed + work / (2.0 * double(n)) + merges;
      std::printf("| %d | %.1f | %.1f× |\n", n, t, plain.cpu / 2.0 / t);
    }
  }
  std::error_code ec;
  fs::remove_all(root, ec);
  return 0;
}
