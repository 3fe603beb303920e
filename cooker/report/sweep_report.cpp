#include "cooker/report/sweep_report.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <system_error>
#include <tuple>

#include "cooker/pack/write_level_file.h"
#include "cooker/report/sweep_numbers.h"

namespace glim::cook {

namespace {

using sweep_text::exact;
using sweep_text::significant;

// Columns shared by the CSV and the markdown table.

struct Columns {
  std::vector<std::string> knobs, metrics;  // first-seen order over all rows
};

void addName(std::vector<std::string>& names, const std::string& name) {
  if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
}

Columns columnsOf(const std::vector<SweepRow>& rows) {
  Columns c;
  for (const SweepRow& r : rows) {
    for (const auto& k : r.knobs) addName(c.knobs, k.first);
    for (const auto& m : r.metrics) addName(c.metrics, m.first);
  }
  return c;
}

const std::string* knobValue(const SweepRow& row, const std::string& name) {
  for (const auto& k : row.knobs)
    if (k.first == name) return &k.second;
  return nullptr;
}

std::vector<bool> frontMask(const std::vector<SweepRow>& rows, const std::string& metric) {
  std::vector<bool> on(rows.size(), false);
  for (size_t i : paretoFront(rows, metric)) on[i] = true;
  return on;
}

std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

std::string markdownCell(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '|') out += "\\|";
    else if (c == '\n' || c == '\r') out += ' ';
    else out += c;
  }
  return out;
}

}  // namespace

double sweepMetric(const SweepRow& row, const std::string& metric) {
  for (const auto& m : row.metrics)
    if (m.first == metric) return m.second;
  return std::numeric_limits<double>::quiet_NaN();
}

std::vector<size_t> paretoFront(const std::vector<SweepRow>& rows, const std::string& metric) {
  std::vector<size_t> candidates;
  for (size_t i = 0; i < rows.size(); ++i)
    if (!rows[i].reference && !std::isnan(rows[i].seconds) && !std::isnan(sweepMetric(rows[i], metric)))
      candidates.push_back(i);
  const auto key = [&](size_t i) { return std::make_tuple(rows[i].seconds, sweepMetric(rows[i], metric), i); };
  std::sort(candidates.begin(), candidates.end(), [&](size_t a, size_t b) { return key(a) < key(b); });

  // In that order a row is dominated exactly when an earlier row has a lower metric,
  // or the same metric at fewer seconds (same both: a tie, which dominates nothing).
  std::vector<size_t> front;
  double best = std::numeric_limits<double>::infinity(), bestSeconds = 0.0;
  bool any = false;
  for (size_t i : candidates) {
    const double s = rows[i].seconds, m = sweepMetric(rows[i], metric);
    const bool dominated = any && (best < m || (best == m && bestSeconds < s));
    if (!dominated) front.push_back(i);
    if (!any || m < best) {
      best = m;
      bestSeconds = s;
      any = true;
    }
  }
  return front;
}

std::string sweepCsv(const std::vector<SweepRow>& rows, const std::string& metric) {
  const Columns cols = columnsOf(rows);
  const std::vector<bool> onFront = frontMask(rows, metric);
  std::string out = "label";
  for (const auto& k : cols.knobs) out += "," + csvField(k);
  out += ",seconds,rays";
  for (const auto& m : cols.metrics) out += "," + csvField(m);
  out += ",pareto\n";
  for (size_t i = 0; i < rows.size(); ++i) {
    const SweepRow& r = rows[i];
    out += csvField(r.label);
    for (const auto& k : cols.knobs) {
      const std::string* v = knobValue(r, k);
      out += "," + (v ? csvField(*v) : std::string());
    }
    out += "," + exact(r.seconds) + "," + std::to_string(r.rays);
    for (const auto& m : cols.metrics) out += "," + exact(sweepMetric(r, m));
    out += std::string(",") + (r.reference ? "reference" : onFront[i] ? "1" : "0") + "\n";
  }
  return out;
}

std::string sweepMarkdown(const std::vector<SweepRow>& rows, const std::string& metric) {
  const Columns cols = columnsOf(rows);
  const std::vector<bool> onFront = frontMask(rows, metric);
  std::string out = "Pareto front on seconds and " + markdownCell(metric) + ", both minimised: rows in **bold**.\n\n";
  std::string header = "| label |", rule = "| :--- |";
  for (const auto& k : cols.knobs) {
    header += " " + markdownCell(k) + " |";
    rule += " :--- |";
  }
  header += " seconds | rays |";
  rule += " ---: | ---: |";
  for (const auto& m : cols.metrics) {
    header += " " + markdownCell(m) + " |";
    rule += " ---: |";
  }
  out += header + " pareto |\n" + rule + " :---: |\n";
  for (size_t i = 0; i < rows.size(); ++i) {
    const SweepRow& r = rows[i];
    const std::string label = markdownCell(r.label);
    out += "| " + (onFront[i] && !label.empty() ? "**" + label + "**" : label) + " |";
    for (const auto& k : cols.knobs) {
      const std::string* v = knobValue(r, k);
      out += " " + (v ? markdownCell(*v) : std::string()) + " |";
    }
    out += " " + significant(r.seconds, 3) + " | " + std::to_string(r.rays) + " |";
    for (const auto& m : cols.metrics) out += " " + significant(sweepMetric(r, m), 4) + " |";
    out += std::string(" ") + (r.reference ? "reference" : onFront[i] ? "yes" : "") + " |\n";
  }
  return out;
}

Status writeSweepOutputs(const std::string& dir, const std::vector<SweepRow>& rows, const std::string& metric,
                         const std::string& title) {
  if (rows.empty()) return makeError(dir + ": no sweep rows to write");
  const bool known = std::any_of(rows.begin(), rows.end(), [&](const SweepRow& r) {
    return std::any_of(r.metrics.begin(), r.metrics.end(), [&](const auto& m) { return m.first == metric; });
  });
  if (!known) return makeError(dir + "/sweep.svg: no row has the metric \"" + metric + "\"");
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return makeError(dir + ": cannot create: " + ec.message());
  const std::pair<const char*, std::string> files[] = {
      {"/sweep.csv", sweepCsv(rows, metric)},
      {"/sweep.md", sweepMarkdown(rows, metric)},
      {"/sweep.svg", sweepSvg(rows, metric, title)},
  };
  for (const auto& [name, text] : files) {
    const std::vector<uint8_t> bytes(text.begin(), text.end());
    if (auto st = pack::writeFileAtomically(dir + name, bytes); !st) return st;
  }
  return {};
}

}  // namespace glim::cook
