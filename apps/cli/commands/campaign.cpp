// tau4d campaign: many generated cases planned by each planner and verified from the written
// plan, across the ranks of mpirun, resumable from its results file.
#include "tau4d/experiments/campaign.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <set>
#include <tuple>

#include "../progress.hpp"
#include "../ranks.hpp"
#include "commands.hpp"
#include "tau4d/io/files.hpp"
#include "tau4d/io/model_io.hpp"
#include "tau4d/io/plan_io.hpp"
#include "tau4d/results/campaign_io.hpp"

namespace tau4d::cli {

namespace {

struct CampaignArgs {
  std::string preset = "mixed", planners{kItaugPlanner}, model, decisions, out, shard = "0/1";
  int count = 100, threads = 0;
  std::uint64_t seed = 1;
  bool repair = false, quiet = false;
};

void bind(CLI::App* c, CampaignArgs& a) {
  c->add_option("--preset", a.preset, "paper, dense, crossing or mixed")->capture_default_str();
  c->add_option("--count", a.count, "cases")->capture_default_str();
  c->add_option("--seed", a.seed, "base seed of the cases")->capture_default_str();
  c->add_option("--planners", a.planners, "comma-separated: " + planner_name_list())
      ->capture_default_str();
  c->add_option("--model", a.model, "trained tau-MAQL model (for maql)");
  c->add_option("--decisions", a.decisions,
                "maql: one-shot or event (as plan --decisions); default: the model's");
  c->add_flag("--repair", a.repair, "plan with the repair layer");
  c->add_option("--threads", a.threads,
                "worker threads (0: all cores); results do not depend on it");
  c->add_option("--shard", a.shard, "I/N: run the I-th of N slices of the cases")
      ->capture_default_str();
  c->add_option("--out", a.out, "results file (JSON Lines); finished pairs in it are skipped")
      ->required();
  c->add_flag("--quiet", a.quiet, "no progress output");
  c->footer(
      "Example: tau4d campaign --preset mixed --count 200 --planners itaug,drho --repair --out "
      "results.jsonl\n"
      "         mpirun -np 2 tau4d campaign --preset dense --count 100 --out results.jsonl");
}

/// "I/N" of --shard.
std::pair<int, int> parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  try {
    if (slash == std::string::npos) throw std::invalid_argument(text);
    std::size_t a = 0, b = 0;
    const int i = std::stoi(text.substr(0, slash), &a), n = std::stoi(text.substr(slash + 1), &b);
    if (a != slash || b != text.size() - slash - 1 || n < 1 || i < 0 || i >= n)
      throw std::invalid_argument(text);
    return {i, n};
  } catch (const std::exception&) {
    throw UsageError("--shard: expected I/N with 0 <= I < N, not '" + text + "'");
  }
}

/// The campaign's options from its arguments, validated (UsageError naming the option).
CampaignOptions campaign_options(const CampaignArgs& a) {
  if (const std::string problem = campaign_preset_problem(a.preset); !problem.empty())
    throw UsageError("--preset: " + problem);
  if (a.count < 0 || a.count > 1000000) throw UsageError("--count: must be in [0, 1000000]");
  CampaignOptions o;
  o.preset = a.preset;
  o.count = a.count;
  o.seed = a.seed;
  o.planners = split_list(a.planners);
  o.repair = a.repair;
  o.threads = a.threads;
  std::tie(o.shard_index, o.shard_count) = parse_shard(a.shard);
  if (o.planners.empty()) throw UsageError("--planners: name at least one planner");
  for (const std::string& p : o.planners) {
    if (!is_planner_name(p))
      throw UsageError("--planners: unknown planner '" + p + "' (" + planner_name_list() + ")");
    if (needs_model(p) && a.model.empty() && default_model_path().empty())
      throw UsageError("--model: the " + p + " planner needs a trained model");
  }
  const bool flies_maql = std::any_of(o.planners.begin(), o.planners.end(),
                                      [](const std::string& p) { return needs_model(p); });
  if (!a.decisions.empty() && (!flies_maql || (a.model.empty() && default_model_path().empty())))
    throw UsageError("--decisions: only the " + std::string(kMaqlPlanner) +
                     " planner has modes (with --model or the built-in model)");
  if (!a.decisions.empty() && !decisions_from_string(a.decisions))
    throw UsageError("--decisions: must be one-shot or event, not '" + a.decisions + "'");
  return o;
}

/// The records already in the results file; rank 0 rewrites it without a torn line.
std::vector<CampaignRecord> resumed_records(const std::string& path,
                                            const CampaignIdentity& identity, bool rewrite) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return {};
  CampaignResults read = parse_campaign_results(path, read_text_file(path), identity);
  if (read.torn && rewrite) write_file_atomic(path, read.kept);
  return std::move(read.records);
}

/// The lines the ranks ran in round `first`, in task order (rank r ran every size-th task).
std::string in_task_order(const std::vector<std::string>& gathered, std::size_t first) {
  std::vector<std::pair<std::size_t, std::string>> ordered;
  for (std::size_t r = 0; r < gathered.size(); ++r) {
    std::size_t pos = 0, k = 0;
    while (pos < gathered[r].size()) {
      const std::size_t end = gathered[r].find('\n', pos);
      ordered.emplace_back(first + r + k * gathered.size(), gathered[r].substr(pos, end - pos + 1));
      pos = end + 1;
      ++k;
    }
  }
  std::sort(ordered.begin(), ordered.end());
  std::string block;
  for (const auto& [index, line] : ordered) block += line;
  return block;
}

