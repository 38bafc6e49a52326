#pragma once
// Running the drape program from a test as a user runs it, capturing its exit status and both streams.

#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "temporary_directory.h"

namespace drape::test {

/// What one run of a program did.
struct ProgramRun {
  int status = -1;    ///< exit status; -1 if it did not exit normally
  std::string out;    ///< standard output
  std::string error;  ///< standard error
};

/// Quotes a word for /bin/sh.
inline std::string quoted(const std::string& text) {
  std::string result = "'";
  for (const char c : text) result += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return result + "'";
}

/// Runs a shell command line, capturing standard output and, through errorFile (removed afterwards),
/// standard error.
inline ProgramRun runShell(const std::string& commandLine, const std::string& errorFile) {
  const std::string command = commandLine + " 2>" + quoted(errorFile);
  ProgramRun run;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (pipe == nullptr) return run;
  char buffer[4096];
  std::size_t count = 0;
  while ((count = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) run.out.append(buffer, count);
  const int status = ::pclose(pipe);
  run.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  run.error = readFile(errorFile);
  std::filesystem::remove(errorFile);
  return run;
}

}  // namespace drape::test
