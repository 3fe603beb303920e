// Counts the ALU operations in a small GLSL subset (functions of float/vecN
// locals, arithmetic, swizzles, built-in calls), the way docs/skin.md states:
// one instruction per operator or built-in call on non-constant operands, a
// multiply feeding an add of the same width fused into one MAD, constant
// sub-expressions folded, constructors and swizzles free. Scalar ops weight
// each instruction by its vector width. Used to show a fit costs no more ALU
// than the hand fit.
#pragma once

#include <string>

#include "platform/result.h"

namespace glim::cook::skin {

struct GlslOpCount {
  int instructions = 0;  // MAD-fused vector instructions
  int scalarOps = 0;     // the same, weighted by component count
  int mads = 0;          // of which fused multiply-adds
  int divisions = 0;     // of which divisions (counted as one instruction each)
  int builtinCalls = 0;  // of which built-in calls (clamp, mix, ...)
};

// `name` names the source in error messages ("skinDirect.glsl: line 3: ...").
Result<GlslOpCount> countGlslOps(const std::string& source, const std::string& name);

}  // namespace glim::cook::skin
