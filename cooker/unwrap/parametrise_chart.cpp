#include "cooker/unwrap/parametrise_chart.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

namespace glim::cook::unwrap {

namespace {

// An orthonormal frame (u, v) of the plane perpendicular to n.
void planeFrame(const glm::dvec3& n, glm::dvec3& u, glm::dvec3& v) {
  const glm::dvec3 a = std::fabs(n.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
  u = glm::normalize(glm::cross(a, n));
  v = glm::cross(n, u);
}

double signedArea(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c) {
  return 0.5 * ((b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y));
}

size_t localIndex(const std::vector<uint32_t>& points, uint32_t p) {
  return size_t(std::lower_bound(points.begin(), points.end(), p) - points.begin());
}

// LSCM: minimise Σ_T |Σ_j W_j,T (u_j + i v_j)|² / (2 A_T) with two points pinned.
// false when the factorisation fails.
bool solveLscm(const WeldedMesh& m, const std::vector<uint32_t>& tris, const std::vector<uint32_t>& points,
               const std::vector<size_t>& local, size_t pinA, size_t pinB, std::vector<glm::dvec2>& uv) {
  const size_t n = points.size();
  // Unknowns: u and v of every unpinned point.
  std::vector<int64_t> column(n, -1);
  int64_t free = 0;
  for (size_t i = 0; i < n; ++i)
    if (i != pinA && i != pinB) column[i] = free++;
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(tris.size() * 12);
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(Eigen::Index(tris.size() * 2));
  for (size_t r = 0; r < tris.size(); ++r) {
    const size_t t = tris[r];
    const glm::dvec3 p0 = m.points[m.corners[3 * t]], p1 = m.points[m.corners[3 * t + 1]], p2 = m.points[m.corners[3 * t + 2]];
    // The triangle in its own plane: p0 at the origin, p1 on the x axis.
    const glm::dvec3 e1 = p1 - p0, e2 = p2 - p0;
    const double l1 = glm::length(e1);
    const glm::dvec3 x = e1 / l1;
    const glm::dvec3 y = glm::normalize(glm::cross(m.normals[t], x));
    const glm::dvec2 q[3] = {{0.0, 0.0}, {l1, 0.0}, {glm::dot(e2, x), glm::dot(e2, y)}};
    const double scale = 1.0 / std::sqrt(2.0 * m.areas[t]);
    const glm::dvec2 wv[3] = {(q[2] - q[1]) * scale, (q[0] - q[2]) * scale, (q[1] - q[0]) * scale};
    for (int j = 0; j < 3; ++j) {
      const size_t li = local[3 * r + size_t(j)];
      const double wr = wv[j].x, wi = wv[j].y;
      // Real row: wr u - wi v; imaginary row: wi u + wr v.
      if (column[li] >= 0) {
        const int64_t cu = 2 * column[li], cv = cu + 1;
        entries.emplace_back(Eigen::Index(2 * r), Eigen::Index(cu), wr);
        entries.emplace_back(Eigen::Index(2 * r), Eigen::Index(cv), -wi);
        entries.emplace_back(Eigen::Index(2 * r + 1), Eigen::Index(cu), wi);
        entries.emplace_back(Eigen::Index(2 * r + 1), Eigen::Index(cv), wr);
      } else {
        rhs[Eigen::Index(2 * r)] -= wr * uv[li].x - wi * uv[li].y;
        rhs[Eigen::Index(2 * r + 1)] -= wi * uv[li].x + wr * uv[li].y;
      }
    }
  }
  Eigen::SparseMatrix<double> a(Eigen::Index(tris.size() * 2), Eigen::Index(free * 2));
  a.setFromTriplets(entries.begin(), entries.end());
  entries = {};
  const Eigen::SparseMatrix<double> at = a.transpose();
  const Eigen::SparseMatrix<double> normal = at * a;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(normal);
  if (solver.info() != Eigen::Success) return false;
  const Eigen::VectorXd x = solver.solve(at * rhs);
  if (solver.info() != Eigen::Success || !x.allFinite()) return false;
  for (size_t i = 0; i < n; ++i)
    if (column[i] >= 0) uv[i] = {x[Eigen::Index(2 * column[i])], x[Eigen::Index(2 * column[i] + 1)]};
  return true;
}

}  // namespace

ChartUv parametriseChart(const WeldedMesh& m, const std::vector<uint32_t>& tris) {
  ChartUv out;
  for (uint32_t t : tris)
    for (int k = 0; k < 3; ++k) out.points.push_back(m.corners[3 * size_t(t) + size_t(k)]);
  std::sort(out.points.begin(), out.points.end());
  out.points.erase(std::unique(out.points.begin(), out.points.end()), out.points.end());
  std::vector<size_t> local(tris.size() * 3);
  for (size_t r = 0; r < tris.size(); ++r)
    for (int k = 0; k < 3; ++k) local[3 * r + size_t(k)] = localIndex(out.points, m.corners[3 * size_t(tris[r]) + size_t(k)]);

  glm::dvec3 axis(0.0);
  double area = 0.0;
  for (uint32_t t : tris) {
    axis += m.normals[t] * m.areas[t];
    area += m.areas[t];
  }
  axis = glm::length(axis) > 0.0 ? glm::normalize(axis) : m.normals[tris.front()];
  glm::dvec3 fu, fv;
  planeFrame(axis, fu, fv);
  const size_t n = out.points.size();
  std::vector<glm::dvec2> projected(n);
  double minDot = 1.0, height = 0.0, extent = 0.0;
  const glm::dvec3 origin = m.points[out.points.front()];
  for (size_t i = 0; i < n; ++i) {
    const glm::dvec3 d = m.points[out.points[i]] - origin;
    projected[i] = {glm::dot(d, fu), glm::dot(d, fv)};
    height = std::max(height, std::fabs(glm::dot(d, axis)));
    extent = std::max(extent, glm::length(d));
  }
  for (uint32_t t : tris) minDot = std::min(minDot, glm::dot(m.normals[t], axis));
  out.uv = projected;
  out.method = ChartMethod::Projection;
  const bool planar = minDot > 1.0 - 1e-9 && height <= 1e-7 * std::max(extent, 1e-30);
  if (!planar && tris.size() > 1) {
    // Pin the two points farthest apart along the projection's longer axis.
    glm::dvec2 lo = projected[0], hi = projected[0];
    for (const glm::dvec2& p : projected) {
      lo = glm::min(lo, p);
      hi = glm::max(hi, p);
    }
    const int axisIndex = (hi.x - lo.x) >= (hi.y - lo.y) ? 0 : 1;
    size_t pinA = 0, pinB = 0;
    for (size_t i = 0; i < n; ++i) {
      if (projected[i][axisIndex] < projected[pinA][axisIndex]) pinA = i;
      if (projected[i][axisIndex] > projected[pinB][axisIndex]) pinB = i;
    }
    std::vector<glm::dvec2> uv = projected;
    if (pinA != pinB && solveLscm(m, tris, out.points, local, pinA, pinB, uv)) {
      bool folded = false;
      for (size_t r = 0; r < tris.size() && !folded; ++r)
        folded = !(signedArea(uv[local[3 * r]], uv[local[3 * r + 1]], uv[local[3 * r + 2]]) > 0.0);
      if (!folded) {
        out.uv = std::move(uv);
        out.method = ChartMethod::Lscm;
      } else {
        out.method = ChartMethod::ProjectionAfterFold;
      }
    } else {
      out.method = ChartMethod::ProjectionAfterFold;
    }
  }
  // Scale to the surface's area.
  double uvArea = 0.0;
  for (size_t r = 0; r < tris.size(); ++r)
    uvArea += std::fabs(signedArea(out.uv[local[3 * r]], out.uv[local[3 * r + 1]], out.uv[local[3 * r + 2]]));
  if (uvArea > 0.0 && area > 0.0) {
    const double s = std::sqrt(area / uvArea);
    for (glm::dvec2& p : out.uv) p *= s;
  }
  return out;
}

Stretch measureStretch(const std::vector<glm::dvec3>& p, const std::vector<glm::dvec2>& uv) {
  Stretch s;
  double sum2 = 0.0, area3 = 0.0, areaUv = 0.0, worst = 0.0;
  for (size_t t = 0; t + 2 < p.size(); t += 3) {
    const glm::dvec2 &a = uv[t], &b = uv[t + 1], &c = uv[t + 2];
    const double au = signedArea(a, b, c);
    const double a3 = 0.5 * glm::length(glm::cross(p[t + 1] - p[t], p[t + 2] - p[t]));
    if (!(a3 > 0.0)) continue;
    if (!(au > 0.0)) {
      ++s.flipped;
      continue;
    }
    // Sander et al. 2001: the Jacobian's columns S_s, S_t.
    const glm::dvec3 ss = (p[t] * (b.y - c.y) + p[t + 1] * (c.y - a.y) + p[t + 2] * (a.y - b.y)) / (2.0 * au);
    const glm::dvec3 st = (p[t] * (c.x - b.x) + p[t + 1] * (a.x - c.x) + p[t + 2] * (b.x - a.x)) / (2.0 * au);
    const double e = glm::dot(ss, ss), f = glm::dot(ss, st), g = glm::dot(st, st);
    sum2 += 0.5 * (e + g) * a3;
    worst = std::max(worst, std::sqrt(0.5 * ((e + g) + std::sqrt((e - g) * (e - g) + 4.0 * f * f))));
    area3 += a3;
    areaUv += au;
  }
  if (area3 > 0.0 && areaUv > 0.0) {
    const double norm = std::sqrt(areaUv / area3);
    s.l2 = std::sqrt(sum2 / area3) * norm;
    s.lInf = worst * norm;
  }
  return s;
}

Stretch chartStretch(const WeldedMesh& m, const std::vector<uint32_t>& tris, const ChartUv& c) {
  std::vector<glm::dvec3> p;
  std::vector<glm::dvec2> uv;
  p.reserve(tris.size() * 3);
  uv.reserve(tris.size() * 3);
  for (uint32_t t : tris)
    for (int k = 0; k < 3; ++k) {
      const uint32_t q = m.corners[3 * size_t(t) + size_t(k)];
      p.push_back(m.points[q]);
      uv.push_back(c.uv[localIndex(c.points, q)]);
    }
  return measureStretch(p, uv);
}

}  // namespace glim::cook::unwrap
