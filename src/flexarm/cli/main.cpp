// The `flexarm` command: parses the command line with CLI11 and dispatches to the subcommands.

#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>

#include "flexarm/cli/commands.hpp"
#include "flexarm/common/error.hpp"
#include "flexarm/common/version.hpp"

// Every exception is caught below; only the streams writing the message could still throw.
int main(int argc, char** argv) {  // NOLINT(bugprone-exception-escape)
  CLI::App app{"flexarm: simulation and control of planar serial arms with flexible links"};
  try {
    app.set_version_flag("--version", std::string("flexarm ") + flexarm::kVersion);
    app.require_subcommand(1);
    flexarm::cli::registerRunCommand(app);
    flexarm::cli::registerModesCommand(app);
    flexarm::cli::registerShaperCommand(app);
    flexarm::cli::registerReproduceCommand(app);
    flexarm::cli::registerSweepCommand(app);
    flexarm::cli::registerOutputsCommand(app);
    flexarm::cli::registerFitCommand(app);
    flexarm::cli::registerOptimizeCommand(app);
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "flexarm: " << e.what() << " (see flexarm --help)\n";
    return 2;
  } catch (const flexarm::UsageError& e) {
    std::cerr << "flexarm: " << e.what() << "\n";
    return 2;
  } catch (const flexarm::InputError& e) {
    std::cerr << "flexarm: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "flexarm: internal error: " << e.what() << "\n";
    return 1;
  } catch (...) {
    std::cerr << "flexarm: internal error\n";
    return 1;
  }
  return 0;
}