/// The campaign's pairs not yet in `records`, run round by round over the ranks and appended to
/// the results file by rank 0. Returns how many were added.
std::size_t run_rounds(const CampaignArgs& a, const CampaignOptions& o, Ranks& ranks,
                       std::vector<CampaignRecord>& records,
                       const std::vector<std::pair<int, std::string>>& tasks) {
  const IndependentCheck check = [](const Scenario& sc, const std::string& planner,
                                    const SimulationConfig& sim, const PlanOutcome& outcome) {
    return check_written_plan(sc, planner, sim, outcome.result, outcome.verdict);
  };
  Progress progress("campaign", a.quiet || ranks.rank() != 0);
  const std::size_t size = static_cast<std::size_t>(ranks.size());
  const std::size_t per_round = static_cast<std::size_t>(o.chunk) * size;
  std::size_t finished = 0;
  for (std::size_t first = 0; first < tasks.size(); first += per_round) {
    std::vector<std::pair<int, std::string>> mine;
    for (std::size_t t = first + static_cast<std::size_t>(ranks.rank());
         t < std::min(tasks.size(), first + per_round); t += size)
      mine.push_back(tasks[t]);
    std::string lines;
    run_campaign(o, mine, check, [&](const std::vector<CampaignRecord>& chunk) {
      for (const CampaignRecord& r : chunk) lines += campaign_record_to_json(r);
    });
    const std::vector<std::string> gathered = ranks.gather(lines);
    if (ranks.rank() != 0) continue;
    const std::string block = in_task_order(gathered, first);
    append_to_file(a.out, block);
    for (std::size_t pos = 0; pos < block.size();) {
      const std::size_t end = block.find('\n', pos);
      records.push_back(*parse_campaign_line(block.substr(pos, end - pos)));
      pos = end + 1;
      ++finished;
    }
    progress.update(static_cast<int>(finished), static_cast<int>(tasks.size()));
  }
  return finished;
}

int campaign(const CampaignArgs& a) {
  Ranks ranks;
  CampaignOptions o = campaign_options(a);
  MaqlModel model;
  CampaignIdentity identity{a.preset, a.seed,      a.count,  o.planners,
                            "",       a.decisions, a.repair, a.shard};
  const bool flies_maql = std::any_of(o.planners.begin(), o.planners.end(),
                                      [](const std::string& p) { return needs_model(p); });
  const std::string model_path = !a.model.empty() ? a.model
                                 : flies_maql     ? default_model_path()
                                                  : std::string();
  if (!model_path.empty()) {
    model = read_model_file(model_path);
    identity.model_sha256 = sha256_hex(model_to_json(model));
    if (a.model.empty()) {  // the built-in default flies with event decisions, as in plan
      model.config.decisions = MaqlDecisions::kEvent;
      if (!a.quiet && ranks.rank() == 0)
        std::fprintf(stderr, "maql: the built-in default model (%s), %s decisions\n",
                     model_path.c_str(), a.decisions.empty() ? "event" : a.decisions.c_str());
    }
    if (!a.decisions.empty()) model.config.decisions = *decisions_from_string(a.decisions);
    o.model = &model;
  }
  // Taken once the arguments hold, released (the file removed) on every exit.
  const FileLock lock = ranks.rank() == 0 ? FileLock(a.out + ".lock") : FileLock();
  if (ranks.rank() == 0 && !lock.held()) {
    throw UsageError("--out: another campaign is writing " + a.out + " (" + a.out +
                     ".lock is taken)");
  }
  std::vector<CampaignRecord> records = resumed_records(a.out, identity, ranks.rank() == 0);
  std::error_code ec;
  const bool has_content =
      std::filesystem::exists(a.out, ec) && std::filesystem::file_size(a.out, ec) > 0;
  if (ranks.rank() == 0 && records.empty() && !has_content)
    write_file_atomic(a.out, campaign_identity_to_json(identity));
  std::set<std::pair<int, std::string>> done;
  for (const CampaignRecord& r : records) done.insert({r.case_index, r.planner});
  const std::size_t added = run_rounds(a, o, ranks, records, campaign_tasks(o, done));
  if (ranks.rank() != 0) return 0;
  std::sort(records.begin(), records.end(), [&](const CampaignRecord& x, const CampaignRecord& y) {
    return std::pair(x.case_index, x.planner) < std::pair(y.case_index, y.planner);
  });
  std::printf("%s", campaign_table(records).c_str());
  if (!a.quiet) {
    std::fprintf(stderr, "%s: %zu record(s), %zu new (%zu already there)\n", a.out.c_str(),
                 records.size(), added, done.size());
  }
  return 0;
}

}  // namespace

Command add_campaign(CLI::App& app) {
  return make_command<CampaignArgs>(
      app.add_subcommand(
          "campaign", "plan many generated cases with each planner, verify every plan, tabulate"),
      bind, campaign);
}

}  // namespace tau4d::cli
