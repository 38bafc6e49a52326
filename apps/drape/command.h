#pragma once
/// \file command.h
/// Sub-commands of the drape program. Each lives in its own file and provides one add...Command
/// function; main.cpp lists those functions in kCommands. Adding a sub-command is a new file, its
/// declaration here and one entry in that list.

#include <CLI/CLI.hpp>
#include <functional>
#include <iostream>
#include <string>
#include <string_view>

namespace drape_cli {

/// Exit statuses of the program.
inline constexpr int kExitOk = 0;         ///< success
inline constexpr int kExitRunFailed = 1;  ///< a failure during the run (non-finite state, I/O error)
inline constexpr int kExitBadInput = 2;   ///< bad command line, scene file or output path

/// A sub-command registered with the program's parser.
struct Command {
  CLI::App* parser = nullptr;  ///< the sub-command's parser, owned by the program's parser
  std::function<int()> run;    ///< runs the sub-command after parsing; returns the exit status
};

/// Adds a sub-command (its options bound to state the returned Command::run reads) to the program.
using AddCommand = Command (*)(CLI::App& program);

/// `drape run SCENE [--steps N | --seconds T] [--stats-every K] [--dump FILE]`.
Command addRunCommand(CLI::App& program);
/// `drape validate SCENE`.
Command addValidateCommand(CLI::App& program);
/// `drape render SCENE --frames N --size WxH --out FILE.mp4|FILE.png|DIR/`.
Command addRenderCommand(CLI::App& program);
/// `drape export SCENE --out FILE.obj|FILE.pc2 [--steps N | --seconds T] [--fps F] [--from T] [--to T]`.
Command addExportCommand(CLI::App& program);
/// `drape demo [SCENE]`: the interactive window.
Command addDemoCommand(CLI::App& program);

/// Prints "drape: <message>" on stderr.
inline void printError(std::string_view message) { std::cerr << "drape: " << message << '\n'; }

/// Checks an output path given on the command line before any long work: false, after printing
/// "drape: <option>: <why>", when no file can be written there (drape_scene::checkOutputPath).
bool outputPathUsable(const char* option, const std::string& path);

/// Prints "drape: warning: <message>" on stderr.
inline void printWarning(std::string_view message) { std::cerr << "drape: warning: " << message << '\n'; }

}  // namespace drape_cli
