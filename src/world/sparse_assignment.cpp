#include <algorithm>
#include <limits>
#include <queue>
#include <stdexcept>

#include "tau4d/core/parallel.hpp"
#include "tau4d/world/assignment.hpp"

namespace tau4d {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr std::size_t kFree = std::numeric_limits<std::size_t>::max();

/// Shortest augmenting paths with potentials over a sparse set of start–goal pairs (rows are
/// starts, columns goals). Every pair of the set keeps a reduced cost c − u_row − v_col ≥ 0 and
/// every matched pair a reduced cost of 0, so a perfect matching with duals feasible on *all*
/// pairs is optimal over all of them (linear-programming duality, as in the Hungarian method).
class SparseAssignment {
 public:
  SparseAssignment(std::span<const Vec3> starts, std::span<const Vec3> goals)
      : starts_(starts),
        goals_(goals),
        edges_(starts.size()),
        u_(starts.size(), 0.0),
        v_(goals.size(), 0.0),
        col_of_(starts.size(), kFree),
        row_of_(goals.size(), kFree),
        dist_(goals.size(), kInf),
        pred_(goals.size(), kFree),
        row_dist_(starts.size(), 0.0),
        done_(goals.size(), 0) {}

  [[nodiscard]] double cost(std::size_t i, std::size_t j) const {
    return (goals_[j] - starts_[i]).squaredNorm();
  }

  /// Each start's `k` nearest goals (ties by index), and its potential the cheapest of them.
  void add_nearest(std::size_t k) {
    const std::size_t n = starts_.size();
    k = std::min(k, n);
    parallel_for(n, 64, [&](std::size_t begin, std::size_t end) {
      std::vector<std::pair<double, std::size_t>> all(n);
      for (std::size_t i = begin; i < end; ++i) {
        for (std::size_t j = 0; j < n; ++j) all[j] = {cost(i, j), j};
        std::nth_element(all.begin(), all.begin() + static_cast<std::ptrdiff_t>(k - 1), all.end());
        edges_[i].clear();
        for (std::size_t e = 0; e < k; ++e) edges_[i].push_back(all[e].second);
        std::sort(edges_[i].begin(), edges_[i].end());
        u_[i] = kInf;
        for (const std::size_t j : edges_[i]) u_[i] = std::min(u_[i], cost(i, j));
      }
    });
  }

  /// Matches every free start along a shortest augmenting path.
  void augment_all() {
    for (std::size_t r = 0; r < starts_.size(); ++r) {
      if (col_of_[r] != kFree) continue;
      while (!augment_from(r)) widen(r, all_goals());
    }
  }

  /// Pricing: the pairs outside the set whose reduced cost is negative (at most `k` per start, the
  /// most negative) join it; their starts take the lower potential and, if matched, are freed.
  /// Returns how many pairs joined (0: the duals are feasible on every pair).
  std::size_t add_violations(std::size_t k) {
    const std::size_t n = starts_.size();
    std::vector<std::vector<std::size_t>> joining(n);
    parallel_for(n, 64, [&](std::size_t begin, std::size_t end) {
      std::vector<std::pair<double, std::size_t>> broken;
      for (std::size_t i = begin; i < end; ++i) {
        broken.clear();
        for (std::size_t j = 0; j < n; ++j) {
          const double c = cost(i, j);
          const double reduced = c - u_[i] - v_[j];
          if (reduced < -1e-9 * (1.0 + c) &&
              !std::binary_search(edges_[i].begin(), edges_[i].end(), j))
            broken.emplace_back(reduced, j);
        }
        const std::size_t keep = std::min(k, broken.size());
        std::partial_sort(broken.begin(), broken.begin() + static_cast<std::ptrdiff_t>(keep),
                          broken.end());
        for (std::size_t e = 0; e < keep; ++e) joining[i].push_back(broken[e].second);
      }
    });
    std::size_t joined = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (joining[i].empty()) continue;
      joined += joining[i].size();
      widen(i, joining[i]);
    }
    return joined;
  }

  [[nodiscard]] std::vector<std::size_t> goal_of() const { return col_of_; }
  [[nodiscard]] std::size_t pairs() const {
    std::size_t total = 0;
    for (const auto& e : edges_) total += e.size();
    return total;
  }

 private:
  [[nodiscard]] std::vector<std::size_t> all_goals() const {
    std::vector<std::size_t> all(goals_.size());
    for (std::size_t j = 0; j < all.size(); ++j) all[j] = j;
    return all;
  }

