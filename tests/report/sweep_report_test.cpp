// Sweep reports: the Pareto front (against a brute-force check), the CSV and markdown
// text, the SVG plot read back with libxml2 (well-formed, one circle per placeable row,
// the front's polyline, escaping, log placement), and the atomic writes.
#include <gtest/gtest.h>

#include <libxml/parser.h>
#include <libxml/tree.h>

#include <algorithm>
#include <charconv>
#include <clocale>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <memory>
#include <random>
#include <tuple>

#include "cooker/report/sweep_report.h"

namespace {

using namespace glim::cook;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

SweepRow row(std::string label, double seconds, double rmse, bool reference = false) {
  SweepRow r;
  r.label = std::move(label);
  r.seconds = seconds;
  r.metrics = {{"rmse", rmse}};
  r.reference = reference;
  return r;
}

// ---------------------------------------------------------------------------
// Pareto front

TEST(SweepPareto, DropsDominatedRowsAndSortsBySeconds) {
  const std::vector<SweepRow> rows = {
      row("mid", 1.0, 0.5),
      row("slow-worse", 2.0, 0.6),   // dominated by mid
      row("slow-best", 2.0, 0.1),
      row("fast", 0.5, 1.0),
      row("slower-same", 3.0, 0.1),  // same error as slow-best, more time
  };
  EXPECT_EQ(paretoFront(rows, "rmse"), (std::vector<size_t>{3, 0, 2}));
}

TEST(SweepPareto, RowsEqualInBothAreAllOnTheFrontInIndexOrder) {
  const std::vector<SweepRow> rows = {
      row("b", 1.0, 0.5), row("a", 1.0, 0.5), row("same-time-worse", 1.0, 0.7), row("fast", 0.2, 0.9),
      row("a-again", 1.0, 0.5),
  };
  EXPECT_EQ(paretoFront(rows, "rmse"), (std::vector<size_t>{3, 0, 1, 4}));
}

TEST(SweepPareto, AllEqualRowsAreAllOnTheFront) {
  const std::vector<SweepRow> rows(5, row("x", 2.0, 0.25));
  EXPECT_EQ(paretoFront(rows, "rmse"), (std::vector<size_t>{0, 1, 2, 3, 4}));
}

TEST(SweepPareto, SingleRowAndNoRows) {
  EXPECT_EQ(paretoFront({row("only", 3.0, 0.1)}, "rmse"), (std::vector<size_t>{0}));
  EXPECT_TRUE(paretoFront({}, "rmse").empty());
}

TEST(SweepPareto, NaNAndMissingMetricsTakeNoPart) {
  std::vector<SweepRow> rows = {row("nan", 0.1, kNaN), row("ok", 1.0, 0.5), row("nan-seconds", kNaN, 0.01)};
  SweepRow other = row("other-metric", 0.01, 0.0);
  other.metrics = {{"max", 0.0}};
  rows.push_back(other);
  EXPECT_EQ(paretoFront(rows, "rmse"), (std::vector<size_t>{1}));
  EXPECT_EQ(paretoFront(rows, "max"), (std::vector<size_t>{3}));
  EXPECT_TRUE(paretoFront(rows, "no-such-metric").empty());
}

TEST(SweepPareto, ReferenceRowsTakeNoPartAndDominateNothing) {
  const std::vector<SweepRow> rows = {row("ref", 0.5, 0.0, true), row("a", 1.0, 0.5), row("b", 2.0, 0.2)};
  EXPECT_EQ(paretoFront(rows, "rmse"), (std::vector<size_t>{1, 2}));
}

TEST(SweepPareto, MatchesTheDefinitionOnRandomRowsWithTies) {
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> coarse(1, 6);  // few values, so many ties
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<SweepRow> rows;
    const int n = 1 + trial % 12;
    for (int i = 0; i < n; ++i) {
      rows.push_back(row(std::to_string(i), coarse(rng) * 0.5, coarse(rng) == 6 ? kNaN : coarse(rng) * 0.01,
                         coarse(rng) == 1));
    }
    std::vector<size_t> expected;
    for (size_t i = 0; i < rows.size(); ++i) {
      const double si = rows[i].seconds, mi = sweepMetric(rows[i], "rmse");
      if (rows[i].reference || std::isnan(mi)) continue;
      bool dominated = false;
      for (size_t j = 0; j < rows.size(); ++j) {
        const double sj = rows[j].seconds, mj = sweepMetric(rows[j], "rmse");
        if (j == i || rows[j].reference || std::isnan(mj)) continue;
        dominated |= sj <= si && mj <= mi && (sj < si || mj < mi);
      }
      if (!dominated) expected.push_back(i);
    }
    std::sort(expected.begin(), expected.end(), [&](size_t a, size_t b) {
      return std::make_tuple(rows[a].seconds, sweepMetric(rows[a], "rmse"), a) <
             std::make_tuple(rows[b].seconds, sweepMetric(rows[b], "rmse"), b);
    });
    ASSERT_EQ(paretoFront(rows, "rmse"), expected) << "trial " << trial;
  }
}

