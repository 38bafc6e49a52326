// libFuzzer target: any bytes as the drape program's command line, the arguments separated by NUL
// bytes (at most 64 of them). Parsing must choose one sub-command (status 0) or give status 0 (help,
// version) or 2 (a usage error) after a message; never crash, hang, leak or reach undefined
// behaviour. Nothing is run: the chosen command's options are only parsed and checked.

#include <cstddef>
#include <cstdint>
#include <iostream>
#include <string>
#include <vector>

#include "program.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  constexpr std::size_t kMostArguments = 64;
  std::vector<std::string> arguments{"drape"};
  std::string current;
  for (std::size_t k = 0; k < size && arguments.size() < kMostArguments; ++k) {
    if (data[k] == 0) {
      arguments.push_back(current);
      current.clear();
    } else {
      current += static_cast<char>(data[k]);
    }
  }
  if (!current.empty() && arguments.size() < kMostArguments) arguments.push_back(current);
  std::vector<char*> argv;
  for (std::string& argument : arguments) argv.push_back(argument.data());
  argv.push_back(nullptr);

  // The help and the messages are printed as the program would, into nothing: a stream without a
  // buffer drops what it is given.
  std::streambuf* const out = std::cout.rdbuf(nullptr);
  std::streambuf* const err = std::cerr.rdbuf(nullptr);
  drape_cli::Program program;
  const drape_cli::Program::Parsed parsed = program.parse(static_cast<int>(arguments.size()), argv.data());
  std::cout.rdbuf(out);
  std::cerr.rdbuf(err);
  std::cout.clear();
  std::cerr.clear();
  if (parsed.status != drape_cli::kExitOk && parsed.status != drape_cli::kExitBadInput) __builtin_trap();
  return 0;
}
