#pragma once
/// \file program.h
/// The drape program's command line: every sub-command's parser, and parsing argv into the command
/// to run or the status to exit with. main.cpp runs what this chooses; fuzz/cli_arguments_fuzz.cpp
/// parses any argument list with it in-process.

#include <CLI/CLI.hpp>
#include <vector>

#include "command.h"

namespace drape_cli {

/// The program's parser with every sub-command added (in the order --help lists them).
class Program {
 public:
  Program();
  Program(const Program&) = delete;
  Program& operator=(const Program&) = delete;

  /// What parsing a command line gave: the command to run, or (command null) the status to exit
  /// with, after printing the help, the version or a usage error naming the argument.
  struct Parsed {
    const Command* command = nullptr;
    int status = kExitOk;
  };

  /// Parses argv (argv[0] the program's name). May be called once per Program.
  Parsed parse(int argc, char** argv);

 private:
  int reportParseError(const CLI::ParseError& error, int argc, char** argv) const;

  CLI::App app_{"drape: real-time cloth and projectile physics", "drape"};
  std::vector<Command> commands_;
};

}  // namespace drape_cli
