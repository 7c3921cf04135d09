// A command-line subcommand: its CLI11 parser and what running it does.
#pragma once

#include <functional>

#include <CLI/CLI.hpp>

namespace gc {

struct Command {
  CLI::App* parser = nullptr;
  std::function<int()> run;  ///< returns the exit status; throws gc::Error for bad input
};

Command addCoordsCommand(CLI::App& app);
Command addDeformCommand(CLI::App& app);
Command addBenchCommand(CLI::App& app);
Command addExampleCommand(CLI::App& app);
Command addRenderCommand(CLI::App& app);
/// `cage`: a cage generated around a model (--picture: a 2D cage round a picture's shape).
Command addCageCommand(CLI::App& app);
/// The editor: options and positional files on the top-level command itself.
Command addEditorOptions(CLI::App& app);

}  // namespace gc
