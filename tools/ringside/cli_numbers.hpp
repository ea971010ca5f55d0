// Number options of the ringside CLI: every FLOAT option must be finite, every integer option a
// plain decimal integer that fits (docs/reliability.md). CLI11 reads "nan" and "inf" as doubles,
// and NaN passes its range checks (every comparison with NaN is false); it reads integers with
// strtoull(base 0), so "-1" wraps to 2^64-1, 2^64 saturates, "010" is octal and "0x10" hex. So a
// check is added to each FLOAT and each integer option of every subcommand. Header-only, so the
// fuzz target for option parsing (tests/fuzz) runs exactly this code.
#pragma once

#include <CLI/CLI.hpp>

#include <cerrno>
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

// Decimal digits, with a '-' only where the option is signed, within 64 bits (CLI11 then checks
// the option's own width). The text is rewritten without leading zeros, so CLI11's base-0
// conversion cannot read it as octal.
inline std::string strict_integer_error(std::string& text, bool is_unsigned) {
  const bool negative = !text.empty() && text[0] == '-';
  const size_t from = negative ? 1 : 0;
  const auto bad = [&](const char* why) { return "'" + text + "' is not " + why; };
  if (negative && is_unsigned) return bad("a number of zero or more (no minus sign)");
  if (text.size() == from || text.find_first_not_of("0123456789", from) != std::string::npos)
    return bad(is_unsigned ? "a whole number of decimal digits" : "a whole number of decimal digits (with an optional '-')");
  errno = 0;
  const std::string digits = text.substr(from);
  const unsigned long long magnitude = std::strtoull(digits.c_str(), nullptr, 10);
  const unsigned long long limit = is_unsigned ? ~0ull : negative ? (1ull << 63) : (1ull << 63) - 1;
  if (errno == ERANGE || magnitude > limit) return bad(is_unsigned ? "a number that fits 64 bits (at most 18446744073709551615)" : "a number that fits 64 bits");
  text = (negative && magnitude != 0 ? "-" : "") + std::to_string(magnitude);
  return {};
}

inline CLI::Validator strict_integer(bool is_unsigned) {
  return CLI::Validator([is_unsigned](std::string& text) { return strict_integer_error(text, is_unsigned); }, "",
                        is_unsigned ? "unsigned integer" : "integer");
}

inline void require_finite_numbers(CLI::App& app) {
  for (CLI::App* s : app.get_subcommands([](CLI::App*) { return true; }))
    for (CLI::Option* o : s->get_options()) {
      const std::string type = o->get_type_name();
      if (type.rfind("FLOAT", 0) == 0) o->check(finite_number());
      // transform, not check: CLI11 runs a check on a copy, and the rewritten text must reach the conversion.
      else if (type.rfind("UINT", 0) == 0) o->transform(strict_integer(true));
      else if (type.rfind("INT", 0) == 0) o->transform(strict_integer(false));
    }
}

}  // namespace ringside::cli