// ---------------------------------------------------------------------------
// CSV and markdown

std::vector<SweepRow> smallSweep() {
  SweepRow a = row("low, fast", 0.25, 0.125);
  a.knobs = {{"texelsPerMeter", "2"}, {"bounces", "64"}};
  a.metrics.push_back({"max", 0.5});
  a.rays = 1000;
  SweepRow b = row("say \"high\"", 4.0, 0.0625);
  b.knobs = {{"texelsPerMeter", "6"}, {"note", "a,b"}};
  b.metrics = {{"max", kNaN}, {"rmse", 0.0625}};  // a different order: the columns keep first-seen order
  b.rays = 18446744073709551615ull;
  SweepRow c = row("worse", 8.0, 0.1);
  c.metrics.push_back({"probe_rmse", 0.001});
  SweepRow ref = row("ref", 100.0, 0.0, true);
  ref.knobs = {{"texelsPerMeter", "12"}};
  ref.rays = 7;
  return {a, b, c, ref};
}

TEST(SweepCsv, ExactTextWithQuotingAndMissingCells) {
  const std::string expected =
      "label,texelsPerMeter,bounces,note,seconds,rays,rmse,max,probe_rmse,pareto\n"
      "\"low, fast\",2,64,,0.25,1000,0.125,0.5,,1\n"
      "\"say \"\"high\"\"\",6,,\"a,b\",4,18446744073709551615,0.0625,,,1\n"
      "worse,,,,8,0,0.1,,0.001,0\n"
      "ref,12,,,100,7,0,,,reference\n";
  EXPECT_EQ(sweepCsv(smallSweep(), "rmse"), expected);
}

TEST(SweepCsv, NumbersReadBackToTheSameDouble) {
  const double values[] = {1.0 / 3.0, 0.1, 1e-7, 123456.789012345, 2.0 / 3.0 * 1e-300};
  std::vector<SweepRow> rows;
  for (double v : values) rows.push_back(row("r", v, v * 7.0));
  const std::string csv = sweepCsv(rows, "rmse");
  size_t line = csv.find('\n') + 1;
  for (double v : values) {
    // "r,<seconds>,0,<rmse>,<pareto>"
    const size_t s0 = line + 2, s1 = csv.find(',', s0);
    const size_t m0 = csv.find(',', s1 + 1) + 1, m1 = csv.find(',', m0);
    double seconds = 0, rmse = 0;
    std::from_chars(csv.data() + s0, csv.data() + s1, seconds);
    std::from_chars(csv.data() + m0, csv.data() + m1, rmse);
    EXPECT_EQ(seconds, v) << csv.substr(s0, s1 - s0);
    EXPECT_EQ(rmse, v * 7.0) << csv.substr(m0, m1 - m0);
    line = csv.find('\n', line) + 1;
  }
}

