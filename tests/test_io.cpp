// Strict scenario reading: every rejection of docs/INTERFACES.md names the JSON path; broken,
// empty and absurdly deep documents are rejected, never crash; writing round-trips.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "property.hpp"
#include "tau4d/core/random.hpp"
#include "tau4d/io/config_io.hpp"
#include "tau4d/io/errors.hpp"
#include "tau4d/io/scenario_io.hpp"
#include "tau4d/problem/generator.hpp"

namespace tau4d {
namespace {

using Json = nlohmann::ordered_json;

Json good_scenario() {
  return Json::parse(scenario_to_json(*generate_case(GeneratorConfig{}, 9, 0)));
}

/// The JSON path named by the error for `doc`, or "<accepted>".
std::string rejected_at(const std::string& text) {
  try {
    (void)parse_scenario(text, "case.json");
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "case.json");
    EXPECT_NE(std::string(e.what()).find("case.json: "), std::string::npos);
    return e.path();
  }
  return "<accepted>";
}
std::string rejected_json(const Json& doc) { return rejected_at(doc.dump()); }

TEST(ScenarioIo, RoundTripsExactly) {
  const Scenario sc = *generate_case(GeneratorConfig{}, 4, 2);
  const std::string text = scenario_to_json(sc);
  const Scenario back = parse_scenario(text, "x.json");
  EXPECT_EQ(scenario_to_json(back), text);
  EXPECT_EQ(back.uavs[3].start.position, sc.uavs[3].start.position);
  EXPECT_EQ(back.obstacles[1].radius, sc.obstacles[1].radius);
}

TEST(ScenarioIo, OptionalFieldsHaveDefaults) {
  Json doc = good_scenario();
  doc.erase("name");
  doc.erase("obstacles");
  const Scenario sc = parse_scenario(doc.dump(), "dir/my-case.json");
  EXPECT_EQ(sc.name, "my-case");
  EXPECT_TRUE(sc.obstacles.empty());
  EXPECT_FALSE(sc.a_max.has_value());
  doc["a_max"] = 3.5;
  EXPECT_EQ(*parse_scenario(doc.dump(), "c.json").a_max, 3.5);
}

TEST(ScenarioIo, RejectsEachMalformedField) {
  const Json good = good_scenario();
  EXPECT_EQ(rejected_json(good), "<accepted>");
  auto with = [&](auto&& edit) {
    Json d = good;
    edit(d);
    return rejected_json(d);
  };
  // Missing and wrong-typed fields.
  EXPECT_EQ(with([](Json& d) { d.erase("v_max"); }), "v_max");
  EXPECT_EQ(with([](Json& d) { d.erase("format"); }), "format");
  EXPECT_EQ(with([](Json& d) { d["format"] = "tau4d.scenario/9"; }), "format");
  EXPECT_EQ(with([](Json& d) { d["r_safe"] = "1"; }), "r_safe");
  EXPECT_EQ(with([](Json& d) { d["uavs"][2]["waypoints"][0].erase("time"); }),
            "uavs[2].waypoints[0].time");
  EXPECT_EQ(with([](Json& d) {
              d["uavs"][1]["start"]["position"] = Json::array({1, 2});
            }),
            "uavs[1].start.position");
  EXPECT_EQ(with([](Json& d) { d["uavs"][1]["start"]["velocity"][1] = nullptr; }),
            "uavs[1].start.velocity[1]");
  EXPECT_EQ(with([](Json& d) { d["uavs"] = Json::object(); }), "uavs");
  EXPECT_EQ(with([](Json& d) { d["obstacles"][0]["center"] = 3; }), "obstacles[0].center");
  EXPECT_EQ(with([](Json& d) { d["uavs"][0]["id"] = 7; }), "uavs[0].id");
  // Unknown keys (a misspelt key must not be silently ignored).
  EXPECT_EQ(with([](Json& d) { d["v_maxx"] = 3; }), "v_maxx");
  EXPECT_EQ(with([](Json& d) { d["uavs"][4]["start"]["tmie"] = 0; }), "uavs[4].start.tmie");
  // Non-finite numbers (JSON has no NaN; an overflowing literal parses to infinity).
  EXPECT_EQ(
      rejected_at(good.dump().replace(good.dump().find("\"v_max\":6.0"), 11, "\"v_max\":1e999")),
      "v_max");
  // Ranges.
  EXPECT_EQ(with([](Json& d) { d["r_safe"] = 0; }), "r_safe");
  EXPECT_EQ(with([](Json& d) { d["r_comm"] = -3; }), "r_comm");
  EXPECT_EQ(with([](Json& d) { d["v_max"] = 0; }), "v_max");
  EXPECT_EQ(with([](Json& d) { d["obstacles"][2]["radius"] = 0; }), "obstacles[2].radius");
  EXPECT_EQ(with([](Json& d) { d["a_max"] = -1; }), "a_max");
  EXPECT_EQ(with([](Json& d) { d["v_min"] = 7.0; }), "v_min");      // ≥ v_max
  EXPECT_EQ(with([](Json& d) { d["r_avoid"] = 1.0; }), "r_avoid");  // ≤ r_safe
  // Times, ids, UAV count, positions.
  EXPECT_EQ(with([](Json& d) { d["uavs"][2]["waypoints"][0]["time"] = 0.0; }),
            "uavs[2].waypoints[0].time");
  EXPECT_EQ(
      with([](Json& d) { d["uavs"][0]["waypoints"].push_back(d["uavs"][0]["waypoints"][0]); }),
      "uavs[0].waypoints[1].time");
  EXPECT_EQ(with([](Json& d) { d["uavs"][3]["id"] = d["uavs"][1]["id"]; }), "uavs[3].id");
  EXPECT_EQ(with([](Json& d) { d["uavs"] = Json::array(); }), "uavs");
  EXPECT_EQ(with([](Json& d) { d["uavs"][0]["waypoints"] = Json::array(); }), "uavs[0].waypoints");
  EXPECT_EQ(with([](Json& d) { d["uavs"][1]["start"]["position"][2] = 26.0; }),
            "uavs[1].start.position");
  EXPECT_EQ(with([](Json& d) { d["uavs"][1]["waypoints"][0]["position"][0] = -0.5; }),
            "uavs[1].waypoints[0].position");
  EXPECT_EQ(with([](Json& d) { d["uavs"][2]["start"]["position"] = d["obstacles"][0]["center"]; }),
            "uavs[2].start.position");
  EXPECT_EQ(with([](Json& d) { d["space"]["max"][1] = -1.0; }), "space.max[1]");
}

TEST(ScenarioIo, RejectsBrokenEmptyAndDeepDocuments) {
  EXPECT_EQ(rejected_at(""), "");
  EXPECT_EQ(rejected_at("   \n"), "");
  EXPECT_EQ(rejected_at("{\"format\": "), "format");  // truncated inside the value of format
  EXPECT_EQ(rejected_at("[1, 2, 3]"), "");
  EXPECT_EQ(rejected_at("null"), "");
  EXPECT_EQ(rejected_at(std::string(100000, '[') + std::string(100000, ']')), "");
  EXPECT_EQ(rejected_at(std::string(5000, '{')), "");
  try {
    (void)parse_scenario("", "e.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("empty"), std::string::npos);
  }
}

TEST(ScenarioIo, RandomMutationsNeverCrash) {
  const std::string good = good_scenario().dump();
  Rng rng(mix_seed(test::seed(), 21));
  const long n = std::max(200L, test::cases() / 100);
  for (long i = 0; i < n; ++i) {
    const std::string text = test::mutated_json(good, rng, 4);
    try {
      const Scenario sc = parse_scenario(text, "m.json");
      EXPECT_TRUE(validate(sc).empty());
    } catch (const InputError&) {
      // rejected cleanly
    }
  }
}

TEST(ConfigIo, AppliesAndRejects) {
  RunConfig run;
  apply_config_text(R"({"decision_interval": 2, "apf": {"zeta": 0.5}, "repulsion": "feature",
                        "maql": {"wires": 7, "hidden": [32], "shared_network": true}})",
                    "c.json", run);
  EXPECT_EQ(run.simulation.decision_interval, 2.0);
  EXPECT_EQ(run.simulation.apf.zeta, 0.5);
  EXPECT_EQ(run.simulation.repulsion, RepulsionMode::kFeatureOnly);
  EXPECT_EQ(run.maql.learner.wires, 7);
  EXPECT_EQ(run.maql.learner.hidden, std::vector<int>{32});
  EXPECT_TRUE(run.maql.shared_network);
  auto path_of = [](const char* text) {
    RunConfig c;
    try {
      apply_config_text(text, "c.json", c);
    } catch (const InputError& e) {
      return e.path();
    }
    return std::string("<accepted>");
  };
  EXPECT_EQ(path_of(R"({"sample_dt": 0})"), "sample_dt");
  EXPECT_EQ(path_of(R"({"cost": {"w_lenght": 1}})"), "cost.w_lenght");
  EXPECT_EQ(path_of(R"({"repulsion": "sideways"})"), "repulsion");
  EXPECT_EQ(path_of(R"({"integration_substeps": 0.5})"), "integration_substeps");
  EXPECT_EQ(path_of(R"({"maql": {"wires": 1}})"), "maql.wires");
  // The networks' size is bounded before training allocates them (4e6 weights and biases in all):
  // 50 networks of 68,054 parameters fit, twice as many (the swarm's second set) do not.
  EXPECT_EQ(path_of(R"({"maql": {"hidden": [1000], "networks": 50}})"), "<accepted>");
  EXPECT_EQ(path_of(R"({"maql": {"hidden": [1000], "networks": 50, "small_group": 5}})"), "maql");
  EXPECT_EQ(path_of(R"({"maql": {"hidden": [4096, 4096], "networks": 1000}})"), "maql");
  EXPECT_EQ(path_of(R"({"maql": {"discount": 1.5}})"), "maql.discount");
  EXPECT_EQ(path_of(R"({"maql": {"hidden": [0]}})"), "maql.hidden[0]");
}

}  // namespace
}  // namespace tau4d
