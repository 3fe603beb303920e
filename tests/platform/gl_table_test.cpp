// Every entry of GLIM_GL_FUNCTIONS has its glFoo name mapped in platform/gl.h
// (a missing #define fails to compile here).
#include <gtest/gtest.h>

#include "platform/gl.h"

namespace glim::platform {
namespace {

// Each name, after platform/gl.h, must expand to the current table's member;
// an unmapped name would be an undeclared identifier (glcorearb.h declares no
// prototypes). The table is read through a dummy here, so nothing is called.
TEST(GlTable, EveryEntryIsMappedByGlH) {
  gl::Functions dummy;
  const gl::Functions* saved = gl::currentFunctionsSlot();
  gl::currentFunctionsSlot() = &dummy;
  int mapped = 0;
#define GLIM_CHECK_MAPPED(type, name, requirement) \
  {                                                \
    type pointer = name;                           \
    EXPECT_EQ(pointer, nullptr);                   \
    ++mapped;                                      \
  }
  GLIM_GL_FUNCTIONS(GLIM_CHECK_MAPPED)
#undef GLIM_CHECK_MAPPED
  gl::currentFunctionsSlot() = saved;
  EXPECT_GT(mapped, 100);
}

}  // namespace
}  // namespace glim::platform
