// The embedded shader sources (compiled into the binary by
// shaders_gles2/embed_shaders.cmake) and the assembly of one stage of one
// permutation: version line, precision, the key's defines, the dialect's
// prelude, then the entry file with `#include "file"` lines resolved — first
// among the dialect's own files, then among shaders_gles2/. shaders_gles2/ holds
// every shared stage and include, written to ESSL 1.00 with stage I/O through
// the prelude's macros; shaders_gl3/ holds the GL3 prelude and any GL3-only
// file (each folder's README.md).
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include "platform/result.h"
#include "runtime/gfx/feature_level.h"
#include "runtime/gfx/shader_key.h"

namespace glim::gfx {

struct EmbeddedShaderFile {
  const char* name;
  const char* text;
};

enum class ShaderStage { Vertex, Fragment };

// A file of the dialect (falling back to the shared gles2 files for includes).
std::optional<std::string_view> shaderFile(FeatureLevel level, std::string_view name);

struct ShaderOptions {
  // ESSL 1.00 only: highp in the fragment shader when the device has it (else mediump).
  bool fragmentHighp = true;
};

// The full text of `entry` (e.g. "mesh.frag") for `key`, ready for glShaderSource or
// glslangValidator. Errors name the file and the include that failed.
Result<std::string> assembleShader(FeatureLevel level, ShaderStage stage, std::string_view entry, ShaderKey key,
                                   const ShaderOptions& options = {});

}  // namespace glim::gfx
