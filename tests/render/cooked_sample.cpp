#include "tests/render/cooked_sample.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>

#include <fcntl.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include "runtime/format/reader.h"
#include "tests/render/tier_level.h"

namespace glim::test {

namespace fs = std::filesystem;

namespace {

std::string g_path;

// "<size>_<mtime>" of a bin/ program, empty when it is missing.
std::string toolStamp(const std::string& tool) {
  std::error_code ec;
  const fs::path path = fs::path(GLIM_BIN_DIR) / tool;
  const auto size = fs::file_size(path, ec);
  if (ec) return {};
  const auto stamp = fs::last_write_time(path, ec).time_since_epoch().count();
  if (ec) return {};
  return std::to_string(size) + "_" + std::to_string(uint64_t(stamp));
}

// Holds an exclusive lock on a file for its lifetime (released by close).
class FileLock {
 public:
  explicit FileLock(const std::string& path) : fd_(::open(path.c_str(), O_CREAT | O_RDWR, 0644)) {
    if (fd_ >= 0) ::flock(fd_, LOCK_EX);
  }
  ~FileLock() {
    if (fd_ >= 0) ::close(fd_);
  }
  FileLock(const FileLock&) = delete;
  FileLock& operator=(const FileLock&) = delete;

 private:
  int fd_;
};

Result<format::Level> cook(const std::string& level, const std::string& work) {
  std::error_code ec;
  fs::remove_all(work, ec);
  fs::create_directories(work, ec);
  if (ec) return makeError(work + ": " + ec.message());
  const std::string log = work + "/tools.log";
  if (int rc = runBinTool("glim-make-sample", "courtyard -o " + shellQuoted(work), log); rc != 0)
    return makeError("glim-make-sample exited with " + std::to_string(rc) + ":\n" + readTextFile(log));
  const std::string args =
      shellQuoted(work + "/courtyard.gltf") + " -o " + shellQuoted(level) + " " + cookedSampleBakeArguments();
  if (int rc = runBinTool("glimcook", "bake " + args, log); rc != 0)
    return makeError("glimcook bake exited with " + std::to_string(rc) + ":\n" + readTextFile(log));
  fs::remove_all(work, ec);
  return format::loadLevelFile(level);
}

}  // namespace

std::string cookedSampleBakeArguments() { return "--quality draft --texels-per-meter 3"; }

std::string shellQuoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string readTextFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

int runBinTool(const std::string& tool, const std::string& args, const std::string& logPath) {
  const std::string command = shellQuoted(std::string(GLIM_BIN_DIR) + "/" + tool) + " " + args + " > " +
                              shellQuoted(logPath) + " 2>&1";
  std::fflush(stdout);
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

const Result<format::Level>& cookedCourtyard() {
  static const Result<format::Level> level = []() -> Result<format::Level> {
    const std::string make = toolStamp("glim-make-sample"), cooker = toolStamp("glimcook");
    if (make.empty() || cooker.empty())
      return makeError(std::string("glim-make-sample and glimcook must be built in ") + GLIM_BIN_DIR);
    const std::string dir = testOutputDir("cache");
    const std::string path = dir + "/courtyard_" + make + "_" + cooker + ".glim";
    FileLock lock(dir + "/courtyard.lock");
    std::error_code ec;
    if (fs::exists(path, ec)) {
      if (auto loaded = format::loadLevelFile(path)) {
        g_path = path;
        return loaded;
      }
    }
    auto baked = cook(path, dir + "/courtyard-work-" + std::to_string(::getpid()));
    if (!baked) return makeError("courtyard sample: " + baked.message());
    // Levels of earlier builds of the tools are dead weight.
    for (const auto& entry : fs::directory_iterator(dir, ec)) {
      const std::string name = entry.path().filename().string();
      if (name.rfind("courtyard_", 0) == 0 && entry.path() != fs::path(path)) fs::remove(entry.path(), ec);
    }
    g_path = path;
    return baked;
  }();
  return level;
}

const std::string& cookedCourtyardPath() { return g_path; }

}  // namespace glim::test
