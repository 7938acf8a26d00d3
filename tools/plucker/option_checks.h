#pragma once

// CLI11 validators for the subcommands' options. Each checks the text as given, before CLI11 converts
// it, and quotes the value in its message (CLI11's own numeric checks accept NaN, print their range as
// a 300-digit number and let "-1" wrap into an unsigned seed). CLI11 reports a failed check as
// "<option>: <message>"; the messages here either continue the option's name ("must be ...",
// "expects ...", joined as "--solver must be ...", see usage_error.h) or name it themselves.
// A validator's description is what `--help` shows after the value's name, e.g.
// `--views N:NONNEGATIVE=8`, `--format FORMAT:{txt,bin}=txt`.
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace plucker::cli {

// A decimal integer in [min, 2^31 - 1] (an int).
CLI::Validator IntegerAtLeast(long min);
// A decimal integer in [min, max]: for options that size an allocation or a thread pool, so that a
// value no machine could honour is a usage error rather than an out-of-memory abort.
CLI::Validator IntegerInRange(long min, long max);
// The largest thread count accepted by --threads.
constexpr long kMaxThreads = 1024;
// A decimal integer in [0, 2^64 - 1], digits only (no sign): seeds.
CLI::Validator UnsignedInteger();
// A finite number >= min.
CLI::Validator FiniteAtLeast(double min);
// A finite number > 0 ("POSITIVE" in --help).
CLI::Validator FinitePositive();
// A finite number in (above, at_most]: "must be in (0, 90], got 120".
CLI::Validator FiniteInRange(double above, double at_most);
// One of `names`: "must be a, b or c, got 'x'".
CLI::Validator OneOf(const std::vector<std::string>& names);
// A method of a registry, in Registry::Get's words: "unknown <kind> 'x' (known: a, b, c)", `kind` e.g.
// "line triangulation method".
CLI::Validator MethodName(const std::string& kind, const std::vector<std::string>& names);

}  // namespace plucker::cli
