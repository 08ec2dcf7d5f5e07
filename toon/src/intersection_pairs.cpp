// overlapping_boxes: a grid per size class. Level l has cells 2^l times the median box, and a box
// lives in the first level where it spans at most 2 cells per axis (a ground plane sits in a
// coarse level alone, not in millions of fine cells). Pairs within a level meet in its cells; a
// box meets those of coarser levels by looking up the cells it overlaps there. A pair is kept
// only in the cell (of the coarser box's level) holding the low corner of the two boxes'
// overlap: once.
#include "intersection_pairs.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace inkwell::toon::detail {

namespace {

bool boxes_overlap(const Box& a, const Box& b) {
  for (int d = 0; d < 3; ++d)
    if (a.hi[d] < b.lo[d] || b.hi[d] < a.lo[d]) return false;
  return true;
}

}  // namespace

std::vector<BoxPair> overlapping_boxes(const std::vector<Box>& boxes) {
  constexpr double kGrowth = 2;
  constexpr int kLevels = 24;
  constexpr std::uint32_t kAxisCells = 1u << 21;  // a key holds 21 bits per axis
  std::vector<BoxPair> out;
  if (boxes.size() < 2) return out;
  std::array<double, 3> lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
  std::vector<double> size(boxes.size());
  for (size_t i = 0; i < boxes.size(); ++i) {
    double m = 0;
    for (int d = 0; d < 3; ++d) {
      lo[d] = std::min(lo[d], boxes[i].lo[d]);
      hi[d] = std::max(hi[d], boxes[i].hi[d]);
      m = std::max(m, boxes[i].hi[d] - boxes[i].lo[d]);
    }
    size[i] = m;
  }
  std::vector<double> sorted = size;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2), sorted.end());
  double extent = 0;
  for (int d = 0; d < 3; ++d) extent = std::max(extent, hi[d] - lo[d]);
  const double base = std::max({sorted[sorted.size() / 2], extent / double(kAxisCells - 1), 1e-300});
  double cell[kLevels];
  for (int l = 0; l < kLevels; ++l) cell[l] = base * std::pow(kGrowth, l);
  // A box's cells at level l: [c0, c1] per axis (monotonic in the coordinate, so the cell of the
  // overlap's low corner is the per-axis max of the two boxes' c0).
  struct Cells {
    std::uint32_t c0[3], c1[3];
  };
  auto cells_of = [&](const Box& t, int l) {
    Cells c{};
    for (int d = 0; d < 3; ++d) {
      c.c0[d] = static_cast<std::uint32_t>(std::clamp(std::floor((t.lo[d] - lo[d]) / cell[l]), 0.0, double(kAxisCells - 1)));
      c.c1[d] = static_cast<std::uint32_t>(std::clamp(std::floor((t.hi[d] - lo[d]) / cell[l]), 0.0, double(kAxisCells - 1)));
    }
    return c;
  };
  auto key = [](std::uint64_t x, std::uint64_t y, std::uint64_t z) { return (x << 42) | (y << 21) | z; };
  auto low_corner = [&](const Cells& a, const Cells& b) {
    return key(std::max(a.c0[0], b.c0[0]), std::max(a.c0[1], b.c0[1]), std::max(a.c0[2], b.c0[2]));
  };
  struct Entry {
    std::uint64_t key;
    std::uint32_t tri;
    bool operator<(const Entry& o) const { return key != o.key ? key < o.key : tri < o.tri; }
  };
  std::vector<Entry> grid[kLevels];
  std::vector<int> level(boxes.size());
  std::vector<Cells> own(boxes.size());  // each box's cells at its own level
  for (size_t i = 0; i < boxes.size(); ++i) {
    int l = 0;
    while (l + 1 < kLevels && size[i] > cell[l]) ++l;  // spans at most 2 cells per axis
    level[i] = l;
    own[i] = cells_of(boxes[i], l);
    const Cells& c = own[i];
    for (std::uint64_t x = c.c0[0]; x <= c.c1[0]; ++x)
      for (std::uint64_t y = c.c0[1]; y <= c.c1[1]; ++y)
        for (std::uint64_t z = c.c0[2]; z <= c.c1[2]; ++z) grid[l].push_back({key(x, y, z), static_cast<std::uint32_t>(i)});
  }
  for (auto& g : grid) std::sort(g.begin(), g.end());
  // Within each level: the pairs of each cell.
  for (int l = 0; l < kLevels; ++l) {
    const std::vector<Entry>& g = grid[l];
    for (size_t c = 0; c < g.size();) {
      size_t e = c;
      while (e < g.size() && g[e].key == g[c].key) ++e;
      for (size_t i = c; i < e; ++i)
        for (size_t j = i + 1; j < e; ++j) {
          const std::uint32_t a = g[i].tri, b = g[j].tri;
          if (low_corner(own[a], own[b]) == g[c].key && boxes_overlap(boxes[a], boxes[b])) out.push_back({a, b});
        }
      c = e;
    }
  }
  // Each box against the coarser levels' boxes in the cells it overlaps there.
  for (size_t i = 0; i < boxes.size(); ++i) {
    for (int l = level[i] + 1; l < kLevels; ++l) {
      const std::vector<Entry>& g = grid[l];
      if (g.empty()) continue;
      const Cells a = cells_of(boxes[i], l);
      for (std::uint64_t x = a.c0[0]; x <= a.c1[0]; ++x)
        for (std::uint64_t y = a.c0[1]; y <= a.c1[1]; ++y)
          for (std::uint64_t z = a.c0[2]; z <= a.c1[2]; ++z) {
            const std::uint64_t k = key(x, y, z);
            for (auto it = std::lower_bound(g.begin(), g.end(), Entry{k, 0}); it != g.end() && it->key == k; ++it)
              if (low_corner(a, own[it->tri]) == k && boxes_overlap(boxes[i], boxes[it->tri]))
                out.push_back({static_cast<std::uint32_t>(i), it->tri});
          }
    }
  }
  return out;
}

}  // namespace inkwell::toon::detail
