#include "cooker/pack/write_level_file.h"

#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>

#include "cooker/pack/encode_level.h"
#include "runtime/format/reader.h"

namespace glim::pack {

namespace {

std::string errnoText() { return std::strerror(errno); }

std::string folderOf(const std::string& path) {
  const auto slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? "/" : path.substr(0, slash);
}

// Removes "<name>.tmp-<pid>-*" files in the folder whose writer process is gone.
void removeStaleTemporaries(const std::string& path) {
  const std::string folder = folderOf(path);
  const std::string prefix = temporaryPrefix(path).substr(path.find_last_of('/') == std::string::npos ? 0 : path.find_last_of('/') + 1);
  DIR* dir = opendir(folder.c_str());
  if (dir == nullptr) return;
  while (dirent* e = readdir(dir)) {
    const std::string name = e->d_name;
    if (name.compare(0, prefix.size(), prefix) != 0) continue;
    const long pid = std::strtol(name.c_str() + prefix.size(), nullptr, 10);
    if (pid <= 0) continue;
    if (kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH) unlink((folder + "/" + name).c_str());
  }
  closedir(dir);
}

Status writeAll(int fd, const std::vector<uint8_t>& bytes, const WriteOptions& opts, const std::string& tmp) {
  uint64_t done = 0;
  const size_t chunk = opts.chunkSize > 0 ? opts.chunkSize : bytes.size();
  while (done < bytes.size()) {
    const size_t want = static_cast<size_t>(std::min<uint64_t>(chunk, bytes.size() - done));
    size_t wrote = 0;
    while (wrote < want) {
      const ssize_t n = ::write(fd, bytes.data() + done + wrote, want - wrote);
      if (n < 0) {
        if (errno == EINTR) continue;
        return makeError(tmp + ": write failed: " + errnoText());
      }
      wrote += static_cast<size_t>(n);
    }
    done += want;
    if (opts.afterChunk && !opts.afterChunk(done)) {
      return makeError(tmp + ": write failed after " + std::to_string(done) + " bytes (injected failure)");
    }
  }
  return {};
}

}  // namespace

std::string temporaryPrefix(const std::string& path) { return path + ".tmp-"; }

Status writeFileAtomically(const std::string& path, const std::vector<uint8_t>& bytes, const WriteOptions& opts) {
  removeStaleTemporaries(path);
  static std::atomic<unsigned> counter{0};
  const std::string tmp = temporaryPrefix(path) + std::to_string(getpid()) + "-" + std::to_string(counter++);
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) return makeError(path + ": cannot create the temporary file " + tmp + ": " + errnoText());
  Status st = writeAll(fd, bytes, opts, tmp);
  if (st && ::fsync(fd) != 0) st = makeError(tmp + ": fsync failed: " + errnoText());
  if (::close(fd) != 0 && st) st = makeError(tmp + ": close failed: " + errnoText());
  if (st && ::rename(tmp.c_str(), path.c_str()) != 0) st = makeError(path + ": cannot rename the temporary into place: " + errnoText());
  if (!st) {
    ::unlink(tmp.c_str());
    return st;
  }
  // Make the rename durable: fsync the folder entry (best effort; some file systems refuse).
  const int dfd = ::open(folderOf(path).c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd >= 0) {
    ::fsync(dfd);
    ::close(dfd);
  }
  return {};
}

Status writeLevelFile(const format::Level& level, const std::string& path, const WriteOptions& opts) {
  auto bytes = encodeLevel(level);
  if (!bytes) return makeError(path + ": " + bytes.message());
  if (opts.verify) {
    auto back = format::readLevel(bytes->data(), bytes->size(), path);
    if (!back) return makeError("refusing to write an invalid level: " + back.message());
  }
  return writeFileAtomically(path, *bytes, opts);
}

}  // namespace glim::pack
