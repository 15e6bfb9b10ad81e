// tau4d validate: scenario files checked as plan reads them.
#include <cstdio>

#include "commands.hpp"
#include "tau4d/io/scenario_io.hpp"

namespace tau4d::cli {

namespace {

struct ValidateArgs {
  std::vector<std::string> files;
};

void bind(CLI::App* c, ValidateArgs& a) {
  c->add_option("files", a.files, "scenario files")->required();
  c->footer("Example: tau4d validate cases/case-000.json");
}

int validate_files(const ValidateArgs& a) {
  for (const std::string& f : a.files) {
    (void)read_scenario_file(f);
    std::printf("ok %s\n", f.c_str());
  }
  return 0;
}

}  // namespace

Command add_validate(CLI::App& app) {
  return make_command<ValidateArgs>(app.add_subcommand("validate", "check scenario files"), bind,
                                    validate_files);
}

}  // namespace tau4d::cli
