// glim-skin-lut -o DIR: the pre-integrated skin LUTs (images, CSV, C++ tables)
// in both conventions, the automatic fit, the GLSL of hand fit and fit, and
// the error / operation-count tables docs/skin.md quotes.
// glim-skin-lut --runtime-glsl FILE: only the runtime's skin_fit.glsl (the
// automatic fit in glim's convention). Exit 2 on bad arguments or failed writes.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "cooker/skin/fit.h"
#include "cooker/skin/glsl_approximation.h"
#include "cooker/skin/glsl_op_count.h"
#include "cooker/skin/skin_lut.h"

using namespace glim::cook::skin;

namespace {

int usage(const char* why) {
  std::fprintf(stderr,
               "glim-skin-lut: %s\nusage: glim-skin-lut -o DIR [--convention glim|penner|both] "
               "[--ndotl N] [--curvature N]\n",
               why);
  return 2;
}

std::string row(const char* term, const char* fit, const ChannelError& e) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "| %-6s | %-4s | %.5f | %.5f | %.5f | %.5f | %.5f | %.5f |\n",
                term, fit, e.max.x, e.max.y, e.max.z, e.mean.x, e.mean.y, e.mean.z);
  return buf;
}

std::string errorTable(const std::string& title, const ApproximationError& hand,
                       const ApproximationError& fitted) {
  std::string s = "### " + title + "\n\n"
                  "| term | fit | max R | max G | max B | mean R | mean G | mean B |\n"
                  "|------|-----|-------|-------|-------|--------|--------|--------|\n";
  s += row("direct", "hand", hand.direct) + row("direct", "auto", fitted.direct);
  s += row("ZH0", "hand", hand.zh0) + row("ZH0", "auto", fitted.zh0);
  s += row("ZH1", "hand", hand.zh1) + row("ZH1", "auto", fitted.zh1);
  return s + "\n";
}

std::string opRow(const char* what, const GlslOpCount& c) {
  char buf[200];
  std::snprintf(buf, sizeof buf, "| %-22s | %3d | %3d | %3d | %3d | %3d |\n", what, c.instructions,
                c.scalarOps, c.mads, c.divisions, c.builtinCalls);
  return buf;
}

