#pragma once
/// \file number_options.h
/// Checks of numeric command-line options shared by the sub-commands. CLI11's own Range would call
/// "abc" out of range; these say what was expected and what was given.

#include <CLI/CLI.hpp>
#include <cstdint>

namespace drape_cli {

/// Accepts a whole number from least to most; name is what --help shows (COUNT, N, ...).
CLI::Validator wholeNumberValidator(long long most, const char* name, long long least = 1);

/// Accepts a finite number of seconds > 0.
CLI::Validator secondsValidator();

/// Whole steps of `timestep` that cover `seconds`, without a step for rounding noise (1.0 / (1/60)
/// is 60, not 61); at least 1, at most most + 1 (so that a caller can tell "too many").
std::int64_t stepsForSeconds(double seconds, double timestep, std::int64_t most);

}  // namespace drape_cli
