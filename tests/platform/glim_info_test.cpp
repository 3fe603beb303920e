// glim-info as a user runs it: JSON that parses with the documented keys,
// exit 1 on usage errors, exit 2 with every provider named when no context
// can be made.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cstdio>
#include <string>
#include <sys/wait.h>

namespace {

struct CommandResult {
  int exitCode = -1;
  std::string output;  // stdout, and stderr where the command redirects it
};

CommandResult run(const std::string& command) {
  CommandResult result;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return result;
  char buffer[4096];
  size_t n;
  while ((n = fread(buffer, 1, sizeof buffer, pipe)) > 0) result.output.append(buffer, n);
  const int status = pclose(pipe);
  if (WIFEXITED(status)) result.exitCode = WEXITSTATUS(status);
  return result;
}

const std::string kInfo = std::string(GLIM_BIN_DIR) + "/glim-info";

void expectCapsJson(const std::string& api) {
  const CommandResult r = run(kInfo + " --api " + api + " --json");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const nlohmann::json j = nlohmann::json::parse(r.output);
  EXPECT_TRUE(j.at("provider").is_string());
  EXPECT_TRUE(j.at("platform").is_string());
  const nlohmann::json& caps = j.at("caps");
  EXPECT_EQ(caps.at("api"), api);
  for (const char* key :
       {"es", "majorVersion", "minorVersion", "version", "glslVersion", "vendor", "renderer",
        "maxTextureSize", "maxCubeMapTextureSize", "maxFragmentTextureUnits",
        "maxVertexTextureUnits", "maxCombinedTextureUnits", "maxVertexAttribs",
        "fragmentHighpFloat", "fragmentHighpInt", "renderableHalfFloat", "renderableFloat",
        "renderableDepthTexture", "ext", "extensions"})
    EXPECT_TRUE(caps.contains(key)) << key;
  for (const char* ext : {"OES_depth_texture", "OES_texture_half_float",
                          "OES_texture_half_float_linear", "OES_texture_float",
                          "OES_texture_float_linear", "EXT_color_buffer_half_float",
                          "OES_standard_derivatives", "OES_element_index_uint",
                          "EXT_shadow_samplers"})
    EXPECT_TRUE(caps.at("ext").at(ext).is_boolean()) << ext;
  EXPECT_GE(caps.at("maxFragmentTextureUnits").get<int>(), 8);
}

TEST(GlimInfo, Gles2JsonParses) { expectCapsJson("gles2"); }
TEST(GlimInfo, Gl3JsonParses) { expectCapsJson("gl3"); }

TEST(GlimInfo, OsMesaProviderIsReported) {
  const CommandResult r = run(kInfo + " --api gl3 --json --provider osmesa");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_EQ(nlohmann::json::parse(r.output).at("provider"), "osmesa");
}

TEST(GlimInfo, UsageErrorsExitWithOne) {
  EXPECT_EQ(run(kInfo + " --api gles3 2>&1").exitCode, 1);
  EXPECT_EQ(run(kInfo + " --provider glx 2>&1").exitCode, 1);
  EXPECT_EQ(run(kInfo + " --frobnicate 2>&1").exitCode, 1);
  EXPECT_EQ(run(kInfo + " --api 2>&1").exitCode, 1);
}

// With no usable Mesa driver nothing can make a context: every provider is
// tried and named with its reason, and the exit code is 2 (not a crash).
// Mesa leaks in its failed eglInitialize and unloads the driver, so a
// sanitizer build cannot attribute (or suppress) those leaks: leak checking
// is off for this one child.
TEST(GlimInfo, NoDriverExitsWithTwoNamingEveryProvider) {
  const CommandResult r = run(
      "ASAN_OPTIONS=\"${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0\" "
      "GALLIUM_DRIVER=glim-no-such-driver " + kInfo + " --api gl3 2>&1");
  ASSERT_EQ(r.exitCode, 2) << r.output;
  for (const char* name : {"egl-surfaceless: ", "egl-device: ", "egl: ", "osmesa: "})
    EXPECT_NE(r.output.find(name), std::string::npos) << name << " missing from:\n" << r.output;
  EXPECT_NE(r.output.find("no headless GL context for GL3"), std::string::npos) << r.output;
}

}  // namespace