bool report(const glim::Status& s) {
  if (s) return true;
  std::fprintf(stderr, "glim-skin-lut: %s\n", s.message().c_str());
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  std::string outDir;
  std::string runtimeGlsl;
  std::vector<SkinConvention> conventions = {SkinConvention::Glim, SkinConvention::Penner};
  SkinLutOptions lutOptions;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool hasValue = i + 1 < argc;
    if (a == "-o" && hasValue) {
      outDir = argv[++i];
    } else if (a == "--runtime-glsl" && hasValue) {
      runtimeGlsl = argv[++i];
    } else if (a == "--convention" && hasValue) {
      const std::string v = argv[++i];
      if (v == "glim") conventions = {SkinConvention::Glim};
      else if (v == "penner") conventions = {SkinConvention::Penner};
      else if (v != "both") return usage("--convention must be glim, penner or both");
    } else if ((a == "--ndotl" || a == "--curvature") && hasValue) {
      char* end = nullptr;
      const long n = std::strtol(argv[++i], &end, 10);
      if (*end != '\0' || n < 2 || n > 4096) return usage("sample counts must be integers in [2, 4096]");
      (a == "--ndotl" ? lutOptions.ndotlSamples : lutOptions.curvatureSamples) = int(n);
    } else {
      return usage(("unknown or incomplete argument '" + a + "'").c_str());
    }
  }
  if (!runtimeGlsl.empty()) {
    FitOptions options;
    options.convention = SkinConvention::Glim;
    const SkinFit fitted = fitSkinApproximation(dEonLuebkeProfile(), options);
    if (!report(writeTextFileAtomically(runtimeGlsl, runtimeSkinFitGlsl(fitted)))) return 2;
    std::printf("%s\n", runtimeGlsl.c_str());
    if (outDir.empty()) return 0;
  }
  if (outDir.empty()) return usage("missing -o DIR");
  std::error_code ec;
  std::filesystem::create_directories(outDir, ec);
  if (ec) return usage(("cannot create " + outDir + ": " + ec.message()).c_str());

  const SkinProfile profile = dEonLuebkeProfile();
  const SkinFit hand = handFit();
  std::string summary = "# Skin approximation errors (glim-skin-lut)\n\n";

  for (SkinConvention conv : conventions) {
    const std::string tag = conventionName(conv);
    const std::string base = outDir + "/skin_";
    const auto t0 = std::chrono::steady_clock::now();
    const SkinLut lut = buildSkinLut(profile, conv, lutOptions);
    const auto t1 = std::chrono::steady_clock::now();
    if (!report(writeDirectLutImage(lut, base + "direct_" + tag + ".exr")) ||
        !report(writeDirectLutImage(lut, base + "direct_" + tag + ".png")) ||
        !report(writeIndirectLutImage(lut, base + "indirect_" + tag + ".exr")) ||
        !report(writeIndirectLutImage(lut, base + "indirect_" + tag + ".png")) ||
        !report(writeDirectLutCsv(lut, base + "direct_" + tag + ".csv")) ||
        !report(writeIndirectLutCsv(lut, base + "indirect_" + tag + ".csv")) ||
        !report(writeLutCppTable(lut, base + "lut_" + tag + ".h", "skin_lut_" + tag))) {
      return 2;
    }

    FitOptions fitOptions;
    fitOptions.convention = conv;
    const auto t2 = std::chrono::steady_clock::now();
    const SkinFit fitted = fitSkinApproximation(profile, fitOptions);
    const auto t3 = std::chrono::steady_clock::now();

    const std::string handGlsl = generateSkinGlsl(hand, "the seed's hand fit");
    const std::string fitGlsl = generateSkinGlsl(fitted, "automatic fit, " + tag + " convention");
    if (!report(writeTextFileAtomically(base + "hand_fit.glsl", handGlsl)) ||
        !report(writeTextFileAtomically(base + "fit_" + tag + ".glsl", fitGlsl))) {
      return 2;
    }

    const ReferenceSamples design = sampleReference(profile, conv, designErrorGrid());
    summary += "## " + tag + " convention\n\n";
    summary += errorTable("r = 2, 3, ..., 16 mm x 21 N.L (the hand fit's quoted grid, docs/skin.md)",
                          measureApproximationError(hand, design),
                          measureApproximationError(fitted, design));
    summary += errorTable("the LUT grid: " + std::to_string(lut.grid.radiiMm.size()) +
                              " curvatures x " + std::to_string(lut.grid.ndotl.size()) + " N.L",
                          measureApproximationError(hand, lut), measureApproximationError(fitted, lut));

    std::string ops = "### GLSL operation counts\n\n"
                      "| function | instructions | scalar ops | MADs | divisions | built-ins |\n"
                      "|----------|-----|-----|-----|-----|-----|\n";
    struct Item { const char* name; std::string src; };
    const Item items[] = {{"skinDirect, hand", generateDirectGlsl(hand.direct)},
                          {"skinDirect, auto", generateDirectGlsl(fitted.direct)},
                          {"skinIndirect, hand", generateIndirectGlsl(hand.indirect)},
                          {"skinIndirect, auto", generateIndirectGlsl(fitted.indirect)}};
    for (const Item& it : items) {
      auto count = countGlslOps(it.src, it.name);
      if (!count) {
        std::fprintf(stderr, "glim-skin-lut: %s\n", count.message().c_str());
        return 2;
      }
      ops += opRow(it.name, *count);
    }
    char timing[160];
    std::snprintf(timing, sizeof timing, "LUT %.2f s, fit %.2f s (one thread).\n\n",
                  std::chrono::duration<double>(t1 - t0).count(),
                  std::chrono::duration<double>(t3 - t2).count());
    summary += ops + "\n" + timing;
  }
  std::fputs(summary.c_str(), stdout);
  if (!report(writeTextFileAtomically(outDir + "/skin_fit_report.md", summary))) return 2;
  return 0;
}
