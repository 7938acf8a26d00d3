#pragma once

// How `plucker` reports a command line it cannot parse (CLI11's ParseError): help and --version print
// to stdout and return 0; anything else prints "plucker <subcommand>: <message>" and a hint to
// --help on stderr and returns 2 (the usage-error exit code). Unknown options read
// "unknown option --name", stray words "unexpected argument 'word'", an unknown subcommand
// "unknown subcommand 'word'"; they are reported before any other error (a misspelt option explains
// a missing one).
namespace CLI {
class App;
class ParseError;
}  // namespace CLI

namespace plucker::cli {

int ReportParseError(const CLI::App& plucker, const CLI::ParseError& error);

}  // namespace plucker::cli
