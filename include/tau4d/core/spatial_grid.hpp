#pragma once
/// A uniform grid over a set of points for fixed-radius neighbour queries (docs/DESIGN.md
/// "Scale"). Building it costs O(N); a query visits only the cells that a ball of the query radius
/// touches, so the work per UAV stays bounded when the fleet grows at a fixed density. Results
/// come in ascending index order, so every sum over neighbours adds its terms in the same order as
/// a loop over all UAVs would, and the outputs are the same bit for bit.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "tau4d/core/types.hpp"

namespace tau4d {

class SpatialGrid {
 public:
  /// Indexes points[i] for every i with included[i] != 0 (all when `included` is empty). The cell
  /// edge is `cell_size` (> 0), grown where needed so that the grid holds at most 8·N + 64 cells:
  /// memory stays O(N) however far apart the points are.
  void build(std::span<const Vec3> points, std::span<const char> included, double cell_size);

  /// Appends to `out` the indices of the indexed points within `radius` of `p` (distance ≤ radius),
  /// in ascending order. Points at infinity or NaN are never indexed.
  void query(const Vec3& p, double radius, std::vector<std::size_t>& out) const;

  [[nodiscard]] std::size_t size() const { return items_.size(); }
  [[nodiscard]] double cell_size() const { return cell_; }

 private:
  [[nodiscard]] std::int64_t axis_cell(double coordinate, int axis) const;
  std::span<const Vec3> points_;
  Vec3 origin_ = Vec3::Zero();
  double cell_ = 1.0;
  std::int64_t dims_[3] = {0, 0, 0};
  std::vector<std::uint32_t> cell_start_;  // prefix sums over cells, size cells + 1
  std::vector<std::uint32_t> items_;       // point indices sorted by cell, then by index
};

}  // namespace tau4d
