// A context's table has every entry point its API requires. Includes only
// gl_functions.h: the table's member names must stay unmapped here.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "platform/context.h"
#include "platform/gl_functions.h"

namespace glim::platform {
namespace {

TEST(GlTable, RequiredEntryPointsAreLoaded) {
  for (Api api : {Api::GLES2, Api::GL3}) {
    auto context = createHeadlessContext(api);
    ASSERT_TRUE(context) << context.message();
    const gl::Functions& table = context.value()->functions();
    EXPECT_EQ(gl::currentFunctionsSlot(), &table);
    std::vector<std::string> missing;
#define GLIM_CHECK_LOADED(type, name, requirement)                                     \
  if (table.name == nullptr &&                                                        \
      (gl::Requirement::requirement == gl::Requirement::Both ||                       \
       (gl::Requirement::requirement == gl::Requirement::Gl3 && api == Api::GL3) ||   \
       (gl::Requirement::requirement == gl::Requirement::Es2 && api == Api::GLES2)))  \
    missing.push_back(#name);
    GLIM_GL_FUNCTIONS(GLIM_CHECK_LOADED)
#undef GLIM_CHECK_LOADED
    std::string names;
    for (const std::string& name : missing) names += name + " ";
    EXPECT_TRUE(missing.empty()) << apiName(api) << ": " << names;
  }
}

}  // namespace
}  // namespace glim::platform
