// glimcook's distributed bake on the sample level, through the real binary: the level of
// bake --work-dir with --shards 1 and 3 against the plain bake, byte for byte; a shard
// SIGKILLed in the middle of a pass, the merge that then fails naming the missing part (exit
// 2), the shard rerun and the same bytes; the driver SIGKILLed and --resume; and a re-bake
// that runs nothing when nothing changed and only the lighting passes when the sun moved.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace {

namespace fs = std::filesystem;

const std::string kBin = GLIM_BIN_DIR;
const std::string kOptions = "--quality draft --texels-per-meter 2 --bounces 1";

std::string shellQuote(const std::string& s) { return "'" + s + "'"; }

struct Proc {
  int code = -1;
  std::string out;
};

// Runs a shell command, stdout and stderr together.
Proc sh(const std::string& command) {
  Proc r;
  FILE* p = popen((command + " 2>&1").c_str(), "r");
  if (!p) return r;
  char buf[4096];
  size_t n = 0;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) r.out.append(buf, n);
  const int status = pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

std::string fileBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// One sample level and its plain bake, made once for every test of the file.
class ShardCli : public testing::Test {
 protected:
  static void SetUpTestSuite() {
    char tmpl[] = "/tmp/glim-shard-cli-XXXXXX";
    root_ = mkdtemp(tmpl);
    Proc make = sh(kBin + "/glim-make-sample courtyard -o " + shellQuote(root_ + "/sample"));
    ASSERT_EQ(make.code, 0) << make.out;
    scene_ = root_ + "/sample/courtyard.gltf";
    Proc bake = sh(kBin + "/glimcook bake " + shellQuote(scene_) + " -o " + shellQuote(root_ + "/plain.glim") + " " + kOptions);
    ASSERT_EQ(bake.code, 0) << bake.out;
    plain_ = fileBytes(root_ + "/plain.glim");
  }
  static void TearDownTestSuite() {
    std::error_code ec;
    fs::remove_all(root_, ec);
  }
  void SetUp() override {
    if (plain_.empty()) GTEST_FAIL() << "no plain bake";
  }

  static std::string bakeCommand(const std::string& work, const std::string& out, const std::string& extra) {
    return kBin + "/glimcook bake " + shellQuote(scene_) + " -o " + shellQuote(out) + " " + kOptions + " --work-dir " +
           shellQuote(work) + " " + extra;
  }

  static std::string root_, scene_, plain_;
};
std::string ShardCli::root_, ShardCli::scene_, ShardCli::plain_;

TEST_F(ShardCli, OneAndThreeShardsGiveThePlainBakesBytes) {
  for (int shards : {1, 3}) {
    const std::string work = root_ + "/work" + std::to_string(shards), out = root_ + "/s" + std::to_string(shards) + ".glim";
    Proc r = sh(bakeCommand(work, out, "--shards " + std::to_string(shards)));
    ASSERT_EQ(r.code, 0) << r.out;
    EXPECT_TRUE(fileBytes(out) == plain_) << shards << " shard(s): the level differs from the plain bake\n" << r.out;
    EXPECT_NE(r.out.find("step "), std::string::npos) << r.out;
  }
}

// `shard next` as (ordinal, width, label).
struct Step {
  long ordinal = -1;
  int width = 0;
  std::string label;
};
Step nextStep(const std::string& work) {
  Proc r = sh(kBin + "/glimcook shard next " + shellQuote(work));
  Step s;
  std::istringstream in(r.out);
  std::string first;
  in >> first;
  if (first == "done" || r.code != 0) return s;
  s.ordinal = std::stol(first);
  in >> s.width;
  std::getline(in >> std::ws, s.label);
  return s;
}

