#include <algorithm>
#include <cmath>
#include <cstdint>
#include <deque>
#include <limits>
#include <numeric>
#include <stdexcept>

#include "tau4d/core/parallel.hpp"
#include "tau4d/problem/assignment.hpp"

namespace tau4d {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();

/// A goal's value to a start, ordered by value, then by goal index (ties are broken the same way
/// on every machine).
struct Offer {
  double value = kInf;
  std::size_t goal = kNone;
  [[nodiscard]] bool before(const Offer& o) const {
    return value < o.value || (value == o.value && goal < o.goal);
  }
};

/// A k-d tree over the goals for the auction's query: the two goals of least ‖g − s‖² + p_g for a
/// start s at the current prices p. A node keeps its box and a lower bound on its goals' prices;
/// prices only rise in an auction, so a bound that lags behind stays a bound, and a branch whose
/// box distance plus price bound exceeds the second-best value found is skipped.
class PricedGoalTree {
 public:
  PricedGoalTree(std::span<const Vec3> goals, const std::vector<double>& prices)
      : goals_(goals), prices_(prices), order_(goals.size()), leaf_of_(goals.size()) {
    std::iota(order_.begin(), order_.end(), std::size_t{0});
    build(0, goals.size(), kNone);
  }

  /// The `m` best offers to `start`, best first (fewer with fewer goals).
  void best(const Vec3& start, std::size_t m, std::vector<Offer>& top) const {
    top.assign(m, Offer{});
    visit(0, start, top);
    while (!top.empty() && top.back().goal == kNone) top.pop_back();
  }

  /// After goal j's price rose: the price bounds on its path are raised to their goals' minimum.
  void raised(std::size_t j) {
    for (std::size_t k = leaf_of_[j]; k != kNone; k = nodes_[k].parent) {
      Node& node = nodes_[k];
      double low = kInf;
      if (node.left == kNone) {
        for (std::size_t e = node.begin; e < node.end; ++e) low = std::min(low, prices_[order_[e]]);
      } else {
        low = std::min(nodes_[node.left].price_low, nodes_[node.right].price_low);
      }
      if (low == node.price_low) break;
      node.price_low = low;
    }
  }

 private:
  struct Node {
    Vec3 lo, hi;
    double price_low = 0.0;
    std::size_t begin = 0, end = 0;  ///< the goals order_[begin, end)
    std::size_t left = kNone, right = kNone, parent = kNone;
  };

  std::size_t build(std::size_t begin, std::size_t end, std::size_t parent) {
    const std::size_t k = nodes_.size();
    nodes_.push_back(
        {Vec3::Constant(kInf), Vec3::Constant(-kInf), kInf, begin, end, kNone, kNone, parent});
    for (std::size_t e = begin; e < end; ++e) {
      nodes_[k].lo = nodes_[k].lo.cwiseMin(goals_[order_[e]]);
      nodes_[k].hi = nodes_[k].hi.cwiseMax(goals_[order_[e]]);
      nodes_[k].price_low = std::min(nodes_[k].price_low, prices_[order_[e]]);
    }
    if (end - begin <= 8) {
      for (std::size_t e = begin; e < end; ++e) leaf_of_[order_[e]] = k;
      return k;
    }
    int axis = 0;
    (nodes_[k].hi - nodes_[k].lo).maxCoeff(&axis);
    const std::size_t mid = begin + (end - begin) / 2;
    std::nth_element(
        order_.begin() + static_cast<std::ptrdiff_t>(begin),
        order_.begin() + static_cast<std::ptrdiff_t>(mid),
        order_.begin() + static_cast<std::ptrdiff_t>(end), [&](std::size_t a, std::size_t b) {
          return goals_[a][axis] < goals_[b][axis] || (goals_[a][axis] == goals_[b][axis] && a < b);
        });
    const std::size_t left = build(begin, mid, k);
    const std::size_t right = build(mid, end, k);
    nodes_[k].left = left, nodes_[k].right = right;
    return k;
  }

