// glim-tiers: renders a cooked level once per shadow tier (esm, hard, static) and
// writes the panels side by side into one PNG, each labelled with the tier that
// ran, its storage and the feature level; a second row shows the differences
// |esm - static|, |hard - static| and |esm - hard|, amplified. A tier the device
// cannot run falls back (as the renderer would) and its panel says what was asked
// and what ran. Prints the device, feature level and per-tier choice with the
// reasons, and for each pair the share of pixels that differ by more than 2/255.
// Exit codes: 0 ok, 1 usage, 2 bad input, no context or a failed frame; the image
// is written only when every panel rendered.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "cooker/report/image_file.h"
#include "runtime/format/reader.h"
#include "runtime/render/view_setup.h"
#include "samples/common/cli_args.h"
#include "samples/common/label_font.h"
#include "samples/common/pixel_diff.h"

namespace {

const char* kUsage =
    "usage: glim-tiers LEVEL.glim -o OUT.png [--api gles2|gl3] [--camera NAME] [--size WxH]\n"
    "                  [--device PROFILE] [--diff-gain K]\n"
    "  --api      feature level (default: GL3 where the device profile has it)\n"
    "  --camera   a camera of the level (default: its first, else a view of the whole level)\n"
    "  --size     size of each panel, default 480x270; the image is three panels wide, two high\n"
    "  --device   clamp this context's capabilities to a device profile (glim-view --list-devices)\n"
    "  --diff-gain  the difference panels show the largest channel difference times K, default 8\n";

// A difference counts when some colour channel is more than this many 1/255 apart
// (the golden images' strict tolerance).
constexpr int kDiffThreshold = 2;

int usage(const std::string& message) {
  std::fprintf(stderr, "glim-tiers: %s\n%s", message.c_str(), kUsage);
  return 1;
}

// Scale 2 where the text fits the panel with a margin, else 1.
int labelScale(const std::string& text, int panelWidth) {
  return glim::samples::labelWidth(text, 2) + 4 + 8 <= panelWidth ? 2 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace glim;
  std::string input, output, camera;
  int diffGain = 8;
  render::ViewRequest base;
  base.width = 480;
  base.height = 270;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> const char* { return i + 1 < argc ? argv[++i] : nullptr; };
    if (a == "-h" || a == "--help") {
      std::fputs(kUsage, stdout);
      return 0;
    } else if (a == "-o") {
      const char* v = value();
      if (!v) return usage("-o needs a path");
      output = v;
    } else if (a == "--api") {
      const char* v = value();
      auto level = v ? gfx::parseFeatureLevel(v) : std::nullopt;
      if (!level) return usage("--api takes gles2 or gl3");
      base.api = level;
    } else if (a == "--camera") {
      const char* v = value();
      if (!v) return usage("--camera needs a name");
      camera = v;
    } else if (a == "--size") {
      const char* v = value();
      if (!v || !samples::parseSize(v, base.width, base.height, 16, 4096)) return usage("--size takes WxH, 16..4096 each");
    } else if (a == "--diff-gain") {
      const char* v = value();
      char* end = nullptr;
      const long k = v ? std::strtol(v, &end, 10) : 0;
      if (!v || *end != '\0' || k < 1 || k > 255) return usage("--diff-gain takes a whole number, 1..255");
      diffGain = int(k);
    } else if (a == "--device") {
      const char* v = value();
      if (!v) return usage("--device needs a profile name");
      base.device = v;
    } else if (!a.empty() && a[0] == '-') {
      return usage("unknown option " + a);
    } else if (input.empty()) {
      input = a;
    } else {
      return usage("one level at a time");
    }
  }
  if (input.empty() || output.empty()) return usage("a level and -o OUT.png are required");

  auto level = format::loadLevelFile(input);
  if (!level) {
    std::fprintf(stderr, "glim-tiers: %s\n", level.message().c_str());
    return 2;
  }
  auto cam = render::findCameraView(*level, camera, float(base.width) / float(base.height));
  if (!cam) {
    std::fprintf(stderr, "glim-tiers: %s: %s\n", input.c_str(), cam.message().c_str());
    return 2;
  }

