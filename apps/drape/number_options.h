#pragma once
/// \file number_options.h
/// Checks of numeric command-line options shared by the sub-commands. CLI11's own Range would call
/// "abc" out of range; these say what was expected and what was given.

#include <CLI/CLI.hpp>

namespace drape_cli {

/// Accepts a whole number from least to most; name is what --help shows (COUNT, N, ...).
CLI::Validator wholeNumberValidator(long long most, const char* name, long long least = 1);

/// Accepts a finite number of seconds > 0.
CLI::Validator secondsValidator();

}  // namespace drape_cli
