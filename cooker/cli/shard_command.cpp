// glimcook shard init|next|run|merge: the steps of a distributed bake (docs/distributed.md),
// and the local driver behind glimcook bake --work-dir DIR --shards N that runs them with a
// worker process per shard on this machine.
//   glimcook shard init DIR SCENE -o LEVEL.glim|OUTDIR [bake options]   write the manifest, find the first step
//   glimcook shard next DIR                          print the next step: "ORDINAL WIDTH LABEL", or "done"
//   glimcook shard run DIR --step S [--index I]      shard I of step S (I from SLURM_PROCID or JOB_COMPLETION_INDEX)
//   glimcook shard merge DIR --step S                assemble step S, find the next one
// Exit codes: 0 done (or nothing left for this shard), 1 usage or out of order, 2 a missing or
// refused work file (named) or a failed bake.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>

#include "cooker/cli/commands.h"
#include "cooker/distribute/local_workers.h"
#include "cooker/distribute/work_dir.h"
#include "cooker/parallel/parallel_for.h"
#include "cooker/pack/write_level_file.h"
#include "cooker/plan/option_table.h"

namespace glim::cli {

namespace {

namespace fs = std::filesystem;
using distribute::Manifest;
using distribute::StepMode;
using distribute::StepState;
using distribute::WorkOp;

constexpr const char* kUsage =
    "usage: glimcook shard init DIR SCENE -o LEVEL.glim|OUTDIR [--shards N] [bake options]\n"
    "       glimcook shard next DIR\n"
    "       glimcook shard run DIR --step S [--index I] [--threads T]\n"
    "       glimcook shard merge DIR --step S [--threads T]\n"
    "The steps of a distributed bake (docs/distributed.md); glimcook bake --work-dir DIR --shards N runs them all.\n";

int usage(const std::string& why) {
  std::fprintf(stderr, "glimcook shard: %s\n%s", why.c_str(), kUsage);
  return 1;
}

// The bake a work directory holds, ready to replay.
struct Job {
  std::string dir;
  Manifest manifest;
  cook::BakeOptions options;
  std::vector<format::Target> targets;
  std::optional<cook::Scene> scene;
};

Result<cook::BakeOptions> parseArgs(const std::vector<std::string>& args) {
  std::vector<std::string> storage = {"glimcook"};
  storage.insert(storage.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& s : storage) argv.push_back(s.data());
  cook::BakeOptions options;
  std::vector<std::string> rest;
  if (Status st = cook::parseBakeArgs(int(argv.size()), argv.data(), 1, options, rest, {}, {}); !st) return st.error();
  if (!rest.empty()) return makeError("unexpected argument " + rest.front());
  return options;
}

// Loads the manifest and imports its scene; `exitCode` says why not.
std::optional<Job> loadJob(const std::string& dir, int threads, int& exitCode) {
  Job job;
  job.dir = dir;
  auto m = distribute::readManifest(dir);
  if (!m) {
    std::fprintf(stderr, "glimcook shard: %s\n", m.message().c_str());
    exitCode = 2;
    return std::nullopt;
  }
  job.manifest = *m;
  auto options = parseArgs(m->args);
  if (!options) {
    std::fprintf(stderr, "glimcook shard: %s/manifest.gwk: %s\n", dir.c_str(), options.message().c_str());
    exitCode = 2;
    return std::nullopt;
  }
  job.options = *options;
  if (threads > 0) job.options.threads = threads;
  job.targets = job.options.targets;
  if (job.targets.empty()) job.targets.push_back(job.options.pack.target);
  if (job.targets.size() != m->outputs.size()) {
    std::fprintf(stderr, "glimcook shard: %s/manifest.gwk: %zu targets but %zu outputs\n", dir.c_str(), job.targets.size(),
                 m->outputs.size());
    exitCode = 2;
    return std::nullopt;
  }
  job.scene = importForBake("shard", m->scene, job.options, false, exitCode);
  if (!job.scene) return std::nullopt;
  return job;
}

Result<StepState> currentState(const Job& job) {
  auto s = distribute::readState(job.dir);
  if (!s) return s.error();
  if (s->manifest != job.manifest.key())
    return makeError(job.dir + "/state.gwk: belongs to another bake than " + job.dir + "/manifest.gwk (run glimcook shard init again)");
  return s;
}

StepState stateAt(const Job& job, const distribute::StepOutcome& out) {
  StepState s;
  s.op = out.boundary.op;
  s.width = s.op.kind == WorkOp::Kind::Capture ? job.manifest.shards : 1;
  s.manifest = job.manifest.key();
  return s;
}

// Replays to the first operation that needs work and records it as the next step.
Result<StepState> advance(const Job& job) {
  cook::BakeOptions options = job.options;
  options.dumpDir.clear();
  auto out = distribute::replayBake(job.dir, *job.scene, options, job.targets, StepMode::Advance, 0, 0, 1);
  if (!out) return out.error();
  StepState s = stateAt(job, *out);
  if (Status st = distribute::writeState(job.dir, s); !st) return st.error();
  return s;
}

void printLevels(const std::vector<format::Level>& levels, const std::vector<cook::BakeReport>& reports,
                 const Manifest& m, const cook::BakeOptions& options) {
  for (size_t t = 0; t < levels.size(); ++t) {
    for (const auto& w : reports[t].warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
    printBakeReport(m.outputs[t], levels[t], reports[t], options);
  }
}

struct StepRun {
  int exitCode = 0;
  std::vector<distribute::OpRecord> ops;  // Merge: what the replay met
  uint64_t rays = 0;
};

// Shard `index` of step `step`.
StepRun runStep(const Job& job, uint64_t step, int index) {
  StepRun r;
  auto state = currentState(job);
  if (!state) {
    std::fprintf(stderr, "glimcook shard run: %s\n", state.message().c_str());
    r.exitCode = 2;
    return r;
  }
  if (state->op.kind == WorkOp::Kind::Done || step < state->op.ordinal) {
    std::printf("step %llu: merged already, nothing to do\n", (unsigned long long)step);
    return r;
  }
  if (step > state->op.ordinal) {
    std::fprintf(stderr, "glimcook shard run: step %llu is not next: the next step is %s\n", (unsigned long long)step,
                 describeStep(*state).c_str());
    r.exitCode = 1;
    return r;
  }
  if (index < 0 || index >= state->width) {
    if (index >= state->width && state->width < job.manifest.shards) return r;  // a one-process step: shard 0 does it
    std::fprintf(stderr, "glimcook shard run: --index %d is outside the step's %d shards\n", index, state->width);
    r.exitCode = 1;
    return r;
  }
  cook::BakeOptions options = job.options;
  if (state->op.kind != WorkOp::Kind::Pack) options.dumpDir.clear();  // --dump: written by the pack step alone
  auto out = distribute::replayBake(job.dir, *job.scene, options, job.targets, StepMode::Run, step, index,
                                    state->width);
  if (!out) {
    std::fprintf(stderr, "glimcook shard run: %s\n", out.message().c_str());
    r.exitCode = 2;
    return r;
  }
  r.rays = out->raysTraced;
  if (out->completed) {
    for (size_t t = 0; t < out->levels.size(); ++t)
      if (auto st = pack::writeLevelFile(out->levels[t], job.manifest.outputs[t]); !st) {
        std::fprintf(stderr, "glimcook shard run: %s\n", st.message().c_str());
        r.exitCode = 2;
        return r;
      }
    printLevels(out->levels, out->reports, job.manifest, job.options);
  }
  return r;
}

// Assembles step `step` and records the next one.
StepRun mergeStep(const Job& job, uint64_t step, StepState* next) {
  StepRun r;
  auto state = currentState(job);
  if (!state) {
    std::fprintf(stderr, "glimcook shard merge: %s\n", state.message().c_str());
    r.exitCode = 2;
    return r;
  }
  if (state->op.kind == WorkOp::Kind::Done || step < state->op.ordinal) {
    std::printf("step %llu: merged already\n", (unsigned long long)step);
    if (next) *next = *state;
    return r;
  }
  if (step > state->op.ordinal) {
    std::fprintf(stderr, "glimcook shard merge: step %llu is not next: the next step is %s\n", (unsigned long long)step,
                 describeStep(*state).c_str());
    r.exitCode = 1;
    return r;
  }
  if (state->op.kind == WorkOp::Kind::Pack) {
    for (const std::string& o : job.manifest.outputs)
      if (!fs::exists(o)) {
        std::fprintf(stderr, "glimcook shard merge: %s: missing: the pack step has not written it\n", o.c_str());
        r.exitCode = 2;
        return r;
      }
  }
  cook::BakeOptions options = job.options;
  options.dumpDir.clear();
  auto out = distribute::replayBake(job.dir, *job.scene, options, job.targets, StepMode::Merge, step, 0,
                                    state->width);
  if (!out) {
    std::fprintf(stderr, "glimcook shard merge: %s\n", out.message().c_str());
    r.exitCode = 2;
    return r;
  }
  StepState s = stateAt(job, *out);
  if (Status st = distribute::writeState(job.dir, s); !st) {
    std::fprintf(stderr, "glimcook shard merge: %s\n", st.message().c_str());
    r.exitCode = 2;
    return r;
  }
  r.ops = out->ops;
  if (next) *next = s;
  return r;
}

int indexFromEnvironment() {
  for (const char* name : {"SLURM_PROCID", "JOB_COMPLETION_INDEX"})
    if (const char* v = std::getenv(name); v && *v) return std::atoi(v);
  return -1;
}

// "pass 2 round 1" -> "pass 2"; "probes: lighting" -> "probes".
std::string stageOf(const std::string& label) {
  if (label.rfind("pass ", 0) == 0) return label.substr(0, label.find(" round"));
  return label.substr(0, label.find(':'));
}

}  // namespace

int runDistributedBake(const std::string& scenePath, const std::vector<std::string>& outputs,
                       const std::vector<std::string>& args, const cook::BakeOptions& options) {
  const std::string dir = options.workDir;
  Manifest m;
  m.scene = fs::absolute(scenePath).lexically_normal().string();
  for (const std::string& o : outputs) m.outputs.push_back(fs::absolute(o).lexically_normal().string());
  m.args = args;
  m.shards = std::max(1, options.shards);
  if (options.resume) {
    auto old = distribute::readManifest(dir);
    if (!old) {
      std::fprintf(stderr, "glimcook bake: --resume: %s\n", old.message().c_str());
      return 2;
    }
    if (old->key() != m.key()) {
      std::fprintf(stderr,
                   "glimcook bake: --resume: %s holds another bake (its scene, outputs, options or shards differ); "
                   "drop --resume to bake this one there (steps whose inputs did not change are reused)\n",
                   dir.c_str());
      return 1;
    }
  } else if (Status st = distribute::writeManifest(dir, m); !st) {
    std::fprintf(stderr, "glimcook bake: %s\n", st.message().c_str());
    return 2;
  }
  int exitCode = 0;
  const unsigned cores = unsigned(cook::resolveThreads(0));  // split between the step's worker processes
  auto job = loadJob(dir, options.threads, exitCode);
  if (!job) return exitCode;
  const std::string self = distribute::selfExecutable();

  auto state = currentState(*job);
  if (!state || !options.resume) state = advance(*job);
  if (!state) {
    std::fprintf(stderr, "glimcook bake: %s\n", state.message().c_str());
    return 2;
  }
  std::printf("work dir %s: %d shard(s) per capture step, resuming at step %s\n", dir.c_str(), m.shards,
              describeStep(*state).c_str());
  std::fflush(stdout);

  const auto start = std::chrono::steady_clock::now();
  double shardSeconds = 0.0, mergeSeconds = 0.0;
  std::vector<WorkOp> ran;
  uint64_t raysThisBake = 0;
  std::vector<distribute::OpRecord> all;
  while (state->op.kind != WorkOp::Kind::Done) {
    const StepState step = *state;
    const int threads = options.threads > 0 ? options.threads : int(std::max(1u, cores / unsigned(step.width)));
    std::vector<std::vector<std::string>> commands;
    for (int i = 0; i < step.width; ++i)
      commands.push_back({self, "shard", "run", dir, "--step", std::to_string(step.op.ordinal), "--index",
                          std::to_string(i), "--threads", std::to_string(threads)});
    const auto t0 = std::chrono::steady_clock::now();
    const auto exits = distribute::runWorkers(commands);
    const auto t1 = std::chrono::steady_clock::now();
    for (size_t i = 0; i < exits.size(); ++i)
      if (exits[i].code != 0) {
        std::fprintf(stderr, "glimcook bake: shard %zu of step %s: %s (the work dir keeps what is done: --resume)\n", i,
                     describeStep(step).c_str(), exits[i].describe().c_str());
        return 2;
      }
    StepState next;
    const double cpu0 = distribute::processCpuSeconds();
    StepRun merged = mergeStep(*job, step.op.ordinal, &next);
    const double mergeCpu = distribute::processCpuSeconds() - cpu0;
    const auto t2 = std::chrono::steady_clock::now();
    if (merged.exitCode != 0) return merged.exitCode;
    shardSeconds += std::chrono::duration<double>(t1 - t0).count();
    mergeSeconds += std::chrono::duration<double>(t2 - t1).count();
    ran.push_back(step.op);
    for (const auto& rec : merged.ops)
      if (rec.op.ordinal == step.op.ordinal && rec.op.kind == WorkOp::Kind::Capture) raysThisBake += rec.rays;
    if (!merged.ops.empty()) all = merged.ops;
    double cpuMax = 0.0, cpuSum = 0.0;
    for (const auto& e : exits) {
      cpuMax = std::max(cpuMax, e.cpuSeconds);
      cpuSum += e.cpuSeconds;
    }
    std::printf("step %s: shards %.2f s, merge %.2f s; cpu: shards max %.2f s, sum %.2f s, merge %.2f s\n",
                describeStep(step).c_str(), std::chrono::duration<double>(t1 - t0).count(),
                std::chrono::duration<double>(t2 - t1).count(), cpuMax, cpuSum, mergeCpu);
    std::fflush(stdout);
    state = next;
  }
  const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  // What this bake did and what it took from the work directory, stage by stage.
  std::map<uint64_t, bool> ranHere;
  for (const WorkOp& op : ran) ranHere[op.ordinal] = true;
  std::vector<std::pair<std::string, std::pair<int, int>>> stages;  // stage -> (run, taken)
  size_t computed = 0, operations = 0;
  for (const auto& rec : all) {
    if (rec.op.kind == WorkOp::Kind::Pack) continue;
    const std::string stage = stageOf(rec.op.label);
    if (stages.empty() || stages.back().first != stage) stages.push_back({stage, {0, 0}});
    const bool here = ranHere.count(rec.op.ordinal) > 0;
    (here ? stages.back().second.first : stages.back().second.second)++;
    computed += here;
    ++operations;
  }
  std::printf("re-bake: %zu of %zu operations run in this bake, %zu taken from %s; %llu capture rays traced\n", computed,
              operations, operations - computed, dir.c_str(), (unsigned long long)raysThisBake);
  for (const auto& [stage, counts] : stages)
    std::printf("  %s: %s (%d run, %d taken)\n", stage.c_str(),
                counts.first == 0 ? "unchanged, taken" : counts.second == 0 ? "inputs changed, run" : "partly run",
                counts.first, counts.second);
  uintmax_t bytes = 0;
  std::error_code ec;
  for (const auto& e : fs::recursive_directory_iterator(dir, ec))
    if (e.is_regular_file(ec)) bytes += e.file_size(ec);
  std::printf("protocol: %zu steps in %.2f s: shard processes %.2f s, merges %.2f s; work dir %.1f MB\n", ran.size(),
              total, shardSeconds, mergeSeconds, double(bytes) / 1e6);
  return 0;
}

int runShard(int argc, char** argv) {
  if (argc < 3) return usage(argc < 2 ? "no subcommand" : "no work directory");
  const std::string sub = argv[1], dir = argv[2];
  if (sub == "-h" || sub == "--help") {
    std::printf("%s", kUsage);
    return 0;
  }
  if (sub == "init") {
    std::string scenePath, outPath;
    cook::BakeOptions options;
    std::vector<std::string> rest;
    if (Status st = cook::parseBakeArgs(argc, argv, 3, options, rest, {"-o", "--output"}, {}); !st) return usage(st.message());
    for (size_t i = 0; i < rest.size(); ++i) {
      if (rest[i] == "-o" || rest[i] == "--output") outPath = rest[++i];
      else if (scenePath.empty()) scenePath = rest[i];
      else return usage("unexpected argument " + rest[i]);
    }
    if (scenePath.empty() || outPath.empty()) return usage("init needs SCENE and -o");
    std::vector<std::string> outputs;
    if (Status st = bakeOutputs(scenePath, outPath, options, outputs); !st) {
      std::fprintf(stderr, "glimcook shard init: %s\n", st.message().c_str());
      return 2;
    }
    Manifest m;
    m.scene = fs::absolute(scenePath).lexically_normal().string();
    for (const std::string& o : outputs) m.outputs.push_back(fs::absolute(o).lexically_normal().string());
    m.args = manifestArgs(argc, argv, 3);
    m.shards = std::max(1, options.shards);
    if (Status st = distribute::writeManifest(dir, m); !st) {
      std::fprintf(stderr, "glimcook shard init: %s\n", st.message().c_str());
      return 2;
    }
    int exitCode = 0;
    auto job = loadJob(dir, options.threads, exitCode);
    if (!job) return exitCode;
    auto s = advance(*job);
    if (!s) {
      std::fprintf(stderr, "glimcook shard init: %s\n", s.message().c_str());
      return 2;
    }
    std::printf("%s\n", describeStep(*s).c_str());
    return 0;
  }
  if (sub == "next") {
    if (argc != 3) return usage("next takes only DIR");
    auto m = distribute::readManifest(dir);
    auto s = distribute::readState(dir);
    if (!m || !s) {
      std::fprintf(stderr, "glimcook shard next: %s\n", (!m ? m.message() : s.message()).c_str());
      return 2;
    }
    if (s->manifest != m->key()) {
      std::fprintf(stderr, "glimcook shard next: %s/state.gwk: belongs to another bake\n", dir.c_str());
      return 2;
    }
    std::printf("%s\n", describeStep(*s).c_str());
    return 0;
  }
  if (sub != "run" && sub != "merge") return usage("unknown subcommand " + sub);
  long step = -1, index = -1, threads = 0;
  for (int i = 3; i < argc; ++i) {
    const std::string a = argv[i];
    if ((a == "--step" || a == "--index" || a == "--threads") && i + 1 < argc) {
      char* end = nullptr;
      const long v = std::strtol(argv[++i], &end, 10);
      if (!end || *end || v < 0) return usage(a + " needs a non-negative integer, got '" + argv[i] + "'");
      (a == "--step" ? step : a == "--index" ? index : threads) = v;
    } else {
      return usage("unknown option " + a);
    }
  }
  if (step < 0) return usage(sub + " needs --step S (glimcook shard next DIR prints it)");
  if (sub == "run" && index < 0) index = indexFromEnvironment();
  if (sub == "run" && index < 0) return usage("run needs --index I (or SLURM_PROCID / JOB_COMPLETION_INDEX)");
  int exitCode = 0;
  auto job = loadJob(dir, int(threads), exitCode);
  if (!job) return exitCode;
  if (sub == "run") return runStep(*job, uint64_t(step), int(index)).exitCode;
  StepState next;
  const StepRun r = mergeStep(*job, uint64_t(step), &next);
  if (r.exitCode == 0) std::printf("%s\n", describeStep(next).c_str());
  return r.exitCode;
}

}  // namespace glim::cli
