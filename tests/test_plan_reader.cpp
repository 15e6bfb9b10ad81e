// Plan files are read in pieces (the header and trailer as one small document, each UAV as its
// own, from a window of the file) and read exactly as the strict reader reads the whole document:
// the same numbers, and the same verdict and field for every broken file.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <thread>

#include "object_stream.hpp"
#include "property.hpp"
#include "tau4d/core/random.hpp"
#include "tau4d/io/errors.hpp"
#include "tau4d/io/files.hpp"
#include "tau4d/io/plan_io.hpp"
#include "tau4d/planners/plan_request.hpp"
#include "tau4d/problem/generator.hpp"

namespace tau4d {
namespace {

using Json = nlohmann::ordered_json;

/// A planned paper case at a coarse step (a small file), with an assignment and a repair-free
/// header, as `plan` writes it.
const std::string& plan_text() {
  static const std::string text = [] {
    PlanRequest r;
    r.scenario = *generate_case(GeneratorConfig{}, 3, 1);
    r.options.sample_dt = 0.5;
    return plan_to_json(r.plan());
  }();
  return text;
}

/// A byte-order mark sends a text past the piecewise reading to the strict reader (nlohmann),
/// which skips the mark: the reference.
std::string strictly(const std::string& text) { return "\xEF\xBB\xBF" + text; }

struct Reading {
  bool ok = false;
  std::string path;     ///< the field the error names
  bool syntax = false;  ///< an "invalid JSON" error
  PlanData plan;
};

Reading read(const std::string& text) {
  Reading r;
  try {
    r.plan = parse_plan(text, "p.json");
    r.ok = true;
  } catch (const InputError& e) {
    r.path = e.path();
    r.syntax = std::string(e.what()).find("invalid JSON") != std::string::npos;
  }
  return r;
}

bool same_state(const KinematicState& a, const KinematicState& b) {
  return a.time == b.time && a.position == b.position && a.velocity == b.velocity &&
         a.acceleration == b.acceleration;
}

bool same_waypoint(const Waypoint& a, const Waypoint& b) {
  return a.time == b.time && a.position == b.position && a.velocity == b.velocity;
}

bool same_uav(const PlannedUav& a, const PlannedUav& b) {
  return a.id == b.id && a.has_acceleration == b.has_acceleration &&
         std::equal(a.samples.begin(), a.samples.end(), b.samples.begin(), b.samples.end(),
                    same_state) &&
         std::equal(a.waypoints.begin(), a.waypoints.end(), b.waypoints.begin(), b.waypoints.end(),
                    same_waypoint) &&
         a.start.has_value() == b.start.has_value() && (!a.start || same_state(*a.start, *b.start));
}

bool same_box(const std::optional<Box>& a, const std::optional<Box>& b) {
  return a.has_value() == b.has_value() && (!a || (a->min == b->min && a->max == b->max));
}

bool same_plan(const PlanData& a, const PlanData& b) {
  const EmbeddedLimits &la = a.limits, &lb = b.limits;
  return a.scenario == b.scenario && a.planner == b.planner && a.sample_dt == b.sample_dt &&
         a.assignment == b.assignment && la.r_safe == lb.r_safe && la.v_max == lb.v_max &&
         la.a_max == lb.a_max && la.v_min == lb.v_min && la.j_max == lb.j_max &&
         same_box(la.space, lb.space) &&
         std::equal(a.obstacles.begin(), a.obstacles.end(), b.obstacles.begin(), b.obstacles.end(),
                    [](const Sphere& x, const Sphere& y) {
                      return x.center == y.center && x.radius == y.radius;
                    }) &&
         std::equal(a.uavs.begin(), a.uavs.end(), b.uavs.begin(), b.uavs.end(), same_uav);
}

void expect_same_reading(const std::string& text, const std::string& what) {
  const Reading pieces = read(text), whole = read(strictly(text));
  ASSERT_EQ(pieces.ok, whole.ok) << what << ": " << (pieces.ok ? whole.path : pieces.path);
  if (pieces.ok) {
    EXPECT_TRUE(same_plan(pieces.plan, whole.plan)) << what;
  } else {
    EXPECT_EQ(pieces.path, whole.path) << what;
    EXPECT_EQ(pieces.syntax, whole.syntax) << what;
  }
}

TEST(PlanReader, ReadsEveryNumberAsWrittenAndAsTheStrictReaderDoes) {
  const Reading r = read(plan_text());
  ASSERT_TRUE(r.ok) << r.path;
  ASSERT_EQ(r.plan.uavs.size(), 5u);
  const Json doc = Json::parse(plan_text());
  for (std::size_t i = 0; i < r.plan.uavs.size(); ++i) {
    const PlannedUav& u = r.plan.uavs[i];
    const Json& ju = doc["uavs"][i];
    ASSERT_EQ(u.samples.size(), ju["t"].size());
    for (std::size_t k = 0; k < u.samples.size(); ++k) {
      EXPECT_EQ(u.samples[k].time, ju["t"][k].get<double>());
      for (int a = 0; a < 3; ++a) {
        EXPECT_EQ(u.samples[k].position[a], ju["position"][k][a].get<double>());
        EXPECT_EQ(u.samples[k].acceleration[a], ju["acceleration"][k][a].get<double>());
      }
    }
    EXPECT_EQ(u.waypoints.size(), ju["waypoints"].size());
  }
  expect_same_reading(plan_text(), "the plan as written");
}

/// The text with `from` (which must occur) replaced by `to` at its n-th occurrence.
std::string edited(std::string text, const std::string& from, const std::string& to, int n = 1) {
  std::size_t at = std::string::npos;
  for (int i = 0; i < n; ++i) at = text.find(from, at == std::string::npos ? 0 : at + 1);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

TEST(PlanReader, NamesTheFieldOfEveryHandBrokenFileAsTheStrictReaderDoes) {
  const std::string& good = plan_text();
  Json doc = Json::parse(good);
  struct Case {
    std::string what, text, path;
    bool ok;
  };
  std::vector<Case> cases;
  Json wrong_length = doc;
  wrong_length["uavs"][1]["velocity"].erase(0);
  cases.push_back({"short velocity", wrong_length.dump(), "uavs[1].velocity", false});
  Json wrong_type = doc;
  wrong_type["uavs"][2]["position"][3][1] = "x";
  cases.push_back({"a string position", wrong_type.dump(), "uavs[2].position[3][1]", false});
  Json both = wrong_type;
  both["format"] = "tau4d.plan/0";  // the format is judged before any UAV
  cases.push_back({"format and a UAV", both.dump(), "format", false});
  cases.push_back({"a key twice in a decision",
                   edited(good, "\"group_size\":", "\"time\":0,\"group_size\":", 2),
                   "uavs[0].decisions[1].time", false});
  cases.push_back(
      {"an escaped top-level key", edited(good, "\"uavs\":", "\"u\\u0061vs\":"), "", true});
  cases.push_back({"an integer beyond 64 bits",
                   edited(good, "\"t\":[0", "\"t\":[123456789012345678901234"), "", true});
  cases.push_back(
      {"a number that overflows", edited(good, "\"t\":[0", "\"t\":[1e400"), "uavs[0].t", false});
  cases.push_back(
      {"a NUL in a UAV", edited(good, "\"t\":[0", std::string("\"t\":[0\0", 7), 3), "", false});
  cases.push_back({"nesting too deep in a UAV",
                   edited(good, "\"decisions\":[",
                          "\"decisions\":[" + std::string(62, '[') + std::string(62, ']') + ","),
                   "", false});
  cases.push_back(
      {"no comma between UAVs", edited(good, "},\n{\"id\":", "}\n{\"id\":"), "", false});
  cases.push_back({"trailing bytes", good + "x", "", false});
  for (const Case& c : cases) {
    SCOPED_TRACE(c.what);
    const Reading r = read(c.text);
    EXPECT_EQ(r.ok, c.ok) << r.path;
    if (!c.ok && !c.path.empty()) EXPECT_EQ(r.path.rfind(c.path, 0), 0u) << r.path;
    expect_same_reading(c.text, c.what);
  }
}

TEST(PlanReader, RandomMutationsReadInPiecesAsTheStrictReaderReadsThem) {
  const std::string& good = plan_text();
  Rng rng(mix_seed(test::seed(), 33));
  const long n = std::max(200L, test::cases() / 200);
  for (long i = 0; i < n; ++i) {
    const std::string text = test::mutated_json(good, rng, 3);
    expect_same_reading(text, "mutant " + std::to_string(i));
    if (::testing::Test::HasFailure()) break;
  }
}

/// The pieces of a text streamed through chunks of random sizes (from 1 byte), and the rest.
struct Pieces {
  bool ok = false;
  std::vector<std::string> elements;
  std::string rest;
};

Pieces stream(const std::string& text, Rng* chunks) {
  Pieces p;
  std::size_t given = 0;
  const io::MoreText more = [&](std::string& out) {
    if (given >= text.size()) return false;
    const std::size_t n = std::min(text.size() - given, 1 + uniform_index(*chunks, 300));
    out.append(text, given, n);
    given += n;
    return true;
  };
  const auto on_element = [&](std::string_view element, std::size_t index, std::size_t) {
    EXPECT_EQ(index, p.elements.size());
    p.elements.emplace_back(element);
  };
  p.ok = io::stream_object(chunks != nullptr ? std::string_view() : std::string_view(text), more,
                           "uavs", on_element, p.rest);
  return p;
}

TEST(PlanReader, AWindowOfAnySizeHandsOverTheDocumentsOwnPieces) {
  Rng rng(mix_seed(test::seed(), 34));
  const Pieces whole = stream(plan_text(), nullptr);
  ASSERT_TRUE(whole.ok);
  Json rebuilt = Json::parse(whole.rest);
  ASSERT_TRUE(rebuilt["uavs"].empty());
  for (const std::string& e : whole.elements) rebuilt["uavs"].push_back(Json::parse(e));
  EXPECT_EQ(rebuilt, Json::parse(plan_text()));
  for (int trial = 0; trial < 20; ++trial) {
    const Pieces windowed = stream(plan_text(), &rng);
    ASSERT_TRUE(windowed.ok);
    EXPECT_EQ(windowed.elements, whole.elements);
    EXPECT_EQ(windowed.rest, whole.rest);
  }
}

TEST(PlanReader, AFileAndAPipeReadAsTheText) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("tau4d-plan-reader-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string file = (dir / "p.json").string(), fifo = (dir / "fifo").string();
  write_file_atomic(file, plan_text());
  const PlanData expected = parse_plan(plan_text(), "p.json");
  EXPECT_TRUE(same_plan(read_plan_file(file), expected));
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::thread writer([&] {
    std::FILE* f = std::fopen(fifo.c_str(), "w");
    if (f != nullptr) {
      std::fwrite(plan_text().data(), 1, plan_text().size(), f);
      std::fclose(f);
    }
  });
  const PlanData piped = read_plan_file(fifo);
  writer.join();
  EXPECT_TRUE(same_plan(piped, expected));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace tau4d
