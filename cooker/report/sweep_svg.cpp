// sweepSvg: the sweep plotted on log axes. Layout constants are SVG user units (px).
#include "cooker/report/sweep_report.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "cooker/report/sweep_numbers.h"

namespace glim::cook {

namespace {

using sweep_text::fixed2;
using sweep_text::significant;

// XML text: escaped, with bytes that XML 1.0 cannot hold (invalid UTF-8, C0
// controls other than tab/LF/CR, U+FFFE/U+FFFF) replaced by '?'.

size_t utf8SequenceLength(const std::string& s, size_t i) {
  const auto byte = [&](size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned c = byte(i);
  size_t len = 0;
  unsigned lo = 0x80, hi = 0xBF;  // allowed range of the second byte
  if (c >= 0xC2 && c <= 0xDF) len = 2;
  else if (c >= 0xE0 && c <= 0xEF) {
    len = 3;
    if (c == 0xE0) lo = 0xA0;   // overlong
    if (c == 0xED) hi = 0x9F;   // surrogates
  } else if (c >= 0xF0 && c <= 0xF4) {
    len = 4;
    if (c == 0xF0) lo = 0x90;   // overlong
    if (c == 0xF4) hi = 0x8F;   // past U+10FFFF
  } else {
    return 0;
  }
  if (i + len > s.size()) return 0;
  if (byte(i + 1) < lo || byte(i + 1) > hi) return 0;
  for (size_t k = 2; k < len; ++k)
    if (byte(i + k) < 0x80 || byte(i + k) > 0xBF) return 0;
  if (len == 3 && c == 0xEF && byte(i + 1) == 0xBF && byte(i + 2) >= 0xBE) return 0;  // U+FFFE, U+FFFF
  return len;
}

std::string xmlText(const std::string& s) {
  std::string out;
  for (size_t i = 0; i < s.size();) {
    const auto c = static_cast<unsigned char>(s[i]);
    if (c >= 0x80) {
      const size_t len = utf8SequenceLength(s, i);
      if (len == 0) {
        out += '?';
        ++i;
      } else {
        out.append(s, i, len);
        i += len;
      }
      continue;
    }
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      case '\t': case '\n': case '\r': out += ' '; break;
      default: out += c < 0x20 ? '?' : static_cast<char>(c);
    }
    ++i;
  }
  return out;
}

// Characters a label takes on screen: UTF-8 code points, not bytes.
size_t displayLength(const std::string& s) {
  size_t n = 0;
  for (char c : s)
    if ((static_cast<unsigned char>(c) & 0xC0) != 0x80) ++n;
  return n;
}

// The plot.

// Canvas layout, in SVG user units (px).
constexpr double kPlotLeft = 80, kPlotTop = 48, kPlotWidth = 560, kPlotHeight = 360;
constexpr double kCanvasWidth = 840;
constexpr double kFontSize = 11, kCharWidth = 6.2;  // an average sans-serif glyph at 11 px
constexpr double kRadius = 4, kFrontRadius = 5;
constexpr size_t kNoteLineChars = 120;

const char* const kRowFill = "#9aa5b1";
const char* const kRowStroke = "#52606d";
const char* const kFrontColour = "#d64545";
const char* const kFrontStroke = "#8a1c1c";
const char* const kReferenceColour = "#1f6feb";

bool placeable(double v) { return std::isfinite(v) && v > 0.0; }

// A log axis over whole decades [lo, hi] of log10(value).
struct LogAxis {
  int lo = 0, hi = 1;
  double fraction(double value) const { return (std::log10(value) - lo) / double(hi - lo); }
};

LogAxis logAxisFor(const std::vector<double>& values, int emptyLo) {
  if (values.empty()) return {emptyLo, emptyLo + 1};
  const auto [mn, mx] = std::minmax_element(values.begin(), values.end());
  // The tolerance keeps 10 on "1 to 10", not "1 to 100", when log10 is a hair off.
  LogAxis a{int(std::floor(std::log10(*mn) + 1e-9)), int(std::ceil(std::log10(*mx) - 1e-9))};
  if (a.hi <= a.lo) a.hi = a.lo + 1;
  return a;
}

// 10^k as "0.01" … "1000" and "1e-4", "1e6" outside.
std::string decadeLabel(int k) {
  if (k >= 0 && k <= 3) return std::to_string(int(std::lround(std::pow(10.0, k))));
  if (k < 0 && k >= -2) return "0." + std::string(size_t(-k - 1), '0') + "1";
  return "1e" + std::to_string(k);
}

// Labels every `stride` decades so that at most ten are written.
int decadeStride(const LogAxis& a) { return std::max(1, (a.hi - a.lo + 9) / 10); }

struct Box {
  double x0, y0, x1, y1;
  double overlap(const Box& o) const {
    const double w = std::min(x1, o.x1) - std::max(x0, o.x0);
    const double h = std::min(y1, o.y1) - std::max(y0, o.y0);
    return w > 0 && h > 0 ? w * h : 0.0;
  }
  double area() const { return (x1 - x0) * (y1 - y0); }
};

struct Point {
  size_t row;
  double x, y;
  bool front;
};

struct PlacedLabel {
  double x, y;         // text anchor point (baseline)
  const char* anchor;  // "start", "middle" or "end"
};

// Greedy placement: each label takes the first of eight positions around its point
// that overlaps least with labels already placed, other points and the canvas edge.
// Front points are placed first, so they get the clearest spots.
std::vector<PlacedLabel> placeLabels(const std::vector<SweepRow>& rows, const std::vector<Point>& points,
                                     double canvasHeight) {
  struct Candidate {
    double dx, dy;  // anchor offset from the point; dy to the baseline
    int align;      // -1 end, 0 middle, 1 start
  };
  static const Candidate kCandidates[] = {
      {7, 4, 1}, {-7, 4, -1}, {5, -7, 1}, {5, 15, 1}, {-5, -7, -1}, {-5, 15, -1}, {0, -9, 0}, {0, 18, 0},
  };
  const Box canvas{0, 0, kCanvasWidth, canvasHeight};
  const Box plot{kPlotLeft, kPlotTop, kPlotLeft + kPlotWidth, kPlotTop + kPlotHeight};

  std::vector<size_t> order(points.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return points[a].front && !points[b].front; });

