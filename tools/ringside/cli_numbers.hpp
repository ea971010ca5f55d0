// Number options of the ringside CLI: every FLOAT option must be finite (docs/reliability.md).
// CLI11 reads "nan" and "inf" as doubles, and NaN passes its range checks (every comparison with
// NaN is false), so a check is added to each FLOAT option of every subcommand. Header-only, so the
// fuzz target for option parsing (tests/fuzz) runs exactly this code.
#pragma once

#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdlib>
#include <string>

namespace ringside::cli {

inline CLI::Validator finite_number() {
  return CLI::Validator(
      [](std::string& text) {
        const double v = std::strtod(text.c_str(), nullptr);
        return std::isfinite(v) ? std::string() : "'" + text + "' is not a finite number";
      },
      "", "finite");
}

inline void require_finite_numbers(CLI::App& app) {
  for (CLI::App* s : app.get_subcommands([](CLI::App*) { return true; }))
    for (CLI::Option* o : s->get_options())
      if (o->get_type_name().rfind("FLOAT", 0) == 0) o->check(finite_number());
}

}  // namespace ringside::cli