TEST(SweepMarkdown, SignificantDigitsBoldFrontAndEscapedPipes) {
  std::vector<SweepRow> rows = {row("a|b", 316.44, 0.000123456), row("b", 0.0123456, 9.99996), row("c", 2.5, 12345.0),
                                row("ref", 1234.4, 0.0, true)};
  rows[1].metrics.push_back({"max", kNaN});
  const std::string expected =
      "Pareto front on seconds and rmse, both minimised: rows in **bold**.\n"
      "\n"
      "| label | seconds | rays | rmse | max | pareto |\n"
      "| :--- | ---: | ---: | ---: | ---: | :---: |\n"
      "| **a\\|b** | 316 | 0 | 1.235e-4 |  | yes |\n"
      "| **b** | 0.0123 | 0 | 10 |  | yes |\n"
      "| c | 2.5 | 0 | 12345 |  |  |\n"
      "| ref | 1234 | 0 | 0 |  | reference |\n";
  EXPECT_EQ(sweepMarkdown(rows, "rmse"), expected);
}

// ---------------------------------------------------------------------------
// SVG, read back through libxml2

struct XmlDocDeleter {
  void operator()(xmlDoc* d) const { xmlFreeDoc(d); }
};
using XmlDoc = std::unique_ptr<xmlDoc, XmlDocDeleter>;

XmlDoc parse(const std::string& svg) {
  return XmlDoc(xmlReadMemory(svg.data(), int(svg.size()), "sweep.svg", nullptr, XML_PARSE_NONET));
}

void collect(xmlNode* node, const char* name, std::vector<xmlNode*>& out) {
  for (xmlNode* n = node; n; n = n->next) {
    if (n->type == XML_ELEMENT_NODE && xmlStrcmp(n->name, BAD_CAST name) == 0) out.push_back(n);
    collect(n->children, name, out);
  }
}

std::vector<xmlNode*> elements(const XmlDoc& doc, const char* name) {
  std::vector<xmlNode*> out;
  collect(xmlDocGetRootElement(doc.get()), name, out);
  return out;
}

std::string attr(xmlNode* n, const char* name) {
  xmlChar* v = xmlGetProp(n, BAD_CAST name);
  std::string s = v ? reinterpret_cast<const char*>(v) : "";
  xmlFree(v);
  return s;
}

std::string text(xmlNode* n) {
  xmlChar* v = xmlNodeGetContent(n);
  std::string s = v ? reinterpret_cast<const char*>(v) : "";
  xmlFree(v);
  return s;
}

double number(xmlNode* n, const char* name) { return std::strtod(attr(n, name).c_str(), nullptr); }

// The <circle> whose tooltip starts with "label:".
xmlNode* circleOf(const XmlDoc& doc, const std::string& label) {
  for (xmlNode* c : elements(doc, "circle"))
    if (text(c).rfind(label + ":", 0) == 0) return c;
  return nullptr;
}

std::vector<std::string> textsOfGroup(const XmlDoc& doc, const std::string& cls) {
  std::vector<std::string> out;
  for (xmlNode* g : elements(doc, "g")) {
    if (attr(g, "class") != cls) continue;
    for (xmlNode* t = g->children; t; t = t->next)
      if (t->type == XML_ELEMENT_NODE) out.push_back(text(t));
  }
  return out;
}

TEST(SweepSvg, OneCirclePerPlaceableRowAndANoteForTheRest) {
  std::vector<SweepRow> rows = {row("a", 0.5, 0.01),      row("b", 2.0, 0.001),    row("zero", 1.0, 0.0),
                                row("nan", 1.0, kNaN),    row("neg-time", -1.0, 0.1), row("c", 8.0, 0.002),
                                row("ref", 50.0, 0.0, true), row("ref2", 60.0, 1e-5, true)};
  const XmlDoc doc = parse(sweepSvg(rows, "rmse", "Sweep"));
  ASSERT_TRUE(doc) << "not well-formed XML";
  EXPECT_STREQ(reinterpret_cast<const char*>(xmlDocGetRootElement(doc.get())->name), "svg");
  const auto circles = elements(doc, "circle");
  EXPECT_EQ(circles.size(), 4u);  // a, b, c, ref2; nothing for zero, nan, neg-time, ref
  for (const char* label : {"a", "b", "c", "ref2"}) EXPECT_NE(circleOf(doc, label), nullptr) << label;
  ASSERT_NE(circleOf(doc, "ref2"), nullptr);
  EXPECT_EQ(attr(circleOf(doc, "ref2"), "class"), "row reference");

  std::string note;
  for (xmlNode* t : elements(doc, "text"))
    if (attr(t, "class") == "note") note += text(t);
  for (const char* label : {"zero (rmse 0)", "nan (no rmse)", "neg-time (seconds -1)", "ref (rmse 0)"})
    EXPECT_NE(note.find(label), std::string::npos) << label << " missing from: " << note;
  EXPECT_EQ(note.find("ref2"), std::string::npos);
}

