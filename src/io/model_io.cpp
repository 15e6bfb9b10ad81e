#include "tau4d/io/model_io.hpp"

#include <cmath>

#include "json_util.hpp"
#include "maql_json.hpp"
#include "tau4d/io/files.hpp"

namespace tau4d {

using io::Json;
using io::Node;

namespace {

/// The optional "input_range": {"min": [...], "max": [...]} with state_dim finite entries, min ≤
/// max.
InputRange read_input_range(const Node& root, int state_dim) {
  const Node range = root.child("input_range");
  range.expect_object({"min", "max"});
  InputRange r;
  r.lo.resize(state_dim);
  r.hi.resize(state_dim);
  for (const auto& [key, out] : {std::pair{"min", &r.lo}, std::pair{"max", &r.hi}}) {
    const Node list = range.child(key);
    list.expect_array();
    if (list.size() != static_cast<std::size_t>(state_dim))
      list.fail("must have " + std::to_string(state_dim) + " entries (one per state input)");
    for (int a = 0; a < state_dim; ++a) (*out)[a] = list.at(static_cast<std::size_t>(a)).number();
  }
  for (int a = 0; a < state_dim; ++a) {
    if (r.lo[a] > r.hi[a]) range.child("min").at(static_cast<std::size_t>(a)).fail("exceeds max");
  }
  return r;
}

}  // namespace

std::string model_to_json(const MaqlModel& model) {
  Json doc;
  doc["format"] = kModelFormat;
  doc["seed"] = model.seed;
  doc["state_dim"] = model.state_dim();
  doc["action_dim"] = 3;
  doc["config"] = io::maql_config_json(model.config);
  Json networks = Json::array();
  for (const WfnnqAgent& agent : model.agents) {
    Json layers = Json::array();
    const Mlp& net = agent.network();
    for (int l = 0; l < net.layers(); ++l) {
      const Eigen::MatrixXd& w = net.weights()[static_cast<std::size_t>(l)];
      Json rows = Json::array();
      for (Eigen::Index i = 0; i < w.rows(); ++i) {
        Json row = Json::array();
        for (Eigen::Index j = 0; j < w.cols(); ++j) row.push_back(w(i, j));
        rows.push_back(std::move(row));
      }
      Json bias = Json::array();
      const Eigen::VectorXd& b = net.biases()[static_cast<std::size_t>(l)];
      for (Eigen::Index i = 0; i < b.size(); ++i) bias.push_back(b(i));
      layers.push_back({{"weights", std::move(rows)}, {"bias", std::move(bias)}});
    }
    networks.push_back({{"updates", agent.updates()}, {"layers", std::move(layers)}});
  }
  doc["networks"] = std::move(networks);
  if (!model.trained_inputs.empty()) {
    Json lo = Json::array(), hi = Json::array();
    for (Eigen::Index a = 0; a < model.trained_inputs.lo.size(); ++a) {
      lo.push_back(model.trained_inputs.lo[a]);
      hi.push_back(model.trained_inputs.hi[a]);
    }
    doc["input_range"] = {{"min", std::move(lo)}, {"max", std::move(hi)}};
  }
  io::require_finite(doc, "the model");
  return doc.dump() + "\n";
}

MaqlModel parse_model(std::string_view text, const std::string& file) {
  const Json doc = io::parse_json(text, file);
  const Node root(doc, "", file);
  root.expect_object(
      {"format", "seed", "state_dim", "action_dim", "config", "networks", "input_range"});
  if (root.child("format").string() != kModelFormat) {
    root.child("format").fail("must be \"" + std::string(kModelFormat) + "\" (not a tau4d model?)");
  }
  MaqlModel model;
  const Node seed = root.child("seed");
  if (!seed.value().is_number_unsigned()) seed.fail("must be a non-negative integer");
  model.seed = seed.value().get<std::uint64_t>();
  io::read_maql_config(root.child("config"), model.config);
  model.config.learner.state_dim = model.state_dim();
  if (root.child("state_dim").integer() != model.state_dim()) {
    root.child("state_dim")
        .fail("does not match config (expected " + std::to_string(model.state_dim()) + ")");
  }
  if (root.child("action_dim").integer() != 3) root.child("action_dim").fail("must be 3");
  const Node networks = root.child("networks");
  networks.expect_array();
  const auto expected_networks = static_cast<std::size_t>(model.config.network_count());
  if (networks.size() != expected_networks) {
    networks.fail("has " + std::to_string(networks.size()) + " networks, config implies " +
                  std::to_string(expected_networks));
  }
  const WfnnqConfig& lc = model.config.learner;
  const std::vector<int> sizes = wfnnq_layer_sizes(lc);
  for (std::size_t n = 0; n < networks.size(); ++n) {
    const Node net = networks.at(n);
    net.expect_object({"updates", "layers"});
    const Node layers = net.child("layers");
    layers.expect_array();
    if (layers.size() != sizes.size() - 1)
      layers.fail("must have " + std::to_string(sizes.size() - 1) + " layers");
    Rng dummy(0);
    Mlp mlp(MlpShape{lc.state_dim, lc.hidden, sizes.back()}, dummy);
    for (std::size_t l = 0; l + 1 < sizes.size(); ++l) {
      const Node layer = layers.at(l);
      layer.expect_object({"weights", "bias"});
      const Node rows = layer.child("weights");
      rows.expect_array();
      if (rows.size() != static_cast<std::size_t>(sizes[l + 1]))
        rows.fail("must have " + std::to_string(sizes[l + 1]) + " rows");
      for (std::size_t i = 0; i < rows.size(); ++i) {
        const Node row = rows.at(i);
        row.expect_array();
        if (row.size() != static_cast<std::size_t>(sizes[l]))
          row.fail("must have " + std::to_string(sizes[l]) + " columns");
        for (std::size_t j = 0; j < row.size(); ++j) {
          mlp.weights()[l](static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) =
              row.at(j).number();
        }
      }
      const Node bias = layer.child("bias");
      bias.expect_array();
      if (bias.size() != static_cast<std::size_t>(sizes[l + 1]))
        bias.fail("must have " + std::to_string(sizes[l + 1]) + " entries");
      for (std::size_t i = 0; i < bias.size(); ++i)
        mlp.biases()[l](static_cast<Eigen::Index>(i)) = bias.at(i).number();
    }
    model.agents.emplace_back(lc, std::move(mlp),
                              static_cast<long>(net.child("updates").integer()));
  }
  if (root.has("input_range")) model.trained_inputs = read_input_range(root, model.state_dim());
  return model;
}

MaqlModel read_model_file(const std::string& path) {
  return parse_model(read_text_file(path, kMaxModelBytes), path);
}

}  // namespace tau4d
