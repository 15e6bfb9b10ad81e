#include "maql_json.hpp"

#include "config_table.hpp"

namespace tau4d::io {

Json maql_config_json(const MaqlConfig& c) { return write_table(maql_table(), c); }

void read_maql_config(const Node& node, MaqlConfig& c) {
  read_table(node, maql_table(), c);
  if (c.k_min >= c.k_max)
    node.child(node.has("k_max") ? "k_max" : "k_min").fail("k_min must be below k_max");
  // Bound the networks' size before anything is allocated: a small file must not ask for gigabytes.
  if (const double parameters = c.parameter_count(); parameters > kMaxModelParameters) {
    node.fail(std::to_string(c.network_count()) + " network(s) of " +
              std::to_string(static_cast<long long>(parameters / c.network_count())) +
              " parameters each exceed the limit of " +
              std::to_string(static_cast<long long>(kMaxModelParameters)) + " in all");
  }
}

}  // namespace tau4d::io
