// glim-make-sample's command line: usage errors exit 1, write failures exit 2
// with a message naming the path, the output folder is created if missing,
// nothing half-written is left behind, and every run writes the same bytes.
#include <fstream>
#include <iterator>

#include <gtest/gtest.h>

#include "tests/samples/generated_sample.h"

namespace glim::sample::test {
namespace {

namespace fs = std::filesystem;

std::string readFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::vector<std::string> listing(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

TEST(MakeSampleCli, UsageErrorsExitOne) {
  const fs::path dir = makeTempDir("cli-usage");
  const std::string out = shellQuote((dir / "out").string());
  EXPECT_EQ(runGenerator(""), 1);
  EXPECT_EQ(runGenerator("courtyard"), 1);                    // no -o
  EXPECT_EQ(runGenerator("courtyard -o"), 1);                 // -o without folder
  EXPECT_EQ(runGenerator("nosuchlevel -o " + out), 1);
  EXPECT_EQ(runGenerator("courtyard extra -o " + out), 1);
  EXPECT_EQ(runGenerator("courtyard --bogus -o " + out), 1);
  EXPECT_FALSE(fs::exists(dir / "out")) << "a usage error must not write anything";
  EXPECT_EQ(runGenerator("--help"), 0);
}

TEST(MakeSampleCli, CreatesMissingFoldersAndLeavesNoTemporaries) {
  const fs::path dir = makeTempDir("cli-nested") / "a" / "b";
  ASSERT_EQ(runGenerator("courtyard -o " + shellQuote(dir.string())), 0);
  EXPECT_EQ(listing(dir), (std::vector<std::string>{"courtyard-draco.bin", "courtyard-draco.gltf", "courtyard.bin",
                                                    "courtyard.gltf"}));
}

TEST(MakeSampleCli, UnwritableOutputExitsTwoNamingThePath) {
  const fs::path dir = makeTempDir("cli-unwritable");
  const fs::path blocker = dir / "not-a-folder";
  std::ofstream(blocker) << "a file where the output folder should be";
  const fs::path err = dir / "stderr.txt";
  EXPECT_EQ(runGenerator("courtyard -o " + shellQuote(blocker.string()), err), 2);
  EXPECT_NE(readFile(err).find("not-a-folder"), std::string::npos) << readFile(err);
  EXPECT_EQ(readFile(blocker), "a file where the output folder should be");
}

TEST(MakeSampleCli, ReplacesExistingFilesAtomically) {
  const fs::path dir = makeTempDir("cli-replace");
  std::ofstream(dir / "courtyard.gltf") << "stale";
  ASSERT_EQ(runGenerator("courtyard -o " + shellQuote(dir.string())), 0);
  EXPECT_NE(readFile(dir / "courtyard.gltf"), "stale");
  EXPECT_EQ(listing(dir).size(), 4u);
}

TEST(MakeSampleCli, EveryRunWritesTheSameBytes) {
  const GeneratedCourtyard& first = generatedCourtyard();
  ASSERT_TRUE(first.error.empty()) << first.error;
  const fs::path again = makeTempDir("cli-determinism");
  ASSERT_EQ(runGenerator("courtyard -o " + shellQuote(again.string())), 0);
  for (const char* name : {"courtyard.gltf", "courtyard.bin", "courtyard-draco.gltf", "courtyard-draco.bin"}) {
    const std::string a = readFile(first.dir / name), b = readFile(again / name);
    EXPECT_FALSE(a.empty()) << name;
    EXPECT_TRUE(a == b) << name << " differs between two runs";
  }
}

}  // namespace
}  // namespace glim::sample::test
