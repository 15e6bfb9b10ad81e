#include "cli_common.hpp"

#include <fmt/core.h>
#include <openssl/sha.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <vector>

#include "tau4d/io/config_io.hpp"
#include "tau4d/io/errors.hpp"
#include "tau4d/io/model_io.hpp"
#include "tau4d/io/scenario_io.hpp"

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

void add_mission_options(CLI::App* c, MissionArgs& a) {
  c->add_option("--scenario", a.scenario, "scenario file")->required();
  c->add_option("--planner", a.planner, planner_name_list())->capture_default_str();
  c->add_option("--k", a.k, "itaug coupling coefficients KX,KY,KZ in [0.01, 0.5], or one value")
      ->capture_default_str();
  c->add_option("--model", a.model, "trained tau-MAQL model (maql)");
  c->add_option("--config", a.config, "run configuration (tau4d.config/1)");
}

PlanRequest mission_request(const MissionArgs& a, MaqlModel& model) {
  PlanRequest request;
  request.scenario = read_scenario_file(a.scenario);
  RunConfig cfg;
  if (!a.config.empty()) apply_config_file(a.config, cfg);
  request.simulation = cfg.simulation;
  request.drho = cfg.drho;
  request.planner = a.planner;
  if (a.planner == kItaugPlanner) request.k = parse_k(a.k);
  if (needs_model(a.planner) && !a.model.empty()) {
    model = read_model_file(a.model);
    request.model = &model;
  } else if (needs_model(a.planner)) {
    if (const std::string path = default_model_path(); !path.empty()) {
      model = read_model_file(path);
      request.model = &model;
      request.options.decisions = "event";  // the best configuration measured (README)
    }
  }
  return request;
}

std::string default_model_path() {
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) return "";
  for (const std::filesystem::path& p :
       {exe.parent_path() / "default-model.json",
        exe.parent_path().parent_path() / "share/tau4d/default-model.json"}) {
    if (std::filesystem::is_regular_file(p, ec)) return p.string();
  }
  return "";
}

void raise_first(const std::vector<RequestProblem>& problems, const std::string& scenario_path) {
  if (problems.empty()) return;
  const RequestProblem& p = problems.front();
  if (p.path == "scenario") throw InputError(scenario_path, "", p.message);
  if (p.path.rfind("scenario.", 0) == 0)
    throw InputError(scenario_path, p.path.substr(9), p.message);
  std::string option = p.path;
  std::replace(option.begin(), option.end(), '_', '-');
  throw UsageError("--" + option + ": " + p.message);
}

std::vector<std::string> split_list(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    if (!item.empty()) out.push_back(item);
  }
  return out;
}

std::vector<std::string> scenario_files(const std::string& dir, const std::string& option) {
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec))
    throw UsageError(option + ": " + dir + " is not a folder");
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.is_regular_file() && entry.path().extension() == ".json")
      files.push_back(entry.path().string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::vector<Scenario> read_cases(const std::vector<std::string>& files, std::size_t from) {
  std::vector<Scenario> cases;
  for (std::size_t i = from; i < files.size(); ++i) cases.push_back(read_scenario_file(files[i]));
  return cases;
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