  [[nodiscard]] double bound(std::size_t k, const Vec3& s) const {
    const Node& node = nodes_[k];
    const Vec3 gap = (node.lo - s).cwiseMax(s - node.hi).cwiseMax(0.0);
    return gap.squaredNorm() + node.price_low;
  }

  /// Offers of node k's goals enter `top` (sorted, fixed length); a branch is skipped when its
  /// bound exceeds the last offer kept.
  void visit(std::size_t k, const Vec3& s, std::vector<Offer>& top) const {
    const Node& node = nodes_[k];
    if (node.left == kNone) {
      for (std::size_t e = node.begin; e < node.end; ++e) {
        const std::size_t j = order_[e];
        const Offer o{(goals_[j] - s).squaredNorm() + prices_[j], j};
        if (!o.before(top.back())) continue;
        auto at = top.end() - 1;
        for (; at != top.begin() && o.before(*(at - 1)); --at) *at = *(at - 1);
        *at = o;
      }
      return;
    }
    const double bl = bound(node.left, s), br = bound(node.right, s);
    const auto [near, far] =
        bl <= br ? std::pair{node.left, node.right} : std::pair{node.right, node.left};
    if (std::min(bl, br) <= top.back().value) visit(near, s, top);
    if (std::max(bl, br) <= top.back().value) visit(far, s, top);
  }

  std::span<const Vec3> goals_;
  const std::vector<double>& prices_;
  std::vector<std::size_t> order_, leaf_of_;
  std::vector<Node> nodes_;
};

/// A start's best goals from its last tree query, and a bound below which no other goal's value
/// can lie: prices only rise, so a goal outside the list is worth at least what the first goal left
/// out was worth then. While the list's two best stay below the bound, a bid needs no query.
struct BidCache {
  static constexpr std::size_t kSize = 6;
  std::vector<std::size_t> goals;  ///< kSize per start
  std::vector<std::uint8_t> count;
  std::vector<double> floor;  ///< per start
  explicit BidCache(std::size_t n) : goals(n * kSize), count(n, 0), floor(n, -kInf) {}
};

/// The best and second-best offers to start i at the current prices (second.value is ∞ with one
/// goal), from its cache where that is exact, else from a fresh query that refills the cache.
std::pair<Offer, Offer> best_two(std::size_t i, std::span<const Vec3> starts,
                                 std::span<const Vec3> goals, const std::vector<double>& price,
                                 const PricedGoalTree& tree, BidCache& cache,
                                 std::vector<Offer>& scratch) {
  std::pair<Offer, Offer> top;
  for (std::size_t e = 0; e < cache.count[i]; ++e) {
    const std::size_t j = cache.goals[i * BidCache::kSize + e];
    const Offer o{(goals[j] - starts[i]).squaredNorm() + price[j], j};
    if (o.before(top.first)) {
      top.second = top.first, top.first = o;
    } else if (o.before(top.second)) {
      top.second = o;
    }
  }
  if (cache.count[i] >= 2 && top.second.value < cache.floor[i]) return top;
  tree.best(starts[i], BidCache::kSize + 1, scratch);
  const std::size_t kept = std::min(BidCache::kSize, scratch.size());
  for (std::size_t e = 0; e < kept; ++e) cache.goals[i * BidCache::kSize + e] = scratch[e].goal;
  cache.count[i] = static_cast<std::uint8_t>(kept);
  cache.floor[i] = scratch.size() > BidCache::kSize ? scratch.back().value : kInf;
  return {scratch[0], scratch.size() > 1 ? scratch[1] : Offer{}};
}

/// One auction phase at `epsilon` (Bertsekas, minimising form): the starts whose held goal is not
/// within ε of their best at the current prices let it go (all of them in the first phase), then
/// each waiting start bids for its best goal, raising the price by its margin over the second best
/// plus ε, and takes the goal from its holder, until every start holds one. Every start then holds
/// a goal within ε of its best at the final prices (ε-complementary slackness over all pairs).
void auction_phase(std::span<const Vec3> starts, std::span<const Vec3> goals, PricedGoalTree& tree,
                   std::vector<double>& price, std::vector<std::size_t>& held, double epsilon,
                   BidCache& cache, std::size_t& bids) {
  const std::size_t n = starts.size();
  std::vector<std::size_t> owner(n, kNone);
  std::deque<std::size_t> waiting;
  std::vector<Offer> scratch;
  for (std::size_t i = 0; i < n; ++i) {
    if (held[i] == kNone) {
      waiting.push_back(i);
      continue;
    }
    const double mine = (goals[held[i]] - starts[i]).squaredNorm() + price[held[i]];
    if (mine <= best_two(i, starts, goals, price, tree, cache, scratch).first.value + epsilon) {
      owner[held[i]] = i;
    } else {
      held[i] = kNone;
      waiting.push_back(i);
    }
  }
  while (!waiting.empty()) {
    const std::size_t i = waiting.front();
    waiting.pop_front();
    const auto [best, second] = best_two(i, starts, goals, price, tree, cache, scratch);
    ++bids;
    price[best.goal] += (second.value < kInf ? second.value - best.value : 0.0) + epsilon;
    tree.raised(best.goal);
    if (owner[best.goal] != kNone) {
      held[owner[best.goal]] = kNone;
      waiting.push_back(owner[best.goal]);
    }
    owner[best.goal] = i, held[i] = best.goal;
  }
}

}  // namespace