  std::vector<PlacedLabel> placed(points.size());
  std::vector<Box> taken;
  for (size_t i : order) {
    const Point& p = points[i];
    const double width = double(displayLength(rows[p.row].label)) * kCharWidth;
    double bestScore = std::numeric_limits<double>::infinity();
    Box bestBox{};
    for (const Candidate& c : kCandidates) {
      const double ax = p.x + c.dx, baseline = p.y + c.dy;
      const double x0 = c.align > 0 ? ax : c.align < 0 ? ax - width : ax - width / 2;
      const Box box{x0, baseline - kFontSize + 2, x0 + width, baseline + 3};
      double score = 0;
      for (const Box& t : taken) score += box.overlap(t);
      for (const Point& q : points) {
        if (&q == &p) continue;
        score += box.overlap({q.x - kFrontRadius, q.y - kFrontRadius, q.x + kFrontRadius, q.y + kFrontRadius});
      }
      score += 4 * (box.area() - box.overlap(canvas));  // cut off: worst
      score += 0.25 * (box.area() - box.overlap(plot));  // over the axes or legend: tolerable
      if (score < bestScore) {
        bestScore = score;
        bestBox = box;
        placed[i] = {ax, baseline, c.align > 0 ? "start" : c.align < 0 ? "end" : "middle"};
      }
    }
    taken.push_back(bestBox);
  }
  return placed;
}

// Why a row is not on the plot, e.g. "no rmse", "rmse 0", "seconds -1".
std::string unplaceableReason(const SweepRow& row, const std::string& metric) {
  const double m = sweepMetric(row, metric);
  std::vector<std::string> why;
  if (!placeable(row.seconds)) why.push_back(std::isnan(row.seconds) ? "no seconds" : "seconds " + significant(row.seconds, 3));
  if (!placeable(m)) why.push_back(std::isnan(m) ? "no " + metric : metric + " " + significant(m, 4));
  std::string out;
  for (const auto& w : why) out += (out.empty() ? "" : ", ") + w;
  return out;
}

// Splits "a; b; c" into lines of at most kNoteLineChars, breaking only between items.
std::vector<std::string> wrapItems(const std::string& head, const std::vector<std::string>& items) {
  std::vector<std::string> lines{head};
  for (size_t i = 0; i < items.size(); ++i) {
    const std::string piece = items[i] + (i + 1 < items.size() ? ";" : "");
    if (lines.back().size() + 1 + piece.size() > kNoteLineChars && lines.back() != head) lines.push_back(piece);
    else lines.back() += " " + piece;
  }
  return lines;
}

// A circle as a path, for the legend: the document's <circle>s are exactly the rows.
std::string legendMarker(double x, double y, double r, const char* fill, const char* stroke) {
  return "<path d=\"M" + fixed2(x - r) + "," + fixed2(y) + "a" + fixed2(r) + "," + fixed2(r) + " 0 1,0 " +
         fixed2(2 * r) + ",0a" + fixed2(r) + "," + fixed2(r) + " 0 1,0 " + fixed2(-2 * r) + ",0z\" fill=\"" + fill +
         "\" stroke=\"" + stroke + "\"/>\n";
}

}  // namespace

