// Shared Boost.Program_options plumbing for the subcommands: parse, print --help,
// check every numeric option against its declared domain (cli/option_domain.hpp), and
// turn option errors into one-line sitfly::Error messages.
#pragma once

#include <boost/program_options.hpp>
#include <string>

#include "cli/commands.hpp"
#include "cli/option_domain.hpp"

namespace sitfly::cli {

namespace po = boost::program_options;

/// Parse `args` against `options` (+ `positional`). Adds -h/--help itself. Returns false
/// (after printing usage to stdout) when help was asked for; throws sitfly::Error
/// naming the option on a bad command line, and `--NAME: 'TEXT' is not DOMAIN` for a
/// value outside its option's domain (checked before --help is looked at, so a bad
/// value is refused even with --help).
bool parse_options(const Args& args, const std::string& usage, po::options_description& options,
                   const po::positional_options_description& positional, po::variables_map& vm);
/// parse_options with one positional argument, the option named `positional` (e.g.
/// "model" for `sitfly export MODEL_JSON ...`).
bool parse_options_with_positional(const Args& args, const std::string& usage,
                                   po::options_description& options, const char* positional,
                                   po::variables_map& vm);

}  // namespace sitfly::cli