TEST(SweepSvg, PolylineHasOnePointPerFrontRowInSecondsOrder) {
  const std::vector<SweepRow> rows = {row("mid", 1.0, 0.01), row("dominated", 2.0, 0.02), row("best", 4.0, 0.001),
                                      row("fast", 0.1, 0.1), row("twin", 1.0, 0.01)};
  const std::vector<size_t> front = paretoFront(rows, "rmse");
  ASSERT_EQ(front.size(), 4u);
  const XmlDoc doc = parse(sweepSvg(rows, "rmse", "t"));
  ASSERT_TRUE(doc);
  const auto lines = elements(doc, "polyline");
  ASSERT_EQ(lines.size(), 1u);
  std::vector<std::pair<double, double>> pts;
  const std::string points = attr(lines[0], "points");
  for (size_t i = 0; i < points.size();) {
    char* end = nullptr;
    const double x = std::strtod(points.c_str() + i, &end);
    const double y = std::strtod(end + 1, &end);  // skip the comma
    pts.push_back({x, y});
    i = size_t(end - points.c_str());
    while (i < points.size() && points[i] == ' ') ++i;
  }
  ASSERT_EQ(pts.size(), front.size()) << points;
  for (size_t k = 0; k < front.size(); ++k) {
    xmlNode* c = circleOf(doc, rows[front[k]].label);
    ASSERT_NE(c, nullptr);
    EXPECT_NEAR(pts[k].first, number(c, "cx"), 1e-9);
    EXPECT_NEAR(pts[k].second, number(c, "cy"), 1e-9);
    EXPECT_EQ(attr(c, "class"), "row front");
  }
  EXPECT_EQ(attr(circleOf(doc, "dominated"), "class"), "row");
}

TEST(SweepSvg, EscapesLabelsTitleAndMetricAndSurvivesInvalidUtf8) {
  std::vector<SweepRow> rows = {row("<&>", 1.0, 0.1), row("q\"'", 2.0, 0.05), row("bad\xff\x01utf8", 3.0, 0.01),
                                row("h\xc3\xa9 \xce\xa9", 4.0, 0.005),
                                row("<skipped & noted>", 0.0, 0.1)};
  for (auto& r : rows) r.metrics = {{"err<&>", sweepMetric(r, "rmse")}};
  const std::string svg = sweepSvg(rows, "err<&>", "A & B <\"sweep\">");
  const XmlDoc doc = parse(svg);
  ASSERT_TRUE(doc) << svg;
  std::vector<std::string> texts;
  for (xmlNode* t : elements(doc, "text")) texts.push_back(text(t));
  const auto has = [&](const std::string& s) {
    return std::any_of(texts.begin(), texts.end(), [&](const std::string& t) { return t.find(s) != std::string::npos; });
  };
  EXPECT_TRUE(has("<&>"));
  EXPECT_TRUE(has("q\"'"));
  EXPECT_TRUE(has("bad??utf8"));
  EXPECT_TRUE(has("h\xc3\xa9 \xce\xa9"));  // valid UTF-8 passes through
  EXPECT_TRUE(has("A & B <\"sweep\">"));
  EXPECT_TRUE(has("<skipped & noted>"));
  EXPECT_TRUE(has("err<&>"));
  EXPECT_EQ(elements(doc, "circle").size(), 4u);
}