  /// Adds goals to start i's set, lowers its potential to the cheapest reduced pair and frees it
  /// where its match is no longer tight.
  void widen(std::size_t i, const std::vector<std::size_t>& more) {
    std::vector<std::size_t> merged;
    std::set_union(edges_[i].begin(), edges_[i].end(), more.begin(), more.end(),
                   std::back_inserter(merged));
    edges_[i] = std::move(merged);
    double lowest = kInf;
    for (const std::size_t j : edges_[i]) lowest = std::min(lowest, cost(i, j) - v_[j]);
    if (lowest < u_[i] && col_of_[i] != kFree) {
      row_of_[col_of_[i]] = kFree;
      col_of_[i] = kFree;
    }
    u_[i] = std::min(u_[i], lowest);
  }

  bool augment_from(std::size_t root);

  std::span<const Vec3> starts_, goals_;
  std::vector<std::vector<std::size_t>> edges_;  ///< per start, its goals (ascending)
  std::vector<double> u_, v_;
  std::vector<std::size_t> col_of_, row_of_;
  // Dijkstra's labels, reset after each search.
  std::vector<double> dist_;
  std::vector<std::size_t> pred_;
  std::vector<double> row_dist_;
  std::vector<char> done_;
};

/// One Dijkstra search from free start `root` over the alternating paths (a start to a goal at its
/// reduced cost, a matched goal back to its start at 0), to the nearest free goal; the potentials
/// move by the distances so that every pair stays feasible and the path's pairs become tight,
/// then the path flips. False when no free goal is reachable in the set.
bool SparseAssignment::augment_from(std::size_t root) {
  using Label = std::pair<double, std::size_t>;
  std::priority_queue<Label, std::vector<Label>, std::greater<>> heap;
  std::vector<std::size_t> reached_rows{root}, touched, finalised;
  row_dist_[root] = 0.0;
  auto relax = [&](std::size_t i) {
    for (const std::size_t j : edges_[i]) {
      if (done_[j]) continue;
      const double d = row_dist_[i] + cost(i, j) - u_[i] - v_[j];
      if (d < dist_[j]) {
        if (dist_[j] == kInf) touched.push_back(j);
        dist_[j] = d, pred_[j] = i;
        heap.emplace(d, j);
      }
    }
  };
  relax(root);
  std::size_t free_goal = kFree;
  while (!heap.empty() && free_goal == kFree) {
    const auto [d, j] = heap.top();
    heap.pop();
    if (done_[j] || d > dist_[j]) continue;
    done_[j] = 1;
    finalised.push_back(j);
    if (row_of_[j] == kFree) {
      free_goal = j;
      break;
    }
    const std::size_t i = row_of_[j];
    row_dist_[i] = d;
    reached_rows.push_back(i);
    relax(i);
  }
  if (free_goal != kFree) {
    const double reach = dist_[free_goal];
    for (const std::size_t i : reached_rows) u_[i] += reach - row_dist_[i];
    for (const std::size_t j : finalised) v_[j] -= reach - dist_[j];
    for (std::size_t j = free_goal;;) {
      const std::size_t i = pred_[j], previous = col_of_[i];
      row_of_[j] = i, col_of_[i] = j;
      if (i == root) break;
      j = previous;
    }
  }
  for (const std::size_t j : touched) dist_[j] = kInf, done_[j] = 0, pred_[j] = kFree;
  return free_goal != kFree;
}

}  // namespace

Pairing sparse_pairing(std::span<const Vec3> starts, std::span<const Vec3> goals,
                       std::size_t neighbours, int max_rounds) {
  if (starts.size() != goals.size()) throw std::invalid_argument("sparse_pairing: sizes differ");
  if (neighbours < 1) throw std::invalid_argument("sparse_pairing: at least one neighbour");
  Pairing out;
  if (starts.empty()) {
    out.proven_optimal = true;
    return out;
  }
  SparseAssignment solver(starts, goals);
  solver.add_nearest(neighbours);
  for (;;) {
    solver.augment_all();
    ++out.rounds;
    if (solver.add_violations(neighbours) == 0) {
      out.proven_optimal = true;
      break;
    }
    if (out.rounds >= max_rounds) {
      solver.augment_all();
      break;
    }
  }
  out.goal_of = solver.goal_of();
  out.pairs = solver.pairs();
  return out;
}

}  // namespace tau4d
