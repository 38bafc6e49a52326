/// \file main.cpp
/// The drape program: parses the command line (program.h) and runs the chosen sub-command.

#include <exception>
#include <string>

#include "program.h"

int main(int argc, char** argv) {
  using namespace drape_cli;
  Program program;
  const Program::Parsed parsed = program.parse(argc, argv);
  if (parsed.command == nullptr) return parsed.status;
  try {
    return parsed.command->run();
  } catch (const std::exception& error) {
    printError(std::string("unexpected failure: ") + error.what());
    return kExitRunFailed;
  }
}
