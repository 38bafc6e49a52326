/// \file main.cpp
/// The drape program: parses the command line and runs the chosen sub-command.

#include <exception>
#include <string>
#include <vector>

#include "command.h"

namespace {

using namespace drape_cli;

/// Every sub-command, in the order --help lists them.
constexpr AddCommand kCommands[] = {
    addRunCommand,
    addValidateCommand,
    addRenderCommand,
    addDemoCommand,
};

/// "unknown command 'frob' (expected run or validate)" when the first argument names no
/// sub-command; empty otherwise. CLI11 itself would only say that a sub-command is required.
std::string unknownCommandMessage(const CLI::App& program, int argc, char** argv) {
  if (argc < 2 || argv[1][0] == '-') return "";
  std::string names;
  const auto subcommands = program.get_subcommands([](const CLI::App*) { return true; });
  for (std::size_t i = 0; i < subcommands.size(); ++i) {
    if (subcommands[i]->get_name() == argv[1]) return "";
    names += (i == 0 ? "" : i + 1 == subcommands.size() ? " or " : ", ") + subcommands[i]->get_name();
  }
  return std::string("unknown command '") + argv[1] + "' (expected " + names + ")";
}

/// --help and --version are "errors" with status 0 that CLI11 prints itself; everything else is a
/// usage error, reported in the program's own format.
int reportParseError(const CLI::App& program, const CLI::ParseError& error, int argc, char** argv) {
  if (error.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) return program.exit(error);
  const std::string unknownCommand = unknownCommandMessage(program, argc, argv);
  printError(unknownCommand.empty() ? error.what() : unknownCommand);
  std::cerr << "Run 'drape --help' (or 'drape <command> --help') for usage.\n";
  return kExitBadInput;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App program{"drape: real-time cloth and projectile physics", "drape"};
  program.require_subcommand(1);
  std::vector<Command> commands;
  for (AddCommand add : kCommands) commands.push_back(add(program));
  try {
    program.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    return reportParseError(program, error, argc, argv);
  }
  try {
    for (const Command& command : commands) {
      if (command.parser->parsed()) return command.run();
    }
  } catch (const std::exception& error) {
    printError(std::string("unexpected failure: ") + error.what());
    return kExitRunFailed;
  }
  printError("no command given");
  return kExitBadInput;
}
