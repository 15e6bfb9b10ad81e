// tau4d: multi-UAV 4D trajectory generation (Zhao, Fang & Yang, tau-MAQL) from the command line.
// Exit codes: 0 success, 1 internal error, 2 bad input or usage, 3 valid input but infeasible.
// Each command lives in commands/ with its options and its action; this file dispatches.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <new>

#include "commands/commands.hpp"
#include "tau4d/core/version.hpp"
#include "tau4d/io/errors.hpp"
#include "tau4d/io/files.hpp"

namespace {

int run(int argc, char** argv) {
  CLI::App app{"tau4d: multi-UAV 4D trajectory generation with I-tau-G guidance and tau-MAQL"};
  app.set_version_flag("--version", std::string(tau4d::version()));
  app.require_subcommand(1);
  const std::vector<tau4d::cli::Command> commands = tau4d::cli::add_commands(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  for (const tau4d::cli::Command& c : commands) {
    if (c.app->parsed()) return c.run();
  }
  return 2;
}

/// The exit code of an error, with its message on stderr.
int report(const char* kind, const char* what, int code) {
  std::fprintf(stderr, "%s: %s\n", kind, what);
  return code;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace tau4d;
  install_temporary_cleanup();
  try {
    return run(argc, argv);
  } catch (const std::bad_alloc&) {
    return report("error", "out of memory (nothing was written)", 1);
  } catch (const NonFiniteError& e) {
    return report("internal error", e.what(), 1);
  } catch (const InputError& e) {
    return report("error", e.what(), 2);
  } catch (const cli::UsageError& e) {
    return report("error", e.what(), 2);
  } catch (const OutputError& e) {
    return report("error", e.what(), 2);
  } catch (const cli::InfeasibleError& e) {
    return report("error", e.what(), 3);
  } catch (const std::exception& e) {
    return report("internal error", e.what(), 1);
  } catch (...) {
    return report("internal error", "unknown exception", 1);
  }
}
