#include "cli_common.hpp"

#include <fmt/core.h>
#include <openssl/sha.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <vector>

#include "tau4d/io/model_io.hpp"

namespace tau4d::cli {

CouplingCoefficients parse_k(const std::string& text) {
  std::vector<double> values;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    try {
      std::size_t used = 0;
      const double v = std::stod(item, &used);
      if (used != item.size()) throw std::invalid_argument(item);
      values.push_back(v);
    } catch (const std::exception&) {
      throw UsageError("--k: '" + item + "' is not a number");
    }
  }
  if (values.size() == 1) values.assign(3, values[0]);
  if (values.size() != 3) throw UsageError("--k: expected KX,KY,KZ (or one value for all axes)");
  for (const double v : values) {
    if (!(v >= 0.01 && v <= 0.5))
      throw UsageError(fmt::format("--k: {} is outside [0.01, 0.5]", v));
  }
  return {values[0], values[1], values[2]};
}

PlannerChoice choose_planner(const std::string& name, const std::string& k_text,
                             const std::string& model_path, MaqlModel& model) {
  if (!is_planner_name(name))
    throw UsageError("--planner: unknown planner '" + name + "' (itaug, maql, drho)");
  PlannerChoice choice;
  choice.name = name;
  if (name == "itaug") choice.k = parse_k(k_text);
  if (name == "maql") {
    if (model_path.empty())
      throw UsageError("--model: the maql planner needs a trained model (tau4d train)");
    model = read_model_file(model_path);
    choice.model = &model;
  }
  return choice;
}

/// The resource bound of one plan, checked before anything is allocated (exit 2).
void check_mission_size(const Scenario& sc, const SimulationConfig& sim, const std::string& path) {
  const MissionSize size = mission_size(sc, sim);
  if (size.samples > kMaxPlanSamples || size.grid_points > kMaxPlanSamples) {
    throw UsageError(fmt::format(
        "{}: the mission needs {:.3g} samples at sample_dt {} s ({:.3g} time steps); the "
        "limit is {:.3g}: shorten it, split it, or raise --sample-dt",
        path, size.samples, sim.sample_dt, size.grid_points, kMaxPlanSamples));
  }
}

/// One violation as a line: "uav3: v_max: speed 6.52 > limit 6 at t = 3.250 s".
std::string describe(const Violation& v) {
  const std::string who = v.other.empty() ? v.uav : v.uav + " and " + v.other;
  return fmt::format("{}: {}: {} {:.6g} (limit {:.6g}) at t = {:.3f} s", who, to_string(v.kind),
                     v.quantity, v.value, v.limit, v.time);
}

/// Prints the first `max_lines` violations on stderr.
void print_violations(const CheckReport& report, std::size_t max_lines) {
  for (std::size_t i = 0; i < report.violations.size() && i < max_lines; ++i) {
    std::fprintf(stderr, "  %s\n", describe(report.violations[i]).c_str());
  }
  if (report.violations.size() > max_lines) {
    std::fprintf(stderr, "  ... and %zu more (all of them in the plan file)\n",
                 report.violations.size() - max_lines);
  }
}

std::string sha256_hex(std::string_view bytes) {
  std::array<unsigned char, SHA256_DIGEST_LENGTH> digest{};
  SHA256(reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size(), digest.data());
  std::string hex;
  for (const unsigned char b : digest) hex += fmt::format("{:02x}", b);
  return hex;
}

std::string metres(double value, int digits) {
  if (std::isinf(value) && value > 0) return "none";
  return fmt::format("{:.{}f} m", value, digits);
}

}  // namespace tau4d::cli