std::string sweepSvg(const std::vector<SweepRow>& rows, const std::string& metric, const std::string& title) {
  const std::vector<size_t> frontOrder = paretoFront(rows, metric);
  std::vector<bool> onFront(rows.size(), false);
  for (size_t i : frontOrder) onFront[i] = true;
  std::vector<size_t> onPlot;
  std::vector<std::string> skipped;
  std::vector<double> xs, ys;
  for (size_t i = 0; i < rows.size(); ++i) {
    const double m = sweepMetric(rows[i], metric);
    if (placeable(rows[i].seconds) && placeable(m)) {
      onPlot.push_back(i);
      xs.push_back(rows[i].seconds);
      ys.push_back(m);
    } else {
      skipped.push_back(rows[i].label + " (" + unplaceableReason(rows[i], metric) + ")");
    }
  }
  const LogAxis ax = logAxisFor(xs, -1), ay = logAxisFor(ys, -3);
  const auto px = [&](double s) { return kPlotLeft + ax.fraction(s) * kPlotWidth; };
  const auto py = [&](double m) { return kPlotTop + kPlotHeight - ay.fraction(m) * kPlotHeight; };

  const std::vector<std::string> note =
      skipped.empty() ? std::vector<std::string>{}
                      : wrapItems("Not on the log axes (values must be positive):", skipped);
  const double noteTop = kPlotTop + kPlotHeight + 62;
  const double height = noteTop + double(note.size()) * 14 + (note.empty() ? 0 : 8);

  std::vector<Point> points;
  for (size_t i : onPlot) points.push_back({i, px(rows[i].seconds), py(sweepMetric(rows[i], metric)), bool(onFront[i])});
  const std::vector<PlacedLabel> labels = placeLabels(rows, points, height);

  const std::string W = fixed2(kCanvasWidth), H = fixed2(height);
  const double right = kPlotLeft + kPlotWidth, bottom = kPlotTop + kPlotHeight;
  std::string o;
  o += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  o += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + W + "\" height=\"" + H + "\" viewBox=\"0 0 " + W + " " +
       H + "\" font-family=\"sans-serif\" font-size=\"" + fixed2(kFontSize) + "\">\n";
  o += "<title>" + xmlText(title) + "</title>\n";
  o += "<rect x=\"0\" y=\"0\" width=\"" + W + "\" height=\"" + H + "\" fill=\"#ffffff\"/>\n";
  o += "<text class=\"title\" x=\"" + fixed2(kCanvasWidth / 2) +
       "\" y=\"26\" text-anchor=\"middle\" font-size=\"15\" font-weight=\"bold\">" + xmlText(title) + "</text>\n";

  // Grid, ticks and decade labels.
  o += "<g class=\"grid\" stroke=\"#d9dee3\" stroke-width=\"1\">\n";
  const int sx = decadeStride(ax), sy = decadeStride(ay);
  for (int k = ax.lo; k <= ax.hi; k += sx) {
    const std::string x = fixed2(px(std::pow(10.0, k)));
    o += "<line x1=\"" + x + "\" y1=\"" + fixed2(kPlotTop) + "\" x2=\"" + x + "\" y2=\"" + fixed2(bottom) + "\"/>\n";
  }
  for (int k = ay.lo; k <= ay.hi; k += sy) {
    const std::string y = fixed2(py(std::pow(10.0, k)));
    o += "<line x1=\"" + fixed2(kPlotLeft) + "\" y1=\"" + y + "\" x2=\"" + fixed2(right) + "\" y2=\"" + y + "\"/>\n";
  }
  o += "</g>\n<g class=\"ticks\" stroke=\"#333333\" stroke-width=\"1\">\n";
  for (int k = ax.lo; k <= ax.hi; ++k) {
    const bool major = (k - ax.lo) % sx == 0;
    const std::string x = fixed2(px(std::pow(10.0, k)));
    o += "<line x1=\"" + x + "\" y1=\"" + fixed2(bottom) + "\" x2=\"" + x + "\" y2=\"" + fixed2(bottom + (major ? 6 : 3)) +
         "\"/>\n";
    for (int d = 2; sx == 1 && k < ax.hi && d <= 9; ++d) {
      const std::string xm = fixed2(px(d * std::pow(10.0, k)));
      o += "<line x1=\"" + xm + "\" y1=\"" + fixed2(bottom) + "\" x2=\"" + xm + "\" y2=\"" + fixed2(bottom + 3) + "\"/>\n";
    }
  }
  for (int k = ay.lo; k <= ay.hi; ++k) {
    const bool major = (k - ay.lo) % sy == 0;
    const std::string y = fixed2(py(std::pow(10.0, k)));
    o += "<line x1=\"" + fixed2(kPlotLeft - (major ? 6 : 3)) + "\" y1=\"" + y + "\" x2=\"" + fixed2(kPlotLeft) +
         "\" y2=\"" + y + "\"/>\n";
    for (int d = 2; sy == 1 && k < ay.hi && d <= 9; ++d) {
      const std::string ym = fixed2(py(d * std::pow(10.0, k)));
      o += "<line x1=\"" + fixed2(kPlotLeft - 3) + "\" y1=\"" + ym + "\" x2=\"" + fixed2(kPlotLeft) + "\" y2=\"" + ym +
           "\"/>\n";
    }
  }
  o += "</g>\n<rect class=\"frame\" x=\"" + fixed2(kPlotLeft) + "\" y=\"" + fixed2(kPlotTop) + "\" width=\"" +
       fixed2(kPlotWidth) + "\" height=\"" + fixed2(kPlotHeight) + "\" fill=\"none\" stroke=\"#333333\"/>\n";
  o += "<g class=\"tick-labels\" fill=\"#333333\">\n";
  for (int k = ax.lo; k <= ax.hi; k += sx)
    o += "<text x=\"" + fixed2(px(std::pow(10.0, k))) + "\" y=\"" + fixed2(bottom + 19) + "\" text-anchor=\"middle\">" +
         decadeLabel(k) + "</text>\n";
  for (int k = ay.lo; k <= ay.hi; k += sy)
    o += "<text x=\"" + fixed2(kPlotLeft - 9) + "\" y=\"" + fixed2(py(std::pow(10.0, k)) + 4) +
         "\" text-anchor=\"end\">" + decadeLabel(k) + "</text>\n";
  o += "</g>\n";
  o += "<text class=\"axis-label\" x=\"" + fixed2(kPlotLeft + kPlotWidth / 2) + "\" y=\"" + fixed2(bottom + 40) +
       "\" text-anchor=\"middle\" font-size=\"12\">wall time (s)</text>\n";
  const std::string yMid = fixed2(kPlotTop + kPlotHeight / 2);
  o += "<text class=\"axis-label\" x=\"22\" y=\"" + yMid + "\" transform=\"rotate(-90 22 " + yMid +
       ")\" text-anchor=\"middle\" font-size=\"12\">" + xmlText(metric) + "</text>\n";

  // The front, under the points.
  std::vector<const Point*> pointOfRow(rows.size(), nullptr);
  for (const Point& p : points) pointOfRow[p.row] = &p;
  std::string front;
  for (size_t i : frontOrder)
    if (const Point* p = pointOfRow[i]) front += (front.empty() ? "" : " ") + fixed2(p->x) + "," + fixed2(p->y);
  if (!front.empty())
    o += "<polyline class=\"pareto\" points=\"" + front + "\" fill=\"none\" stroke=\"" + kFrontColour +
         "\" stroke-width=\"1.5\"/>\n";

  o += "<g class=\"points\">\n";
  for (const Point& p : points) {
    const SweepRow& r = rows[p.row];
    const char* cls = r.reference ? "row reference" : p.front ? "row front" : "row";
    const char* fill = r.reference ? "#ffffff" : p.front ? kFrontColour : kRowFill;
    const char* stroke = r.reference ? kReferenceColour : p.front ? kFrontStroke : kRowStroke;
    o += "<circle class=\"" + std::string(cls) + "\" cx=\"" + fixed2(p.x) + "\" cy=\"" + fixed2(p.y) + "\" r=\"" +
         fixed2(p.front || r.reference ? kFrontRadius : kRadius) + "\" fill=\"" + fill + "\" stroke=\"" + stroke +
         "\" stroke-width=\"1.5\"><title>" + xmlText(r.label) + ": " + significant(r.seconds, 3) + " s, " +
         xmlText(metric) + " " + significant(sweepMetric(r, metric), 4) + "</title></circle>\n";
  }
  o += "</g>\n<g class=\"labels\" fill=\"#1f2933\">\n";
  for (size_t i = 0; i < points.size(); ++i)
    o += "<text x=\"" + fixed2(labels[i].x) + "\" y=\"" + fixed2(labels[i].y) + "\" text-anchor=\"" + labels[i].anchor +
         "\">" + xmlText(rows[points[i].row].label) + "</text>\n";
  o += "</g>\n";

  // Legend, right of the plot.
  const double lx = right + 18, ly = kPlotTop + 4;
  const bool anyReference = std::any_of(points.begin(), points.end(), [&](const Point& p) { return rows[p.row].reference; });
  const int entries = anyReference ? 3 : 2;
  o += "<g class=\"legend\">\n<rect x=\"" + fixed2(lx) + "\" y=\"" + fixed2(ly) + "\" width=\"170\" height=\"" +
       fixed2(12 + entries * 18) + "\" fill=\"#ffffff\" stroke=\"#9aa5b1\"/>\n";
  o += legendMarker(lx + 14, ly + 16, kRadius, kRowFill, kRowStroke);
  o += "<text x=\"" + fixed2(lx + 28) + "\" y=\"" + fixed2(ly + 20) + "\">setting</text>\n";
  o += "<line x1=\"" + fixed2(lx + 5) + "\" y1=\"" + fixed2(ly + 34) + "\" x2=\"" + fixed2(lx + 23) + "\" y2=\"" +
       fixed2(ly + 34) + "\" stroke=\"" + kFrontColour + "\" stroke-width=\"1.5\"/>\n";
  o += legendMarker(lx + 14, ly + 34, kFrontRadius, kFrontColour, kFrontStroke);
  o += "<text x=\"" + fixed2(lx + 28) + "\" y=\"" + fixed2(ly + 38) + "\">Pareto front</text>\n";
  if (anyReference) {
    o += legendMarker(lx + 14, ly + 52, kFrontRadius, "#ffffff", kReferenceColour);
    o += "<text x=\"" + fixed2(lx + 28) + "\" y=\"" + fixed2(ly + 56) + "\">reference</text>\n";
  }
  o += "</g>\n";

  if (!note.empty()) {
    o += "<text class=\"note\" x=\"" + fixed2(kPlotLeft) + "\" y=\"" + fixed2(noteTop) + "\" fill=\"#52606d\">";
    for (size_t i = 0; i < note.size(); ++i)
      o += "<tspan x=\"" + fixed2(kPlotLeft) + "\" dy=\"" + (i == 0 ? "0" : "14") + "\">" + xmlText(note[i]) + "</tspan>";
    o += "</text>\n";
  }
  o += "</svg>\n";
  return o;
}

}  // namespace glim::cook
