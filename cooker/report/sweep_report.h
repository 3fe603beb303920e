// A quality/time sweep's report: rows of (setting, wall time, error metrics), the
// Pareto front on (seconds, one metric), and that data as CSV, a markdown table and
// an SVG plot with log axes. Pure text in, text out; knows nothing about baking.
// Output is byte-for-byte deterministic and independent of the C locale.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "platform/result.h"

namespace glim::cook {

struct SweepRow {
  std::string label;                                        // names the setting in every output
  std::vector<std::pair<std::string, std::string>> knobs;   // setting name -> value, e.g. {"texelsPerMeter", "6"}
  double seconds = 0.0;                                     // wall time of the run
  std::vector<std::pair<std::string, double>> metrics;      // error name -> value; NaN: not applicable
  uint64_t rays = 0;
  bool reference = false;  // the run the others are measured against: shown, never on the front
};

// The named metric of the row; NaN when the row lacks it (or has NaN). First entry wins on duplicates.
double sweepMetric(const SweepRow& row, const std::string& metric);

// Indices of the rows not dominated in (seconds, metric), both minimised: a row is
// dominated when another is no worse in both and better in one. Rows with a NaN
// seconds or metric and reference rows take no part. Rows equal in both values do
// not dominate each other, so all of them are on the front. Sorted by seconds, then
// metric, then index.
std::vector<size_t> paretoFront(const std::vector<SweepRow>& rows, const std::string& metric);

// Header "label,<knob names>,seconds,rays,<metric names>,pareto" (names in first-seen
// order), one line per row in row order, "\n" line ends. Numbers are the shortest
// text that reads back to the same double (std::to_chars; rays in full); NaN and
// missing knobs or metrics are empty cells. Fields with a comma, quote, CR or LF are quoted (RFC 4180). The pareto cell
// is 1 on the front for `metric`, 0 off it, "reference" for reference rows.
std::string sweepCsv(const std::vector<SweepRow>& rows, const std::string& metric);

// The same columns as a markdown table: seconds rounded to 3 significant digits,
// metrics to 4 (trailing zeros dropped, whole numbers in full, scientific below 1e-3),
// front rows in bold with "yes" in the pareto column. A line above names the metric.
std::string sweepMarkdown(const std::vector<SweepRow>& rows, const std::string& metric);

// A self-contained SVG: `metric` against seconds on log axes (decade gridlines and
// labels), one <circle> per row that can be placed (seconds and metric finite and
// > 0) with its label beside it, the front as a <polyline> through its placeable
// points in seconds order, a legend. Rows that cannot be placed are listed in a
// <text class="note">. Labels and title are XML-escaped; invalid UTF-8 and control
// characters become '?', so the file is always well-formed XML.
std::string sweepSvg(const std::vector<SweepRow>& rows, const std::string& metric, const std::string& title);

// Creates `dir` if needed and writes dir/sweep.csv, dir/sweep.md and dir/sweep.svg,
// each atomically (temporary file + fsync + rename); errors name the file or folder.
// Also fails, writing nothing, when there are no rows or no row has `metric` (a
// mistyped metric would plot nothing).
Status writeSweepOutputs(const std::string& dir, const std::vector<SweepRow>& rows, const std::string& metric,
                         const std::string& title);

}  // namespace glim::cook
