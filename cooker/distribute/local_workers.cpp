#include "cooker/distribute/local_workers.h"

#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstring>

extern char** environ;

namespace glim::distribute {

std::string WorkerExit::describe() const {
  if (signal) return "killed by signal " + std::to_string(signal);
  return "exit " + std::to_string(code);
}

std::vector<WorkerExit> runWorkers(const std::vector<std::vector<std::string>>& commands) {
  std::vector<WorkerExit> out(commands.size());
  std::vector<pid_t> pids(commands.size(), -1);
  for (size_t i = 0; i < commands.size(); ++i) {
    std::vector<char*> argv;
    for (const std::string& a : commands[i]) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    pid_t pid = -1;
    if (posix_spawn(&pid, argv[0], nullptr, nullptr, argv.data(), environ) == 0) pids[i] = pid;
  }
  for (size_t i = 0; i < commands.size(); ++i) {
    if (pids[i] < 0) continue;
    int status = 0;
    rusage usage{};
    while (wait4(pids[i], &status, 0, &usage) < 0 && errno == EINTR) {
    }
    out[i].cpuSeconds = double(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
                        1e-6 * double(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
    if (WIFEXITED(status)) out[i].code = WEXITSTATUS(status);
    if (WIFSIGNALED(status)) out[i].signal = WTERMSIG(status);
  }
  return out;
}

double processCpuSeconds() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return double(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
         1e-6 * double(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
}

std::string selfExecutable() {
  char buf[PATH_MAX];
  const ssize_t n = readlink("/proc/self/exe", buf, sizeof buf - 1);
  if (n <= 0) return {};
  return std::string(buf, size_t(n));
}

}  // namespace glim::distribute
