#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <numeric>

#include "cooker/parallel/parallel_for.h"
#include "cooker/unwrap/mesh_charts.h"
#include "cooker/unwrap/mesh_topology.h"
#include "cooker/unwrap/pack_charts.h"
#include "cooker/unwrap/parametrise_chart.h"
#include "cooker/unwrap/segment_charts.h"
#include "cooker/unwrap/unwrap.h"

namespace glim::cook {

using namespace unwrap;

namespace {

std::string count(size_t n, const char* what) { return std::to_string(n) + " " + what; }

}  // namespace

Result<MeshCharts> chartMesh(const Mesh& mesh, const UnwrapOptions& o, const std::string& label) {
  const auto start = std::chrono::steady_clock::now();
  if (!(o.texelsPerUnit > 0.0) || !std::isfinite(o.texelsPerUnit))
    return makeError(label + ": unwrap: texels per unit must be positive, got " + std::to_string(o.texelsPerUnit));
  if (o.padding < 2 || o.padding > 64) return makeError(label + ": unwrap: padding must be in [2, 64], got " + std::to_string(o.padding));
  if (o.maxLayoutSize < 16) return makeError(label + ": unwrap: the largest layout must be at least 16 texels");
  MeshCharts out;
  UnwrapStats& st = out.stats;
  out.welded = weldMesh(mesh);
  const WeldedMesh& w = out.welded;
  st.triangles = w.triangleCount();
  for (const Primitive& p : mesh.primitives) st.verticesBefore += p.positions.size();
  if (st.triangles == 0) return makeError(label + ": unwrap: no triangles");
  st.zeroAreaTriangles = w.zeroAreaTriangles;
  st.nonManifoldEdges = w.nonManifoldEdges;
  st.flippedEdges = w.flippedEdges;
  if (w.zeroAreaTriangles == st.triangles) return makeError(label + ": unwrap: every triangle has zero area");
  if (w.zeroAreaTriangles)
    st.warnings.push_back(label + ": " + count(w.zeroAreaTriangles, "zero-area triangles") +
                          " get lightmap UVs at one point (no texels)");
  if (w.nonManifoldEdges)
    st.warnings.push_back(label + ": " + count(w.nonManifoldEdges, "non-manifold edges") +
                          " (shared by more than two triangles) are cut into chart seams");
  if (w.flippedEdges)
    st.warnings.push_back(label + ": " + count(w.flippedEdges, "edges") +
                          " join triangles of opposite winding; cut into chart seams");

  SegmentOptions so;
  so.maxConeAngle = o.maxConeAngleDegrees * 3.14159265358979323846 / 180.0;
  int chartCount = 0;
  std::vector<int32_t>& chart = out.chartOfTriangle;
  chart = segmentCharts(w, so, chartCount);
  std::vector<std::vector<uint32_t>> members;
  auto collect = [&] {
    members.assign(static_cast<size_t>(chartCount), {});
    for (size_t t = 0; t < chart.size(); ++t)
      if (chart[t] >= 0) members[size_t(chart[t])].push_back(uint32_t(t));
  };
  collect();
  // Flatten; charts that fold or stretch more than allowed are segmented again with a
  // narrower cone (developable parts keep their large charts), down to kSplitLevels times.
  std::vector<ChartUv>& flat = out.flat;
  std::vector<double> chartL2;
  std::vector<size_t> pending(members.size());
  std::iota(pending.begin(), pending.end(), 0);
  constexpr int kSplitLevels = 4;
  for (int level = 0;; ++level) {
    flat.resize(members.size());
    chartL2.resize(members.size(), 1.0);
    std::stable_sort(pending.begin(), pending.end(), [&](size_t a, size_t b) { return members[a].size() > members[b].size(); });
    // One chart per chunk, largest first, so that the big ones do not start last.
    parallelFor(pending.size(), 1, o.threads, [&](size_t begin, size_t end) {
      for (size_t k = begin; k < end; ++k) {
        const size_t c = pending[k];
        flat[c] = parametriseChart(w, members[c]);
        chartL2[c] = chartStretch(w, members[c], flat[c]).l2;
      }
    });
    if (level == kSplitLevels) break;
    std::vector<size_t> failed;
    for (size_t c : pending)
      if (members[c].size() > 1 && (flat[c].method == ChartMethod::ProjectionAfterFold || chartL2[c] > o.maxChartStretch))
        failed.push_back(c);
    if (failed.empty()) break;
    std::sort(failed.begin(), failed.end());
    so.maxConeAngle *= 0.7;
    const int before = chartCount;
    for (size_t c : failed) resegmentChart(w, so, members[c], chart, chartCount);
    collect();
    pending = failed;
    for (int c = before; c < chartCount; ++c) pending.push_back(size_t(c));
  }
  // Zero-area triangles share one extra chart that maps them to a point.
  const int32_t pointChart = out.pointChart = w.zeroAreaTriangles ? chartCount : -1;
  const size_t charts = size_t(chartCount) + (pointChart >= 0 ? 1 : 0);
  flat.resize(charts);
  if (pointChart >= 0) {
    flat[size_t(pointChart)].uv.assign(1, glm::dvec2(0.0));
  }
  for (size_t c = 0; c < size_t(chartCount); ++c) {
    if (flat[c].method == ChartMethod::Lscm) ++st.lscmCharts;
    else if (flat[c].method == ChartMethod::Projection) ++st.projectedCharts;
    else ++st.foldedCharts;
  }
  if (st.foldedCharts)
    st.warnings.push_back(label + ": " + count(st.foldedCharts, "charts") +
                          " folded over under LSCM and were projected onto their mean plane instead");

  std::vector<ChartShape>& shapes = out.shapes;
  shapes.resize(charts);
  for (size_t c = 0; c < charts; ++c) {
    shapes[c].uv = flat[c].uv;
    if (int32_t(c) == pointChart) continue;
    const std::vector<uint32_t>& pts = flat[c].points;
    for (uint32_t t : members[c])
      for (int k = 0; k < 3; ++k)
        shapes[c].triangles.push_back(uint32_t(std::lower_bound(pts.begin(), pts.end(), w.corners[3 * size_t(t) + size_t(k)]) - pts.begin()));
  }
  for (size_t t = 0; t < chart.size(); ++t)
    if (chart[t] >= 0) out.surfaceArea += w.areas[t];
  st.charts = int(charts);
  st.triangles = w.triangleCount();
  st.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

Result<ChartLayout> layoutCharts(const MeshCharts& mc, const UnwrapOptions& o, const std::string& label,
                                 std::vector<std::string>& warnings) {
  if (!(o.texelsPerUnit > 0.0) || !std::isfinite(o.texelsPerUnit))
    return makeError(label + ": unwrap: texels per unit must be positive, got " + std::to_string(o.texelsPerUnit));
  double density = o.texelsPerUnit;
  ChartLayout layout = packCharts(mc.shapes, density, o.padding, false, o.packAttempts);
  for (int attempt = 0; attempt < 8 && std::max(layout.width, layout.height) > o.maxLayoutSize; ++attempt) {
    density *= 0.97 * double(o.maxLayoutSize) / double(std::max(layout.width, layout.height));
    layout = packCharts(mc.shapes, density, o.padding, false, o.packAttempts);
  }
  if (std::max(layout.width, layout.height) > o.maxLayoutSize)
    return makeError(label + ": unwrap: " + std::to_string(mc.shapes.size()) + " charts do not fit a " +
                     std::to_string(o.maxLayoutSize) + "² layout even at " + std::to_string(density) + " texels per unit");
  if (density < o.texelsPerUnit)
    warnings.push_back(label + ": lightmap layout too large for " + std::to_string(o.maxLayoutSize) +
                       "²; made at " + std::to_string(density) + " texels per unit instead of " +
                       std::to_string(o.texelsPerUnit));
  return layout;
}

UnwrapStats applyCharts(Mesh& mesh, const MeshCharts& mc, const std::vector<ChartPlacement>& placements,
                        double density, int width, int height, int group) {
  const auto start = std::chrono::steady_clock::now();
  UnwrapStats st = mc.stats;
  const WeldedMesh& w = mc.welded;
  const std::vector<int32_t>& chart = mc.chartOfTriangle;
  const std::vector<ChartUv>& flat = mc.flat;
  const int32_t pointChart = mc.pointChart;
  st.width = width;
  st.height = height;
  st.texelsPerUnit = density;
  long long rects = 0, touched = 0;
  for (const ChartPlacement& p : placements) {
    rects += static_cast<long long>(p.width) * p.height;
    touched += static_cast<long long>(p.texels);
  }
  st.rectOccupancy = double(rects) / (double(width) * double(height));
  st.texelOccupancy = double(touched) / (double(width) * double(height));
  st.verticesAfter = 0;

  // Texel position of (chart, welded point).
  auto texelOf = [&](int32_t c, uint32_t point) -> glm::dvec2 {
    const ChartPlacement& p = placements[size_t(c)];
    if (c == pointChart) return p.offset;
    const ChartUv& f = flat[size_t(c)];
    const size_t i = size_t(std::lower_bound(f.points.begin(), f.points.end(), point) - f.points.begin());
    return placeUv(p, density, f.uv[i]);
  };

  // Split the vertices: one per (source vertex, chart) used.
  std::vector<Primitive> out(mesh.primitives.size());
  std::vector<glm::dvec3> stretchP;
  std::vector<glm::dvec2> stretchUv;
  stretchP.reserve(st.triangles * 3);
  stretchUv.reserve(st.triangles * 3);
  double chartTexelArea = 0.0;
  st.chartOfTriangle.resize(st.triangles);
  const glm::dvec2 size(width, height);
  size_t tri = 0;
  for (size_t pi = 0; pi < mesh.primitives.size(); ++pi) {
    const Primitive& src = mesh.primitives[pi];
    Primitive& dst = out[pi];
    dst.material = src.material;
    dst.draco = src.draco;
    dst.bounds = src.bounds;
    std::vector<int32_t> firstChart(src.positions.size(), -1);
    std::vector<uint32_t> firstVertex(src.positions.size(), 0);
    std::map<std::pair<uint32_t, int32_t>, uint32_t> more;
    for (size_t i = 0; i + 2 < src.indices.size(); i += 3, ++tri) {
      const int32_t c = chart[tri] >= 0 ? chart[tri] : pointChart;
      st.chartOfTriangle[tri] = chart[tri];
      glm::dvec2 texel[3];
      for (int k = 0; k < 3; ++k) {
        const uint32_t v = src.indices[i + size_t(k)];
        texel[k] = texelOf(c, w.corners[3 * tri + size_t(k)]);
        auto newVertex = [&] {
          const uint32_t nv = uint32_t(dst.positions.size());
          dst.positions.push_back(src.positions[v]);
          if (!src.normals.empty()) dst.normals.push_back(src.normals[v]);
          if (!src.tangents.empty()) dst.tangents.push_back(src.tangents[v]);
          if (!src.uv0.empty()) dst.uv0.push_back(src.uv0[v]);
          dst.uv1.push_back(glm::vec2(texel[k] / size));
          return nv;
        };
        if (firstChart[v] < 0) {
          firstChart[v] = c;
          firstVertex[v] = newVertex();
        }
        if (firstChart[v] == c) {
          dst.indices.push_back(firstVertex[v]);
        } else {
          auto [it, inserted] = more.try_emplace({v, c}, 0u);
          if (inserted) it->second = newVertex();
          dst.indices.push_back(it->second);
        }
      }
      if (chart[tri] >= 0) {
        for (int k = 0; k < 3; ++k) {
          stretchP.push_back(w.points[w.corners[3 * tri + size_t(k)]]);
          stretchUv.push_back(texel[k]);
        }
        chartTexelArea += 0.5 * std::fabs((texel[1].x - texel[0].x) * (texel[2].y - texel[0].y) -
                                          (texel[2].x - texel[0].x) * (texel[1].y - texel[0].y));
      }
    }
    st.verticesAfter += dst.positions.size();
  }
  const Stretch s = measureStretch(stretchP, stretchUv);
  st.l2Stretch = s.l2;
  st.lInfStretch = s.lInf;
  st.occupancy = chartTexelArea / (double(width) * double(height));
  for (size_t pi = 0; pi < out.size(); ++pi) mesh.primitives[pi] = std::move(out[pi]);
  mesh.lightmapGrid = LightmapGrid{width, height, float(density), group};
  st.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return st;
}

Result<UnwrapStats> unwrapMesh(Mesh& mesh, const UnwrapOptions& o, const std::string& label) {
  const auto start = std::chrono::steady_clock::now();
  auto charts = chartMesh(mesh, o, label);
  if (!charts) return charts.error();
  std::vector<std::string> warnings;
  auto layout = layoutCharts(*charts, o, label, warnings);
  if (!layout) return layout.error();
  UnwrapStats st = applyCharts(mesh, *charts, layout->charts, layout->texelsPerUnit, layout->width, layout->height);
  for (std::string& s : warnings) st.warnings.push_back(std::move(s));
  st.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return st;
}

}  // namespace glim::cook
