#include "commands.hpp"

namespace tau4d::cli {

std::vector<Command> add_commands(CLI::App& app) {
  return {add_generate(app), add_validate(app), add_plan(app),   add_train(app),  add_evaluate(app),
          add_paper(app),    add_track(app),    add_verify(app), add_export(app), add_campaign(app),
          add_agent(app),    add_fleet(app),    add_report(app)};
}

}  // namespace tau4d::cli
