// Interrupted writes never leave a half-written level: the previous file stays
// intact and no temporary is left behind (or, after a kill, the next write
// sweeps it away).
#include <gtest/gtest.h>

#include <dirent.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <iterator>

#include "cooker/pack/encode_level.h"
#include "cooker/pack/write_level_file.h"
#include "runtime/format/reader.h"
#include "tests/format/sample_levels.h"

namespace glim {
namespace {

std::vector<uint8_t> readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::vector<std::string> temporariesOf(const std::string& dir, const std::string& name) {
  std::vector<std::string> out;
  DIR* d = opendir(dir.c_str());
  while (dirent* e = readdir(d)) {
    const std::string n = e->d_name;
    if (n.rfind(name + ".tmp-", 0) == 0) out.push_back(n);
  }
  closedir(d);
  return out;
}

class FormatWrite : public ::testing::Test {
 protected:
  void SetUp() override {
    char tmpl[] = "/tmp/glim-format-write-XXXXXX";
    ASSERT_NE(mkdtemp(tmpl), nullptr);
    dir_ = tmpl;
    path_ = dir_ + "/level.glim";
  }
  void TearDown() override {
    for (const auto& t : temporariesOf(dir_, "level.glim")) unlink((dir_ + "/" + t).c_str());
    unlink(path_.c_str());
    rmdir(dir_.c_str());
  }
  std::string dir_, path_;
};

// A level big enough to need many chunks.
format::Level bigLevel() {
  format::Level level = testing::makeFullLevel(9);
  format::Texture t;
  t.name = "big";
  t.width = t.height = 512;
  t.mipCount = 1;
  t.rgba.assign(512 * 512 * 4, 0x5A);
  level.textures.push_back(t);
  return level;
}

TEST_F(FormatWrite, WritesAndReadsBack) {
  ASSERT_TRUE(pack::writeLevelFile(testing::makeFullLevel(1), path_).ok());
  auto back = format::loadLevelFile(path_);
  ASSERT_TRUE(back.ok()) << back.message();
  EXPECT_EQ(*back, testing::makeFullLevel(1));
  EXPECT_TRUE(temporariesOf(dir_, "level.glim").empty());
}

TEST_F(FormatWrite, InjectedFailureMidWriteKeepsPreviousFileAndNoTemporary) {
  ASSERT_TRUE(pack::writeLevelFile(testing::makeMinimalLevel(), path_).ok());
  const auto before = readFile(path_);
  pack::WriteOptions opts;
  opts.chunkSize = 4096;
  int chunks = 0;
  opts.afterChunk = [&](uint64_t) { return ++chunks < 10; };  // fail on the 10th chunk
  const auto st = pack::writeLevelFile(bigLevel(), path_, opts);
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.message().find("injected failure"), std::string::npos) << st.message();
  EXPECT_EQ(chunks, 10);
  EXPECT_EQ(readFile(path_), before);
  EXPECT_TRUE(format::loadLevelFile(path_).ok());
  EXPECT_TRUE(temporariesOf(dir_, "level.glim").empty());
}

TEST_F(FormatWrite, KilledWriterKeepsPreviousFileAndNextWriteSweepsTemporary) {
  ASSERT_TRUE(pack::writeLevelFile(testing::makeMinimalLevel(), path_).ok());
  const auto before = readFile(path_);
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    pack::WriteOptions opts;
    opts.chunkSize = 4096;
    opts.afterChunk = [](uint64_t written) {
      if (written >= 3 * 4096) raise(SIGKILL);  // die mid-write, no clean-up runs
      return true;
    };
    (void)pack::writeLevelFile(bigLevel(), path_, opts);
    _exit(0);  // not reached
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL);
  EXPECT_EQ(readFile(path_), before);
  EXPECT_EQ(temporariesOf(dir_, "level.glim").size(), 1u);  // the dead writer's partial temporary
  // The next write removes temporaries whose writer is gone, and succeeds.
  ASSERT_TRUE(pack::writeLevelFile(bigLevel(), path_).ok());
  EXPECT_TRUE(temporariesOf(dir_, "level.glim").empty());
  auto back = format::loadLevelFile(path_);
  ASSERT_TRUE(back.ok()) << back.message();
  EXPECT_EQ(back->textures.back().name, "big");
}

TEST_F(FormatWrite, UnwritableFolderIsAnErrorNamingThePath) {
  const std::string bad = dir_ + "/missing/level.glim";
  const auto st = pack::writeLevelFile(testing::makeMinimalLevel(), bad);
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.message().find(bad), std::string::npos) << st.message();
}

}  // namespace
}  // namespace glim