Pairing auction_pairing(std::span<const Vec3> starts, std::span<const Vec3> goals,
                        const AuctionOptions& options) {
  if (starts.size() != goals.size()) throw std::invalid_argument("auction_pairing: sizes differ");
  if (!(options.tolerance > 0.0)) throw std::invalid_argument("auction_pairing: tolerance > 0");
  const std::size_t n = starts.size();
  Pairing out;
  out.goal_of.resize(n);
  std::iota(out.goal_of.begin(), out.goal_of.end(), std::size_t{0});
  Vec3 lo = Vec3::Constant(kInf), hi = Vec3::Constant(-kInf);
  for (const auto set : {starts, goals})
    for (const Vec3& p : set) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  const double span = n > 0 ? (hi - lo).squaredNorm() : 0.0;
  if (!std::isfinite(span)) throw std::invalid_argument("auction_pairing: points too far apart");
  if (!(span > 0.0)) return out;  // every point the same: every pairing costs 0
  std::vector<double> price(n, 0.0);
  PricedGoalTree tree(goals, price);
  std::fill(out.goal_of.begin(), out.goal_of.end(), kNone);
  BidCache cache(n);
  // ε-scaling: from a sixty-fourth of the squared span, by eighths, until n·ε (the most the
  // total can exceed the optimum by) is within `tolerance` of the total.
  for (double epsilon = span / 64.0;; epsilon /= 8.0) {
    auction_phase(starts, goals, tree, price, out.goal_of, epsilon, cache, out.bids);
    ++out.phases;
    out.total = 0.0;
    for (std::size_t i = 0; i < n; ++i)
      out.total += (goals[out.goal_of[i]] - starts[i]).squaredNorm();
    if (static_cast<double>(n) * epsilon <= options.tolerance * out.total || epsilon < 1e-15 * span)
      break;
  }
  std::vector<double> cheapest(n);
  parallel_for(n, 256, [&](std::size_t begin, std::size_t end) {
    std::vector<Offer> top;
    for (std::size_t i = begin; i < end; ++i) {
      tree.best(starts[i], 1, top);
      cheapest[i] = top.front().value;
    }
  });
  out.lower_bound = 0.0;
  for (std::size_t i = 0; i < n; ++i) out.lower_bound += cheapest[i] - price[i];
  return out;
}

}  // namespace tau4d
