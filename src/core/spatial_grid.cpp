#include "tau4d/core/spatial_grid.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace tau4d {

std::int64_t SpatialGrid::axis_cell(double coordinate, int axis) const {
  const double c = std::floor((coordinate - origin_[axis]) / cell_);
  return std::clamp(static_cast<std::int64_t>(std::clamp(c, -1.0, 1e15)), std::int64_t{0},
                    dims_[axis] - 1);
}

void SpatialGrid::build(std::span<const Vec3> points, std::span<const char> included,
                        double cell_size) {
  if (!(cell_size > 0.0) || !std::isfinite(cell_size))
    throw std::invalid_argument("SpatialGrid: cell size must be positive and finite");
  if (points.size() >= UINT32_MAX) throw std::length_error("SpatialGrid: too many points");
  points_ = points;
  items_.clear();
  Vec3 lo = Vec3::Constant(INFINITY), hi = Vec3::Constant(-INFINITY);
  for (std::size_t i = 0; i < points.size(); ++i) {
    if ((!included.empty() && !included[i]) || !points[i].allFinite()) continue;
    items_.push_back(static_cast<std::uint32_t>(i));
    lo = lo.cwiseMin(points[i]);
    hi = hi.cwiseMax(points[i]);
  }
  if (items_.empty()) lo = hi = Vec3::Zero();
  origin_ = lo;
  cell_ = cell_size;
  const double budget = 8.0 * static_cast<double>(items_.size()) + 64.0;
  for (;;) {
    double cells = 1.0;
    for (int a = 0; a < 3; ++a) {
      dims_[a] = static_cast<std::int64_t>(std::floor((hi[a] - lo[a]) / cell_)) + 1;
      cells *= static_cast<double>(dims_[a]);
    }
    if (cells <= budget) break;
    cell_ *= std::max(1.01, std::cbrt(cells / budget));
  }
  const auto cells = static_cast<std::size_t>(dims_[0] * dims_[1] * dims_[2]);
  std::vector<std::uint32_t> cell_of(items_.size());
  cell_start_.assign(cells + 1, 0);
  for (std::size_t k = 0; k < items_.size(); ++k) {
    const Vec3& p = points[items_[k]];
    const std::int64_t c =
        (axis_cell(p.z(), 2) * dims_[1] + axis_cell(p.y(), 1)) * dims_[0] + axis_cell(p.x(), 0);
    cell_of[k] = static_cast<std::uint32_t>(c);
    ++cell_start_[static_cast<std::size_t>(c) + 1];
  }
  for (std::size_t c = 0; c < cells; ++c) cell_start_[c + 1] += cell_start_[c];
  // A stable counting sort: within a cell the indices stay ascending.
  std::vector<std::uint32_t> sorted(items_.size());
  std::vector<std::uint32_t> next(cell_start_.begin(), cell_start_.end() - 1);
  for (std::size_t k = 0; k < items_.size(); ++k) sorted[next[cell_of[k]]++] = items_[k];
  items_ = std::move(sorted);
}

void SpatialGrid::query(const Vec3& p, double radius, std::vector<std::size_t>& out) const {
  if (items_.empty() || !p.allFinite() || !(radius >= 0.0)) return;
  const std::size_t first = out.size();
  const double r2 = radius * radius;
  std::int64_t lo[3], hi[3];
  for (int a = 0; a < 3; ++a) {
    lo[a] = axis_cell(p[a] - radius, a);
    hi[a] = axis_cell(p[a] + radius, a);
  }
  for (std::int64_t z = lo[2]; z <= hi[2]; ++z) {
    for (std::int64_t y = lo[1]; y <= hi[1]; ++y) {
      const std::int64_t row = (z * dims_[1] + y) * dims_[0];
      const auto begin = cell_start_[static_cast<std::size_t>(row + lo[0])];
      const auto end = cell_start_[static_cast<std::size_t>(row + hi[0]) + 1];
      for (std::uint32_t k = begin; k < end; ++k) {
        const std::uint32_t j = items_[k];
        if ((points_[j] - p).squaredNorm() <= r2) out.push_back(j);
      }
    }
  }
  std::sort(out.begin() + static_cast<std::ptrdiff_t>(first), out.end());
}

}  // namespace tau4d
