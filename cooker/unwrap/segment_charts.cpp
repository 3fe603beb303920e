#include "cooker/unwrap/segment_charts.h"

#include <cmath>
#include <queue>

namespace glim::cook::unwrap {

namespace {

struct Candidate {
  double cost;
  uint32_t tri;
  bool operator>(const Candidate& o) const { return cost > o.cost || (cost == o.cost && tri > o.tri); }
};

double edgeLength(const WeldedMesh& m, size_t t, int k) {
  return glm::length(m.points[m.corners[3 * t + size_t((k + 1) % 3)]] - m.points[m.corners[3 * t + size_t(k)]]);
}

// Grows charts over the triangles whose chart[t] == free (seeds in the order given);
// each new chart's id comes from nextId().
template <typename NextId>
void grow(const WeldedMesh& m, const SegmentOptions& o, const std::vector<uint32_t>& seeds, int32_t free,
          std::vector<int32_t>& chart, NextId&& nextId) {
  const double cosMax = std::cos(o.maxConeAngle);
  std::priority_queue<Candidate, std::vector<Candidate>, std::greater<Candidate>> heap;
  for (uint32_t seed : seeds) {
    if (chart[seed] != free || m.zeroArea(seed)) continue;
    const int32_t c = nextId();
    chart[seed] = c;
    glm::dvec3 axisSum = m.normals[seed] * m.areas[seed];
    // The share of t's perimeter along edges to triangles of chart c.
    auto sharedShare = [&](size_t t) {
      double shared = 0.0, all = 0.0;
      for (int k = 0; k < 3; ++k) {
        const double len = edgeLength(m, t, k);
        all += len;
        const int32_t nb = m.neighbours[3 * t + size_t(k)];
        if (nb >= 0 && chart[size_t(nb)] == c) shared += len;
      }
      return all > 0.0 ? shared / all : 0.0;
    };
    auto pushNeighbours = [&](size_t t) {
      const glm::dvec3 axis = glm::normalize(axisSum);
      for (int k = 0; k < 3; ++k) {
        const int32_t nb = m.neighbours[3 * t + size_t(k)];
        if (nb < 0 || chart[size_t(nb)] != free) continue;
        const double dev = 1.0 - glm::dot(m.normals[size_t(nb)], axis);
        heap.push({dev + o.seamWeight * (1.0 - sharedShare(size_t(nb))), uint32_t(nb)});
      }
    };
    pushNeighbours(seed);
    while (!heap.empty()) {
      const uint32_t t = heap.top().tri;
      heap.pop();
      if (chart[t] != free) continue;
      const glm::dvec3 axis = glm::normalize(axisSum);
      if (glm::dot(m.normals[t], axis) < cosMax) continue;  // may come back through another neighbour
      chart[t] = c;
      axisSum += m.normals[t] * m.areas[t];
      if (!(glm::length(axisSum) > 0.0)) axisSum = m.normals[t];
      pushNeighbours(t);
    }
  }
}

}  // namespace

std::vector<int32_t> segmentCharts(const WeldedMesh& m, const SegmentOptions& o, int& chartCount) {
  const size_t n = m.triangleCount();
  std::vector<int32_t> chart(n, -1);
  std::vector<uint32_t> all(n);
  for (size_t t = 0; t < n; ++t) all[t] = uint32_t(t);
  chartCount = 0;
  grow(m, o, all, -1, chart, [&] { return chartCount++; });
  return chart;
}

void resegmentChart(const WeldedMesh& m, const SegmentOptions& o, const std::vector<uint32_t>& triangles,
                    std::vector<int32_t>& chart, int& chartCount) {
  if (triangles.empty()) return;
  const int32_t old = chart[triangles.front()];
  const int32_t marker = -2 - old;  // never a chart id
  for (uint32_t t : triangles) chart[t] = marker;
  bool first = true;
  grow(m, o, triangles, marker, chart, [&] {
    if (first) {
      first = false;
      return old;
    }
    return chartCount++;
  });
}

}  // namespace glim::cook::unwrap