TEST_F(ShardCli, AShardKilledMidPassIsRerunAndTheBytesAreTheSame) {
  const std::string work = root_ + "/killed", out = root_ + "/killed.glim";
  Proc init = sh(kBin + "/glimcook shard init " + shellQuote(work) + " " + shellQuote(scene_) + " -o " + shellQuote(out) + " " +
                kOptions + " --shards 3");
  ASSERT_EQ(init.code, 0) << init.out;
  bool killed = false;
  for (int guard = 0; guard < 100; ++guard) {
    const Step step = nextStep(work);
    if (step.ordinal < 0) break;
    const std::string run = kBin + "/glimcook shard run " + shellQuote(work) + " --step " + std::to_string(step.ordinal);
    const std::string merge = kBin + "/glimcook shard merge " + shellQuote(work) + " --step " + std::to_string(step.ordinal);
    for (int i = 0; i < step.width; ++i) {
      if (!killed && i == 1 && step.label == "pass 2 round 1") {
        // Shard 1, killed while it captures: started with its output on a pipe, SIGKILLed
        // as soon as it says it is capturing.
        int pipefd[2];
        ASSERT_EQ(pipe(pipefd), 0);
        const std::string glimcook = kBin + "/glimcook", stepText = std::to_string(step.ordinal);
        const pid_t pid = fork();
        ASSERT_GE(pid, 0);
        if (pid == 0) {
          dup2(pipefd[1], 2);
          close(pipefd[0]);
          execl(glimcook.c_str(), glimcook.c_str(), "shard", "run", work.c_str(), "--step", stepText.c_str(), "--index", "1",
                static_cast<char*>(nullptr));
          _exit(127);
        }
        close(pipefd[1]);
        std::string seen;
        char c;
        while (seen.find("capturing") == std::string::npos && read(pipefd[0], &c, 1) == 1) seen += c;
        ASSERT_NE(seen.find("capturing"), std::string::npos) << seen;
        kill(pid, SIGKILL);
        int status = 0;
        waitpid(pid, &status, 0);
        close(pipefd[0]);
        EXPECT_TRUE(WIFSIGNALED(status)) << "the shard was still running when killed";
        // Nothing half-written is taken: the merge names the missing part and exits 2.
        Proc bad = sh(merge);
        EXPECT_EQ(bad.code, 2) << bad.out;
        EXPECT_NE(bad.out.find(".part-1-of-3.gwk: missing"), std::string::npos) << bad.out;
        killed = true;
      }
      Proc r = sh(run + " --index " + std::to_string(i));
      ASSERT_EQ(r.code, 0) << step.label << " shard " << i << ":\n" << r.out;
    }
    Proc m = sh(merge);
    ASSERT_EQ(m.code, 0) << step.label << ":\n" << m.out;
  }
  EXPECT_TRUE(killed) << "no step 'pass 2 round 1'";
  EXPECT_TRUE(fileBytes(out) == plain_) << "the level after the rerun differs from the plain bake";
}

TEST_F(ShardCli, ADriverKilledMidBakeResumes) {
  const std::string work = root_ + "/resume", out = root_ + "/resume.glim", log = root_ + "/resume.log";
  // The driver in a process group of its own, killed with its workers once two steps are done.
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    setpgid(0, 0);
    execl("/bin/sh", "sh", "-c", (bakeCommand(work, out, "--shards 2") + " > " + shellQuote(log) + " 2>&1").c_str(),
          static_cast<char*>(nullptr));
    _exit(127);
  }
  setpgid(pid, pid);
  bool twoSteps = false;
  for (int i = 0; i < 6000 && !twoSteps; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    const std::string text = fileBytes(log);
    size_t count = 0;
    for (size_t at = text.find("\nstep "); at != std::string::npos; at = text.find("\nstep ", at + 1)) ++count;
    twoSteps = count >= 2;
  }
  ASSERT_TRUE(twoSteps) << fileBytes(log);
  kill(-pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_FALSE(fs::exists(out)) << "killed before packing";
  Proc resumed = sh(bakeCommand(work, out, "--shards 2 --resume"));
  ASSERT_EQ(resumed.code, 0) << resumed.out;
  EXPECT_EQ(resumed.out.find("resuming at step 0 "), std::string::npos) << resumed.out;
  EXPECT_TRUE(fileBytes(out) == plain_) << "the resumed bake differs from the plain bake";
  // --resume of another bake is refused.
  Proc other = sh(bakeCommand(work, out, "--shards 2 --resume --bounces 1"));
  EXPECT_EQ(other.code, 1) << other.out;
  EXPECT_NE(other.out.find("holds another bake"), std::string::npos) << other.out;
}

TEST_F(ShardCli, ARebakeRunsOnlyWhatChangedAndSaysSo) {
  const std::string work = root_ + "/rebake", out = root_ + "/rebake.glim";
  Proc first = sh(bakeCommand(work, out, "--shards 2"));
  ASSERT_EQ(first.code, 0) << first.out;
  ASSERT_TRUE(fileBytes(out) == plain_);
  Proc same = sh(bakeCommand(work, out, "--shards 2"));
  ASSERT_EQ(same.code, 0) << same.out;
  EXPECT_NE(same.out.find("re-bake: 0 of "), std::string::npos) << same.out;
  EXPECT_NE(same.out.find("; 0 capture rays traced"), std::string::npos) << same.out;
  EXPECT_TRUE(fileBytes(out) == plain_);
  // The sun moved: the passes it lights and the distance field run; the texels do not.
  Proc sun = sh(bakeCommand(work, out, "--shards 2 --sun 200,35"));
  ASSERT_EQ(sun.code, 0) << sun.out;
  EXPECT_NE(sun.out.find("  texels: unchanged, taken"), std::string::npos) << sun.out;
  EXPECT_NE(sun.out.find("  pass 2: inputs changed, run"), std::string::npos) << sun.out;
  EXPECT_NE(sun.out.find("  distance field: inputs changed, run"), std::string::npos) << sun.out;
  Proc plainSun = sh(kBin + "/glimcook bake " + shellQuote(scene_) + " -o " + shellQuote(root_ + "/plain-sun.glim") + " " +
                    kOptions + " --sun 200,35");
  ASSERT_EQ(plainSun.code, 0) << plainSun.out;
  EXPECT_TRUE(fileBytes(out) == fileBytes(root_ + "/plain-sun.glim"));
}

}  // namespace
