#include "cooker/probes/encode_probes.h"

#include <deque>

#include "runtime/math/probe_codec.h"

namespace glim::cook {

std::vector<long> nearestValidProbe(const ProbeGridLayout& layout, const std::vector<uint8_t>& valid) {
  const size_t n = layout.probeCount();
  std::vector<long> source(n, -1);
  // Multi-source breadth-first search from every valid probe, seeded in index order and
  // expanded in a fixed neighbour order: deterministic.
  std::deque<size_t> queue;
  for (size_t i = 0; i < n && i < valid.size(); ++i)
    if (valid[i]) {
      source[i] = long(i);
      queue.push_back(i);
    }
  const glm::ivec3 c = layout.counts;
  const size_t strideY = size_t(c.x), strideZ = size_t(c.x) * size_t(c.y);
  while (!queue.empty()) {
    const size_t i = queue.front();
    queue.pop_front();
    const glm::ivec3 p = layout.cell(i);
    auto visit = [&](bool inside, size_t j) {
      if (inside && source[j] < 0) {
        source[j] = source[i];
        queue.push_back(j);
      }
    };
    visit(p.x > 0, i - 1);
    visit(p.x + 1 < c.x, i + 1);
    visit(p.y > 0, i - strideY);
    visit(p.y + 1 < c.y, i + strideY);
    visit(p.z > 0, i - strideZ);
    visit(p.z + 1 < c.z, i + strideZ);
  }
  return source;
}

std::string ProbeEncodeStats::warning() const {
  std::string w;
  if (clipped)
    w = std::to_string(clipped) + " probe(s) brighter than the half range (luma 65504) scaled down to it";
  if (nonFinite)
    w += (w.empty() ? "" : "; ") + std::to_string(nonFinite) + " probe(s) with NaN/Inf lighting stored as black";
  return w;
}

format::ProbeGrid makeProbeGrid(const BakedProbeGrid& grid, ProbeEncodeStats* stats) {
  format::ProbeGrid out;
  const ProbeGridLayout& l = grid.layout;
  out.origin = {l.origin.x, l.origin.y, l.origin.z};
  out.spacing = {l.spacing.x, l.spacing.y, l.spacing.z};
  out.counts = {uint32_t(l.counts.x), uint32_t(l.counts.y), uint32_t(l.counts.z)};
  const size_t n = l.probeCount();
  out.probes.resize(n);
  const std::vector<long> source = nearestValidProbe(l, grid.valid);
  ProbeEncodeStats s;
  for (size_t i = 0; i < n; ++i) {
    const bool valid = i < grid.valid.size() && grid.valid[i];
    // No valid probe anywhere: black, with the probe's own sun visibility.
    const long from = source[i];
    math::Sh1Rgb sh = from >= 0 && size_t(from) < grid.sh.size() ? grid.sh[size_t(from)] : math::Sh1Rgb{};
    float shadow = from >= 0 && size_t(from) < grid.shadow.size() ? grid.shadow[size_t(from)]
                   : i < grid.shadow.size()                      ? grid.shadow[i]
                                                                 : 1.0f;
    if (!valid && from >= 0) ++s.filled;
    math::ProbeEncodeFlags f;
    out.probes[i] = math::encodeProbe(sh, shadow, valid, &f);
    // Count each stored problem once, at the probe it belongs to.
    if (valid && f.clipped) ++s.clipped;
    if (valid && f.nonFinite) ++s.nonFinite;
  }
  if (stats) {
    stats->clipped += s.clipped;
    stats->nonFinite += s.nonFinite;
    stats->filled += s.filled;
  }
  return out;
}

std::vector<format::ProbeGrid> makeProbeGrids(const ProbeBake& bake, ProbeEncodeStats* stats) {
  std::vector<format::ProbeGrid> out;
  out.reserve(bake.grids.size());
  for (const BakedProbeGrid& g : bake.grids) out.push_back(makeProbeGrid(g, stats));
  return out;
}

}  // namespace glim::cook
