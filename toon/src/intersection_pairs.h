// The broad phase of find_intersections (private to inkwell_toon): which boxes overlap.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

namespace inkwell::toon::detail {

struct Box {
  std::array<double, 3> lo, hi;
};

struct BoxPair {
  std::uint32_t a, b;  ///< indices into the boxes, a != b
};

/// Every pair of boxes that overlap (closed: touching counts), once each, in an order fixed by
/// the input. Cost: O(n log n) sort of the grid entries plus the pairs that share a grid cell;
/// boxes of any mix of sizes (a ground plane among small parts) stay near O(n + pairs).
std::vector<BoxPair> overlapping_boxes(const std::vector<Box>& boxes);

}  // namespace inkwell::toon::detail