TEST(SweepSvg, TenTimesTheValueIsOneFixedDecadeAway) {
  const std::vector<SweepRow> rows = {row("a", 0.1, 1e-4), row("b", 1.0, 1e-3), row("c", 10.0, 1e-2),
                                      row("d", 0.3, 3e-4), row("e", 3.0, 3e-3)};
  const XmlDoc doc = parse(sweepSvg(rows, "rmse", "t"));
  ASSERT_TRUE(doc);
  const auto cx = [&](const char* l) { return number(circleOf(doc, l), "cx"); };
  const auto cy = [&](const char* l) { return number(circleOf(doc, l), "cy"); };
  const double decade = cx("b") - cx("a");
  EXPECT_GT(decade, 50.0);
  EXPECT_NEAR(cx("c") - cx("b"), decade, 0.011);
  EXPECT_NEAR(cx("e") - cx("d"), decade, 0.011);
  const double decadeY = cy("a") - cy("b");  // larger errors are higher up: smaller y
  EXPECT_GT(decadeY, 50.0);
  EXPECT_NEAR(cy("b") - cy("c"), decadeY, 0.011);
  EXPECT_NEAR(cy("d") - cy("e"), decadeY, 0.011);
  // 0.3 sits log10(3) of a decade right of 0.1.
  EXPECT_NEAR(cx("d") - cx("a"), std::log10(3.0) * decade, 0.011);
}

TEST(SweepSvg, DecadeTickLabelsAndGridlines) {
  const std::vector<SweepRow> rows = {row("a", 0.15, 2e-4), row("b", 12.0, 5e-3)};
  const XmlDoc doc = parse(sweepSvg(rows, "rmse", "t"));
  ASSERT_TRUE(doc);
  EXPECT_EQ(textsOfGroup(doc, "tick-labels"),
            (std::vector<std::string>{"0.1", "1", "10", "100", "1e-4", "1e-3", "0.01"}));
  size_t grid = 0;
  for (xmlNode* g : elements(doc, "g"))
    if (attr(g, "class") == "grid")
      for (xmlNode* l = g->children; l; l = l->next) grid += l->type == XML_ELEMENT_NODE;
  EXPECT_EQ(grid, 4u + 3u);
  std::vector<std::string> axisLabels;
  for (xmlNode* t : elements(doc, "text"))
    if (attr(t, "class") == "axis-label") axisLabels.push_back(text(t));
  EXPECT_EQ(axisLabels, (std::vector<std::string>{"wall time (s)", "rmse"}));
}

TEST(SweepSvg, LabelsOfCoincidentPointsDoNotShareAPosition) {
  const std::vector<SweepRow> rows = {row("first", 1.0, 0.1), row("second", 1.0, 0.1), row("third", 1.0, 0.1)};
  const XmlDoc doc = parse(sweepSvg(rows, "rmse", "t"));
  ASSERT_TRUE(doc);
  std::vector<std::pair<std::string, std::string>> positions;
  for (xmlNode* g : elements(doc, "g")) {
    if (attr(g, "class") != "labels") continue;
    for (xmlNode* t = g->children; t; t = t->next)
      if (t->type == XML_ELEMENT_NODE) positions.push_back({attr(t, "x") + "," + attr(t, "y"), attr(t, "text-anchor")});
  }
  ASSERT_EQ(positions.size(), 3u);
  EXPECT_NE(positions[0], positions[1]);
  EXPECT_NE(positions[0], positions[2]);
  EXPECT_NE(positions[1], positions[2]);
}

TEST(SweepSvg, NothingPlaceableStillMakesAValidPlot) {
  const std::vector<SweepRow> rows = {row("a", 1.0, kNaN), row("b", 0.0, 0.1)};
  const XmlDoc doc = parse(sweepSvg(rows, "rmse", "empty"));
  ASSERT_TRUE(doc);
  EXPECT_TRUE(elements(doc, "circle").empty());
  EXPECT_TRUE(elements(doc, "polyline").empty());
  EXPECT_FALSE(textsOfGroup(doc, "tick-labels").empty());
}

