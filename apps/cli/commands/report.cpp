// tau4d report: a self-contained HTML page from plan, track, train-log and evaluation files.
#include <cstdio>
#include <filesystem>

#include "commands.hpp"
#include "tau4d/io/files.hpp"
#include "tau4d/results/report_io.hpp"

namespace tau4d::cli {

namespace {

struct ReportArgs {
  std::string out;
  std::vector<std::string> inputs;
};

void bind(CLI::App* c, ReportArgs& a) {
  c->add_option("--out", a.out, "HTML file to write")->required();
  c->add_option("inputs", a.inputs, "plan, track, train-log and evaluation files, any mix")
      ->required();
  c->footer(
      "Example: tau4d report --out report.html plan.json track.json model.json.log.json eval.json");
}

}  // namespace

void write_report(const std::string& out, const std::vector<std::string>& input_paths, bool quiet) {
  std::vector<ReportInput> inputs;
  for (const std::string& p : input_paths) inputs.push_back({p, read_text_file(p)});
  const std::string bundle_path = report_bundle_path();
  std::error_code ec;
  if (!std::filesystem::exists(bundle_path, ec)) {
    throw UsageError("the report's web bundle " + bundle_path +
                     " is not built (run: cd report/web && npm ci && npm run build, or set "
                     "TAU4D_REPORT_BUNDLE)");
  }
  const std::string bundle = read_text_file(bundle_path);
  write_file_atomic(out, report_html(inputs, bundle));
  if (!quiet) std::fprintf(stderr, "wrote %s (%zu input(s))\n", out.c_str(), inputs.size());
}

Command add_report(CLI::App& app) {
  return make_command<ReportArgs>(
      app.add_subcommand(
          "report", "a self-contained HTML page from plan, track, train-log and evaluation files"),
      bind, [](const ReportArgs& a) {
        write_report(a.out, a.inputs, false);
        return 0;
      });
}

}  // namespace tau4d::cli
