#include "tau4d/plan/hermite_segment.hpp"

#include <algorithm>
#include <cmath>

#include "tau4d/core/status.hpp"

namespace tau4d {

HermiteSegment HermiteSegment::through(double t0, const Vec3& p0, const Vec3& v0, double h,
                                       const Vec3& p1, const Vec3& v1) {
  HermiteSegment s;
  s.t0 = t0;
  s.h = h;
  s.ctrl = {p0, p0 + (h / 3.0) * v0, p1 - (h / 3.0) * v1, p1};
  return s;
}

namespace {

/// de Casteljau's evaluation of a Bézier curve at s.
template <std::size_t N>
Vec3 casteljau(const std::array<Vec3, N>& c, double s) {
  std::array<Vec3, N> w = c;
  for (std::size_t r = 1; r < N; ++r) {
    for (std::size_t i = 0; i + r < N; ++i) w[i] = (1.0 - s) * w[i] + s * w[i + 1];
  }
  return w[0];
}

/// A piece of the curve: its control points (up to 4; `count` used) and its parameter range.
struct Piece {
  std::array<Vec3, 4> c;
  std::size_t count;
  double s0, s1;
};

Vec3 centroid(const Piece& p) {
  Vec3 m = Vec3::Zero();
  for (std::size_t i = 0; i < p.count; ++i) m += p.c[i];
  return m / static_cast<double>(p.count);
}

void split(const Piece& p, Piece& a, Piece& b) {
  a = b = p;
  const double sm = 0.5 * (p.s0 + p.s1);
  a.s1 = b.s0 = sm;
  // de Casteljau at ½ for a curve of `count` points.
  std::array<Vec3, 4> w = p.c;
  const std::size_t n = p.count;
  for (std::size_t r = 1; r < n; ++r) {
    a.c[r - 1] = w[0];
    b.c[n - r] = w[n - r];
    for (std::size_t i = 0; i + r < n; ++i) w[i] = 0.5 * (w[i] + w[i + 1]);
  }
  a.c[n - 1] = w[0];
  b.c[0] = w[0];
}

constexpr int kMaxDepth = 48;

}  // namespace

Vec3 HermiteSegment::position(double t) const {
  const double s = h > 0.0 ? std::clamp((t - t0) / h, 0.0, 1.0) : 0.0;
  return casteljau(ctrl, s);
}

std::array<Vec3, 3> HermiteSegment::velocity_ctrl() const {
  const double f = h > 0.0 ? 3.0 / h : 0.0;
  return {f * (ctrl[1] - ctrl[0]), f * (ctrl[2] - ctrl[1]), f * (ctrl[3] - ctrl[2])};
}

Vec3 HermiteSegment::velocity(double t) const {
  const double s = h > 0.0 ? std::clamp((t - t0) / h, 0.0, 1.0) : 0.0;
  return casteljau(velocity_ctrl(), s);
}

HermiteSegment HermiteSegment::restricted(double ta, double tb) const {
  return through(ta, position(ta), velocity(ta), tb - ta, position(tb), velocity(tb));
}

std::array<Vec3, 4> HermiteSegment::minus(const HermiteSegment& o) const {
  return {ctrl[0] - o.ctrl[0], ctrl[1] - o.ctrl[1], ctrl[2] - o.ctrl[2], ctrl[3] - o.ctrl[3]};
}

namespace {

/// Depth-first branch and bound over halvings of a Bézier curve. `bound(piece)` says whether a
/// piece can still hold a better value than `best` (it prunes the rest); `better(a, b)` orders
/// values. The stack never holds more than one piece per level, so it is a fixed array.
template <class Bound, class Better>
NormExtremum bezier_search(const Piece& root, Bound&& can_improve, Better&& better) {
  NormExtremum best{root.c[0].norm(), 0.0};
  const double end = root.c[root.count - 1].norm();
  if (better(end, best.value)) best = {end, 1.0};
  std::array<std::pair<Piece, int>, kMaxDepth + 2> stack;
  std::size_t top = 0;
  stack[top++] = {root, 0};
  while (top > 0) {
    const auto [p, depth] = stack[--top];
    if (!can_improve(p, best.value)) continue;
    Piece a, b;
    split(p, a, b);
    const double mid = a.c[a.count - 1].norm();
    if (better(mid, best.value)) best = {mid, a.s1};
    if (depth >= kMaxDepth) continue;
    stack[top++] = {b, depth + 1};
    stack[top++] = {a, depth + 1};
  }
  return best;
}

Piece root_piece(std::span<const Vec3> ctrl, const Vec3& shift) {
  Piece root{{}, std::min<std::size_t>(ctrl.size(), 4), 0.0, 1.0};
  for (std::size_t i = 0; i < root.count; ++i) root.c[i] = ctrl[i] - shift;
  return root;
}

}  // namespace

NormExtremum min_norm(std::span<const Vec3> ctrl, const Vec3& q, double tol, double stop_above) {
  // The lower bound of a piece is min_i P_i·û with û toward its centroid (the hull lies in that
  // half-space), never below 0.
  auto can_improve = [&](const Piece& p, double best) {
    const Vec3 m = centroid(p);
    const double mn = m.norm();
    double lower = 0.0;
    if (mn > 0.0) {
      lower = kInfinity;
      for (std::size_t i = 0; i < p.count; ++i) lower = std::min(lower, p.c[i].dot(m) / mn);
      lower = std::max(lower, 0.0);
    }
    return lower < std::min(best - tol, stop_above);
  };
  return bezier_search(root_piece(ctrl, q), can_improve, [](double a, double b) { return a < b; });
}

NormExtremum max_norm(std::span<const Vec3> ctrl, double tol, double stop_below) {
  // The hull lies in the ball of the farthest control point.
  auto can_improve = [&](const Piece& p, double best) {
    double upper = 0.0;
    for (std::size_t i = 0; i < p.count; ++i) upper = std::max(upper, p.c[i].norm());
    return upper > std::max(best + tol, stop_below);
  };
  return bezier_search(root_piece(ctrl, Vec3::Zero()), can_improve,
                       [](double a, double b) { return a > b; });
}

}  // namespace tau4d