  const quality::TierRequest requests[] = {quality::TierRequest::Esm, quality::TierRequest::Hard,
                                           quality::TierRequest::Static};
  const int panels = 3, rows = 2, gap = 4, w = base.width, h = base.height;
  const int outW = panels * w + (panels - 1) * gap, outH = rows * h + (rows - 1) * gap;
  std::vector<uint8_t> image(size_t(outW) * size_t(outH) * 4, 0);
  for (size_t i = 3; i < image.size(); i += 4) image[i] = 255;
  bool printedDevice = false;
  struct Line {
    std::string text;
    bool warn = false;  // drawn orange: the tier asked for did not run
  };
  std::vector<std::vector<uint8_t>> panelPixels;
  std::vector<std::vector<Line>> panelLabels;
  for (int p = 0; p < panels; ++p) {
    render::ViewRequest request = base;
    request.tier = requests[p];
    auto view = render::setupView(*level, request);
    if (!view) {
      std::fprintf(stderr, "glim-tiers: %s: tier %s: %s\n", input.c_str(), quality::requestName(requests[p]),
                   view.message().c_str());
      return 2;
    }
    std::vector<std::string> lines = view->explanation();
    // The device and feature level lines are the same for every panel: print them once.
    if (!printedDevice && lines.size() >= 2) {
      std::printf("%s\n%s\n", lines[0].c_str(), lines[1].c_str());
      printedDevice = true;
    }
    std::printf("asked %s:\n", quality::requestName(requests[p]));
    for (size_t l = 2; l < lines.size(); ++l) std::printf("  %s\n", lines[l].c_str());

    auto stats = view->renderer->renderFrame(*cam, w, h, view->target->framebuffer());
    if (!stats) {
      std::fprintf(stderr, "glim-tiers: %s: tier %s: %s\n", input.c_str(), quality::requestName(requests[p]),
                   stats.message().c_str());
      return 2;
    }
    std::vector<uint8_t> pixels = view->target->readPixels();
    if (pixels.size() != size_t(w) * size_t(h) * 4) {
      std::fprintf(stderr, "glim-tiers: %s: tier %s: read back %zu bytes, expected %zu\n", input.c_str(),
                   quality::requestName(requests[p]), pixels.size(), size_t(w) * size_t(h) * 4);
      return 2;
    }

    const quality::TierChoice& tier = view->tier;
    const std::string ran = quality::tierName(tier.tier);
    std::vector<Line> label = {{ran + " / " + quality::storageName(tier.storage) + " / " +
                                    gfx::featureLevelName(view->level.level),
                                false}};
    const quality::ShadowTier asked = requests[p] == quality::TierRequest::Esm    ? quality::ShadowTier::StaticEsm
                                      : requests[p] == quality::TierRequest::Hard ? quality::ShadowTier::StaticHard
                                                                                  : quality::ShadowTier::StaticOnly;
    if (tier.tier != asked)
      label.push_back({std::string("asked ") + quality::tierName(asked) + ", fell back", true});
    if (!base.device.empty()) label.push_back({"device " + base.device, false});
    panelPixels.push_back(std::move(pixels));
    panelLabels.push_back(std::move(label));
    std::printf("  frame: %d draws, %d shadow casters, cpu %.2f ms\n", stats->draws, stats->shadowDraws,
                stats->cpuMs);
    // The renderer and target go before their context (ViewSetup's member order).
  }

  // Second row: each pair's difference, measured on the frames before any label is drawn.
  const struct {
    int a, b;
  } pairs[] = {{0, 2}, {1, 2}, {0, 1}};
  std::printf("differences (share of the %dx%d pixels with a channel more than %d/255 apart):\n", w, h,
              kDiffThreshold);
  for (const auto& pair : pairs) {
    const std::vector<uint8_t>& a = panelPixels[size_t(pair.a)];
    const std::vector<uint8_t>& b = panelPixels[size_t(pair.b)];
    const samples::PixelDiffCount n = samples::countDifferingPixels(a, b, kDiffThreshold);
    const std::string nameA = quality::requestName(requests[pair.a]), nameB = quality::requestName(requests[pair.b]);
    std::printf("  %s vs %s: %.2f %% (%zu pixels)\n", nameA.c_str(), nameB.c_str(), n.percent(), n.over);
    char share[64];
    std::snprintf(share, sizeof share, "%.2f %% > %d/255", n.percent(), kDiffThreshold);
    panelLabels.push_back({{"|" + nameA + " - " + nameB + "| x" + std::to_string(diffGain), false}, {share, false}});
    panelPixels.push_back(samples::amplifiedDifference(a, b, diffGain));
  }

  // One label scale for the whole image: 2 where every line fits its panel, else 1.
  int scale = 2;
  for (const std::vector<Line>& lines : panelLabels)
    for (const Line& line : lines) scale = std::min(scale, labelScale(line.text, w));
  for (size_t p = 0; p < panelPixels.size(); ++p) {
    std::vector<uint8_t>& panel = panelPixels[p];
    int y = 4;
    for (const Line& line : panelLabels[p]) {
      samples::drawLabel(panel, w, h, 4, y, line.text, scale, 255, line.warn ? 150 : 255, line.warn ? 40 : 255);
      y += 9 * scale + 2;
    }
    const int x0 = int(p % size_t(panels)) * (w + gap), y0 = int(p / size_t(panels)) * (h + gap);
    for (int row = 0; row < h; ++row)
      std::copy_n(panel.begin() + ptrdiff_t(size_t(row) * size_t(w) * 4), size_t(w) * 4,
                  image.begin() + ptrdiff_t((size_t(y0 + row) * size_t(outW) + size_t(x0)) * 4));
  }
  if (Status s = cook::writePng(output, outW, outH, 4, image); !s) {
    std::fprintf(stderr, "glim-tiers: %s\n", s.message().c_str());
    return 2;
  }
  std::printf("wrote %s (%dx%d, %d x %d panels of %dx%d)\n", output.c_str(), outW, outH, panels, rows, w, h);
  return 0;
}
