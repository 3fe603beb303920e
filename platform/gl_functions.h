// The GL entry points glim calls, as one X-macro list, and the table they are
// loaded into. One table per context: EGL (through glvnd) and OSMesa hand out
// different pointers for the same name, so a process that uses both must call
// through the table of whichever context is current.
//
// Runtime code does not include this file; it includes "platform/gl.h", which
// maps glClear(...) etc. onto the current table. Only the loader includes this
// file directly (it needs the member names unmapped).
//
// Each entry: X(pointer type from glcorearb.h, GL name, requirement)
//   Both   — in OpenGL ES 2.0 and in GL 3.3 core: required for either API.
//   Es2    — ES 2.0 (and GL 4.1 / ARB_ES2_compatibility): required for GLES2,
//            optional for GL3.
//   Gl3    — GL 3.3 core (or ES 3.0): required for GL3, optional for GLES2
//            (glim's GLES2 path never calls them).
//   Opt    — optional everywhere; gate calls on DeviceCaps.
// A non-null pointer does not prove the driver implements a function (glvnd
// hands out dispatch stubs for any name): optional entry points are gated on
// the version and extensions in DeviceCaps, never on the pointer alone.
#pragma once

#include <GL/glcorearb.h>

// clang-format off
#define GLIM_GL_FUNCTIONS(X)                                                   \
  /* state */                                                                  \
  X(PFNGLGETERRORPROC, glGetError, Both)                                       \
  X(PFNGLGETSTRINGPROC, glGetString, Both)                                     \
  X(PFNGLGETSTRINGIPROC, glGetStringi, Gl3)                                    \
  X(PFNGLGETINTEGERVPROC, glGetIntegerv, Both)                                 \
  X(PFNGLGETINTEGER64VPROC, glGetInteger64v, Gl3)                              \
  X(PFNGLGETFLOATVPROC, glGetFloatv, Both)                                     \
  X(PFNGLGETBOOLEANVPROC, glGetBooleanv, Both)                                 \
  X(PFNGLENABLEPROC, glEnable, Both)                                           \
  X(PFNGLDISABLEPROC, glDisable, Both)                                         \
  X(PFNGLISENABLEDPROC, glIsEnabled, Both)                                     \
  X(PFNGLHINTPROC, glHint, Both)                                               \
  X(PFNGLFINISHPROC, glFinish, Both)                                           \
  X(PFNGLFLUSHPROC, glFlush, Both)                                             \
  X(PFNGLPIXELSTOREIPROC, glPixelStorei, Both)                                 \
  /* fixed-function state a forward renderer sets */                           \
  X(PFNGLVIEWPORTPROC, glViewport, Both)                                       \
  X(PFNGLSCISSORPROC, glScissor, Both)                                         \
  X(PFNGLCLEARPROC, glClear, Both)                                             \
  X(PFNGLCLEARCOLORPROC, glClearColor, Both)                                   \
  X(PFNGLCLEARDEPTHFPROC, glClearDepthf, Es2)                                  \
  X(PFNGLCLEARDEPTHPROC, glClearDepth, Gl3)                                    \
  X(PFNGLCLEARSTENCILPROC, glClearStencil, Both)                               \
  X(PFNGLCOLORMASKPROC, glColorMask, Both)                                     \
  X(PFNGLDEPTHMASKPROC, glDepthMask, Both)                                     \
  X(PFNGLDEPTHFUNCPROC, glDepthFunc, Both)                                     \
  X(PFNGLDEPTHRANGEFPROC, glDepthRangef, Es2)                                  \
  X(PFNGLPOLYGONOFFSETPROC, glPolygonOffset, Both)                             \
  X(PFNGLCULLFACEPROC, glCullFace, Both)                                       \
  X(PFNGLFRONTFACEPROC, glFrontFace, Both)                                     \
  X(PFNGLLINEWIDTHPROC, glLineWidth, Both)                                     \
  X(PFNGLBLENDFUNCPROC, glBlendFunc, Both)                                     \
  X(PFNGLBLENDFUNCSEPARATEPROC, glBlendFuncSeparate, Both)                     \
  X(PFNGLBLENDEQUATIONPROC, glBlendEquation, Both)                             \
  X(PFNGLBLENDEQUATIONSEPARATEPROC, glBlendEquationSeparate, Both)             \
  X(PFNGLBLENDCOLORPROC, glBlendColor, Both)                                   \
  X(PFNGLSTENCILFUNCPROC, glStencilFunc, Both)                                 \
  X(PFNGLSTENCILOPPROC, glStencilOp, Both)                                     \
  X(PFNGLSTENCILMASKPROC, glStencilMask, Both)                                 \
  /* buffers and vertex input */                                               \
  X(PFNGLGENBUFFERSPROC, glGenBuffers, Both)                                   \
  X(PFNGLDELETEBUFFERSPROC, glDeleteBuffers, Both)                             \
  X(PFNGLBINDBUFFERPROC, glBindBuffer, Both)                                   \
  X(PFNGLBUFFERDATAPROC, glBufferData, Both)                                   \
  X(PFNGLBUFFERSUBDATAPROC, glBufferSubData, Both)                             \
  X(PFNGLGENVERTEXARRAYSPROC, glGenVertexArrays, Gl3)                          \
  X(PFNGLDELETEVERTEXARRAYSPROC, glDeleteVertexArrays, Gl3)                    \
  X(PFNGLBINDVERTEXARRAYPROC, glBindVertexArray, Gl3)                          \
  X(PFNGLENABLEVERTEXATTRIBARRAYPROC, glEnableVertexAttribArray, Both)         \
  X(PFNGLDISABLEVERTEXATTRIBARRAYPROC, glDisableVertexAttribArray, Both)       \
  X(PFNGLVERTEXATTRIBPOINTERPROC, glVertexAttribPointer, Both)                 \
  X(PFNGLVERTEXATTRIBIPOINTERPROC, glVertexAttribIPointer, Gl3)                \
  X(PFNGLVERTEXATTRIB1FPROC, glVertexAttrib1f, Both)                           \
  X(PFNGLVERTEXATTRIB4FVPROC, glVertexAttrib4fv, Both)                         \
  /* draws */                                                                  \
  X(PFNGLDRAWARRAYSPROC, glDrawArrays, Both)                                   \
  X(PFNGLDRAWELEMENTSPROC, glDrawElements, Both)                               \
  /* textures (2D and cube) */                                                 \
  X(PFNGLGENTEXTURESPROC, glGenTextures, Both)                                 \
  X(PFNGLDELETETEXTURESPROC, glDeleteTextures, Both)                           \
  X(PFNGLBINDTEXTUREPROC, glBindTexture, Both)                                 \
  X(PFNGLACTIVETEXTUREPROC, glActiveTexture, Both)                             \
  X(PFNGLTEXIMAGE2DPROC, glTexImage2D, Both)                                   \
  X(PFNGLTEXSUBIMAGE2DPROC, glTexSubImage2D, Both)                             \
  X(PFNGLCOMPRESSEDTEXIMAGE2DPROC, glCompressedTexImage2D, Both)               \
  X(PFNGLCOPYTEXSUBIMAGE2DPROC, glCopyTexSubImage2D, Both)                     \
  X(PFNGLTEXPARAMETERIPROC, glTexParameteri, Both)                             \
  X(PFNGLTEXPARAMETERFPROC, glTexParameterf, Both)                             \
  X(PFNGLGENERATEMIPMAPPROC, glGenerateMipmap, Both)                           \
  /* framebuffers and renderbuffers */                                         \
  X(PFNGLGENFRAMEBUFFERSPROC, glGenFramebuffers, Both)                         \
  X(PFNGLDELETEFRAMEBUFFERSPROC, glDeleteFramebuffers, Both)                   \
  X(PFNGLBINDFRAMEBUFFERPROC, glBindFramebuffer, Both)                         \
  X(PFNGLFRAMEBUFFERTEXTURE2DPROC, glFramebufferTexture2D, Both)               \
  X(PFNGLFRAMEBUFFERRENDERBUFFERPROC, glFramebufferRenderbuffer, Both)         \
  X(PFNGLCHECKFRAMEBUFFERSTATUSPROC, glCheckFramebufferStatus, Both)           \
  X(PFNGLGETFRAMEBUFFERATTACHMENTPARAMETERIVPROC,                              \
    glGetFramebufferAttachmentParameteriv, Both)                               \
  X(PFNGLGENRENDERBUFFERSPROC, glGenRenderbuffers, Both)                       \
  X(PFNGLDELETERENDERBUFFERSPROC, glDeleteRenderbuffers, Both)                 \
  X(PFNGLBINDRENDERBUFFERPROC, glBindRenderbuffer, Both)                       \
  X(PFNGLRENDERBUFFERSTORAGEPROC, glRenderbufferStorage, Both)                 \
  X(PFNGLRENDERBUFFERSTORAGEMULTISAMPLEPROC,                                   \
    glRenderbufferStorageMultisample, Gl3)                                     \
  X(PFNGLBLITFRAMEBUFFERPROC, glBlitFramebuffer, Gl3)                          \
  X(PFNGLDRAWBUFFERSPROC, glDrawBuffers, Gl3)                                  \
  X(PFNGLREADBUFFERPROC, glReadBuffer, Gl3)                                    \
  X(PFNGLREADPIXELSPROC, glReadPixels, Both)                                   \
  /* shaders, programs, uniforms, attributes */                                \
  X(PFNGLCREATESHADERPROC, glCreateShader, Both)                               \
  X(PFNGLDELETESHADERPROC, glDeleteShader, Both)                               \
  X(PFNGLSHADERSOURCEPROC, glShaderSource, Both)                               \
  X(PFNGLCOMPILESHADERPROC, glCompileShader, Both)                             \
  X(PFNGLGETSHADERIVPROC, glGetShaderiv, Both)                                 \
  X(PFNGLGETSHADERINFOLOGPROC, glGetShaderInfoLog, Both)                       \
  X(PFNGLGETSHADERPRECISIONFORMATPROC, glGetShaderPrecisionFormat, Es2)        \
  X(PFNGLCREATEPROGRAMPROC, glCreateProgram, Both)                             \
  X(PFNGLDELETEPROGRAMPROC, glDeleteProgram, Both)                             \
  X(PFNGLATTACHSHADERPROC, glAttachShader, Both)                               \
  X(PFNGLDETACHSHADERPROC, glDetachShader, Both)                               \
  X(PFNGLBINDATTRIBLOCATIONPROC, glBindAttribLocation, Both)                   \
  X(PFNGLLINKPROGRAMPROC, glLinkProgram, Both)                                 \
  X(PFNGLVALIDATEPROGRAMPROC, glValidateProgram, Both)                         \
  X(PFNGLGETPROGRAMIVPROC, glGetProgramiv, Both)                               \
  X(PFNGLGETPROGRAMINFOLOGPROC, glGetProgramInfoLog, Both)                     \
  X(PFNGLUSEPROGRAMPROC, glUseProgram, Both)                                   \
  X(PFNGLGETACTIVEUNIFORMPROC, glGetActiveUniform, Both)                       \
  X(PFNGLGETACTIVEATTRIBPROC, glGetActiveAttrib, Both)                         \
  X(PFNGLGETUNIFORMLOCATIONPROC, glGetUniformLocation, Both)                   \
  X(PFNGLGETATTRIBLOCATIONPROC, glGetAttribLocation, Both)                     \
  X(PFNGLBINDFRAGDATALOCATIONPROC, glBindFragDataLocation, Opt)                \
  X(PFNGLUNIFORM1IPROC, glUniform1i, Both)                                     \
  X(PFNGLUNIFORM1IVPROC, glUniform1iv, Both)                                   \
  X(PFNGLUNIFORM1FPROC, glUniform1f, Both)                                     \
  X(PFNGLUNIFORM2FPROC, glUniform2f, Both)                                     \
  X(PFNGLUNIFORM3FPROC, glUniform3f, Both)                                     \
  X(PFNGLUNIFORM4FPROC, glUniform4f, Both)                                     \
  X(PFNGLUNIFORM1FVPROC, glUniform1fv, Both)                                   \
  X(PFNGLUNIFORM2FVPROC, glUniform2fv, Both)                                   \
  X(PFNGLUNIFORM3FVPROC, glUniform3fv, Both)                                   \
  X(PFNGLUNIFORM4FVPROC, glUniform4fv, Both)                                   \
  X(PFNGLUNIFORMMATRIX3FVPROC, glUniformMatrix3fv, Both)                       \
  X(PFNGLUNIFORMMATRIX4FVPROC, glUniformMatrix4fv, Both)                       \
  /* queries: GPU timing (ARB_timer_query is core in 3.3) */                   \
  X(PFNGLGENQUERIESPROC, glGenQueries, Gl3)                                    \
  X(PFNGLDELETEQUERIESPROC, glDeleteQueries, Gl3)                              \
  X(PFNGLBEGINQUERYPROC, glBeginQuery, Gl3)                                    \
  X(PFNGLENDQUERYPROC, glEndQuery, Gl3)                                        \
  X(PFNGLQUERYCOUNTERPROC, glQueryCounter, Gl3)                                \
  X(PFNGLGETQUERYOBJECTUIVPROC, glGetQueryObjectuiv, Gl3)                      \
  X(PFNGLGETQUERYOBJECTUI64VPROC, glGetQueryObjectui64v, Gl3)                  \
  /* the same on ES 2.0 through EXT_disjoint_timer_query (core types, EXT names) */ \
  X(PFNGLGENQUERIESPROC, glGenQueriesEXT, Opt)                                 \
  X(PFNGLDELETEQUERIESPROC, glDeleteQueriesEXT, Opt)                           \
  X(PFNGLBEGINQUERYPROC, glBeginQueryEXT, Opt)                                 \
  X(PFNGLENDQUERYPROC, glEndQueryEXT, Opt)                                     \
  X(PFNGLQUERYCOUNTERPROC, glQueryCounterEXT, Opt)                             \
  X(PFNGLGETQUERYOBJECTUI64VPROC, glGetQueryObjectui64vEXT, Opt)               \
  /* KHR_debug (core in GL 4.3 / ES 3.2), used when ContextOptions::debug */   \
  X(PFNGLDEBUGMESSAGECALLBACKPROC, glDebugMessageCallback, Opt)
// clang-format on

namespace glim::gl {

enum class Requirement { Both, Es2, Gl3, Opt };

// One pointer per entry of GLIM_GL_FUNCTIONS, named as in GL.
struct Functions {
#define GLIM_GL_MEMBER(type, name, requirement) type name = nullptr;
  GLIM_GL_FUNCTIONS(GLIM_GL_MEMBER)
#undef GLIM_GL_MEMBER
};

// The table of the context current on this thread (set by
// HeadlessContext::makeCurrent); null when none is current.
inline const Functions*& currentFunctionsSlot() {
  static thread_local const Functions* current = nullptr;
  return current;
}

}  // namespace glim::gl
