/// \file number_options.cpp
/// Whole numbers and seconds on the command line.

#include "number_options.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <string>

namespace drape_cli {

CLI::Validator wholeNumberValidator(long long most, const char* name, long long least) {
  return CLI::Validator(
      [most, least](const std::string& text) -> std::string {
        std::size_t end = 0;
        long long value = 0;
        try {
          value = std::stoll(text, &end);
        } catch (const std::exception&) {
          end = 0;
        }
        if (end == 0 || end != text.size() || value < least || value > most)
          return "expected a whole number from " + std::to_string(least) + " to " + std::to_string(most) + ", got '" +
                 text + "'";
        return "";
      },
      name);
}

CLI::Validator secondsValidator() {
  return CLI::Validator(
      [](const std::string& text) -> std::string {
        std::size_t end = 0;
        double value = 0.0;
        try {
          value = std::stod(text, &end);
        } catch (const std::exception&) {
          end = 0;
        }
        if (end == 0 || end != text.size() || !std::isfinite(value) || value <= 0.0)
          return "expected a number of seconds > 0, got '" + text + "'";
        return "";
      },
      "SECONDS");
}

std::int64_t stepsForSeconds(double seconds, double timestep, std::int64_t most) {
  const double exact = seconds / timestep;
  const double nearest = std::round(exact);
  const double steps = std::fabs(exact - nearest) <= 1e-6 * std::max(1.0, exact) ? nearest : std::ceil(exact);
  return std::max<std::int64_t>(1, static_cast<std::int64_t>(std::min(steps, double(most) + 1.0)));
}

}  // namespace drape_cli
