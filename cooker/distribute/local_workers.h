// Worker processes on this machine: the local form of the protocol (glimcook bake --shards N)
// starts one process per shard of a step, as Slurm's srun or a Kubernetes Indexed Job would.
#pragma once

#include <string>
#include <vector>

namespace glim::distribute {

struct WorkerExit {
  int code = -1;    // exit status, -1 when it did not exit normally
  int signal = 0;   // the signal that ended it, 0 if none
  double cpuSeconds = 0.0;  // user + system time of the process and its threads
  std::string describe() const;  // "exit 0", "killed by signal 9"
};

// Starts every command (argv[0] a path) at once and waits for all of them.
std::vector<WorkerExit> runWorkers(const std::vector<std::vector<std::string>>& commands);

// User + system time of this process so far (all its threads).
double processCpuSeconds();

// This program's path (/proc/self/exe), to start workers of the same build.
std::string selfExecutable();

}  // namespace glim::distribute
