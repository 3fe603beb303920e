// The bundled courtyard sample as a user makes it: glim-make-sample writes the
// glTF, glimcook bakes it at draft quality (3 texels/m), both run from this
// build's bin/ folder. Baked once per build of the two tools: the level is kept in
// <build>/test-output/render/cache/, named after the tools' sizes and time stamps,
// and concurrent test processes take turns through a lock file.
#pragma once

#include <string>

#include "platform/result.h"
#include "runtime/format/level.h"

namespace glim::test {

// The command line the level is baked with (for messages and the docs).
std::string cookedSampleBakeArguments();

// The cooked level, made on first use; fails with the tools' output.
const Result<format::Level>& cookedCourtyard();
// Its path on disk (empty until cookedCourtyard() succeeded).
const std::string& cookedCourtyardPath();

// Runs a program of GLIM_BIN_DIR with `args` (already shell-quoted), stdout and
// stderr to `logPath`; the exit code, or -1 when it did not exit normally.
int runBinTool(const std::string& tool, const std::string& args, const std::string& logPath);
std::string shellQuoted(const std::string& s);
std::string readTextFile(const std::string& path);

}  // namespace glim::test