TEST(SweepSvg, SameRowsGiveTheSameBytesInAnyLocale) {
  const std::vector<SweepRow> rows = smallSweep();
  const std::string svg = sweepSvg(rows, "rmse", "t"), csv = sweepCsv(rows, "rmse"), md = sweepMarkdown(rows, "rmse");
  EXPECT_EQ(sweepSvg(rows, "rmse", "t"), svg);
  const char* previous = std::setlocale(LC_ALL, nullptr);
  const std::string saved = previous ? previous : "C";
  bool switched = false;
  for (const char* name : {"de_DE.UTF-8", "de_DE.utf8", "fr_FR.UTF-8", "fr_FR.utf8", "ru_RU.UTF-8"})
    if (std::setlocale(LC_ALL, name)) {
      switched = true;
      break;
    }
  if (!switched)
    GTEST_SKIP() << "no locale with a decimal comma installed (to run this: localedef -i de_DE -f UTF-8 DIR/de_DE.UTF-8, "
                    "then LOCPATH=DIR)";
  const std::string svgThere = sweepSvg(rows, "rmse", "t"), csvThere = sweepCsv(rows, "rmse"),
                    mdThere = sweepMarkdown(rows, "rmse");
  std::setlocale(LC_ALL, saved.c_str());
  EXPECT_EQ(svgThere, svg);
  EXPECT_EQ(csvThere, csv);
  EXPECT_EQ(mdThere, md);
}

// ---------------------------------------------------------------------------
// Files

std::string readFile(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

class SweepFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string tmpl = (std::filesystem::temp_directory_path() / "glim-sweep-XXXXXX").string();
    ASSERT_NE(mkdtemp(tmpl.data()), nullptr);
    dir_ = tmpl;
  }
  void TearDown() override {
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }
  std::filesystem::path dir_;
};

TEST_F(SweepFiles, WritesTheThreeOutputsAndNoTemporaries) {
  const std::vector<SweepRow> rows = smallSweep();
  const std::filesystem::path out = dir_ / "nested" / "sweep";
  ASSERT_TRUE(writeSweepOutputs(out.string(), rows, "rmse", "Small sweep").ok());
  EXPECT_EQ(readFile(out / "sweep.csv"), sweepCsv(rows, "rmse"));
  EXPECT_EQ(readFile(out / "sweep.md"), sweepMarkdown(rows, "rmse"));
  EXPECT_EQ(readFile(out / "sweep.svg"), sweepSvg(rows, "rmse", "Small sweep"));
  size_t files = 0;
  for (const auto& e : std::filesystem::directory_iterator(out)) {
    ++files;
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
  }
  EXPECT_EQ(files, 3u);
  // Writing again replaces the files in place.
  ASSERT_TRUE(writeSweepOutputs(out.string(), {row("one", 1.0, 0.5)}, "rmse", "again").ok());
  EXPECT_EQ(readFile(out / "sweep.csv"), "label,seconds,rays,rmse,pareto\none,1,0,0.5,1\n");
}

TEST_F(SweepFiles, ErrorsNameTheFile) {
  const std::vector<SweepRow> rows = smallSweep();
  std::filesystem::create_directories(dir_ / "sweep.md");  // a folder where a file must go
  const auto st = writeSweepOutputs(dir_.string(), rows, "rmse", "t");
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.message().find((dir_ / "sweep.md").string()), std::string::npos) << st.message();

  std::ofstream(dir_ / "plain-file") << "x";
  const auto notDir = writeSweepOutputs((dir_ / "plain-file").string(), rows, "rmse", "t");
  ASSERT_FALSE(notDir.ok());
  EXPECT_NE(notDir.message().find("plain-file"), std::string::npos) << notDir.message();

  const auto typo = writeSweepOutputs((dir_ / "typo").string(), rows, "rmsee", "t");
  ASSERT_FALSE(typo.ok());
  EXPECT_NE(typo.message().find("rmsee"), std::string::npos) << typo.message();
  EXPECT_FALSE(std::filesystem::exists(dir_ / "typo"));

  EXPECT_FALSE(writeSweepOutputs((dir_ / "none").string(), {}, "rmse", "t").ok());
}

}  // namespace
