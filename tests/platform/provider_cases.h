// The (API, provider) pairs the platform tests run on. OSMesa must work
// wherever glim builds (it is the fallback); an EGL path that cannot make a
// context on this machine is skipped with the reason it gave.
#pragma once

#include <gtest/gtest.h>

#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "platform/context.h"

namespace glim::test {

struct ProviderCase {
  platform::Api api;
  platform::Provider provider;
};

// Printed in test names and failures as "gl3/osmesa".
inline void PrintTo(const ProviderCase& c, std::ostream* out) {
  *out << platform::apiName(c.api) << "/" << platform::providerName(c.provider);
}

inline std::vector<ProviderCase> allProviderCases() {
  std::vector<ProviderCase> cases;
  for (platform::Api api : {platform::Api::GLES2, platform::Api::GL3})
    for (platform::Provider provider :
         {platform::Provider::EglSurfaceless, platform::Provider::EglDevice,
          platform::Provider::EglDefaultDisplay, platform::Provider::OSMesa})
      cases.push_back({api, provider});
  return cases;
}

inline std::string caseName(const testing::TestParamInfo<ProviderCase>& info) {
  std::string name = std::string(platform::apiName(info.param.api)) + "_" +
                     platform::providerName(info.param.provider);
  for (char& c : name)
    if (c == '-') c = '_';
  return name;
}

}  // namespace glim::test

// Declares `var` (a std::unique_ptr<HeadlessContext>) made for the case, or
// skips the test (EGL) / fails it (OSMesa) with the provider's error.
#define GLIM_CONTEXT_OR_SKIP(var, testCase)                                              \
  std::unique_ptr<glim::platform::HeadlessContext> var;                                  \
  {                                                                                      \
    glim::platform::ContextOptions options_;                                             \
    options_.order = {(testCase).provider};                                              \
    auto created_ = glim::platform::createHeadlessContext((testCase).api, options_);     \
    if (!created_) {                                                                     \
      if ((testCase).provider == glim::platform::Provider::OSMesa) {                     \
        FAIL() << created_.message();                                                    \
      } else {                                                                           \
        GTEST_SKIP() << "provider not available here: " << created_.message();           \
      }                                                                                  \
    }                                                                                    \
    var = std::move(created_).value();                                                   \
  }
