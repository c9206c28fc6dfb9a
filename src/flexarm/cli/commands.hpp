#pragma once
// Each subcommand of `flexarm` registers itself on the application here. A subcommand's callback
// throws flexarm::InputError for bad input (exit 1) and flexarm::UsageError for a usage error
// (exit 2); main() turns those into one line on stderr.

namespace CLI {
class App;
}

namespace flexarm::cli {

void registerRunCommand(CLI::App& app);
void registerModesCommand(CLI::App& app);
void registerShaperCommand(CLI::App& app);
void registerReproduceCommand(CLI::App& app);
void registerSweepCommand(CLI::App& app);
void registerOutputsCommand(CLI::App& app);
void registerFitCommand(CLI::App& app);
void registerOptimizeCommand(CLI::App& app);

}  // namespace flexarm::cli
