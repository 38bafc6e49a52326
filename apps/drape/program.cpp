/// \file program.cpp
/// Parsing the command line into one sub-command.

#include "program.h"

#include <string>

namespace drape_cli {
namespace {

/// Every sub-command, in the order --help lists them.
constexpr AddCommand kCommands[] = {
    addRunCommand, addValidateCommand, addRenderCommand, addExportCommand, addDemoCommand,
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

}  // namespace

Program::Program() {
  app_.require_subcommand(1);
  for (AddCommand add : kCommands) commands_.push_back(add(app_));
}

Program::Parsed Program::parse(int argc, char** argv) {
  try {
    app_.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    return {nullptr, reportParseError(error, argc, argv)};
  }
  for (const Command& command : commands_) {
    if (command.parser->parsed()) return {&command, kExitOk};
  }
  printError("no command given");
  return {nullptr, kExitBadInput};
}

/// --help and --version are "errors" with status 0 that CLI11 prints itself; everything else is a
/// usage error, reported in the program's own format.
int Program::reportParseError(const CLI::ParseError& error, int argc, char** argv) const {
  if (error.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) return app_.exit(error);
  const std::string unknownCommand = unknownCommandMessage(app_, argc, argv);
  printError(unknownCommand.empty() ? error.what() : unknownCommand);
  std::cerr << "Run 'drape --help' (or 'drape <command> --help') for usage.\n";
  return kExitBadInput;
}

}  // namespace drape_cli
