#include "cli/options.hpp"

#include <iostream>
#include <stdexcept>

#include <fmt/format.h>

#include "cli/option_domain.hpp"
#include "common/error.hpp"

namespace sitfly::cli {
namespace {

/// A numeric option declared with plain po::value has no domain: refuse to run (a
/// programming error, caught by every test that runs the command, even with --help).
void require_domains(const po::options_description& options) {
  for (const auto& o : options.options()) {
    const auto semantic = o->semantic();
    if (semantic && is_numeric(*semantic) &&
        dynamic_cast<const HasDomain*>(semantic.get()) == nullptr) {
      throw std::logic_error(
          fmt::format("--{}: a numeric option declared without a domain (use checked(), "
                      "cli/option_domain.hpp)",
                      o->long_name()));
    }
  }
}

/// Every value given for an option with a domain must lie in it: one message for every
/// option of every command, before Boost converts the text (so "nan", "-1" for an
/// unsigned option or "1.5" for a count never reach the stage).
void check_domains(const po::parsed_options& parsed, const po::options_description& options) {
  for (const auto& o : parsed.options) {
    if (o.string_key.empty() || o.unregistered) {
      continue;
    }
    const po::option_description* desc = options.find_nothrow(o.string_key, false);
    const auto* has =
        desc == nullptr ? nullptr : dynamic_cast<const HasDomain*>(desc->semantic().get());
    if (has == nullptr) {
      continue;
    }
    for (const auto& token : o.value) {
      if (!has->domain().accepts(token)) {
        throw Error(fmt::format("--{}: '{}' is not {}", o.string_key, token, has->domain().text()));
      }
    }
  }
}

}  // namespace

bool parse_options(const Args& args, const std::string& usage, po::options_description& options,
                   const po::positional_options_description& positional, po::variables_map& vm) {
  options.add_options()("help,h", "print this help");
  require_domains(options);
  try {
    const po::parsed_options parsed =
        po::command_line_parser(args).options(options).positional(positional).run();
    check_domains(parsed, options);
    po::store(parsed, vm);
    if (vm.count("help") != 0U) {
      std::cout << "usage: " << usage << "\n\n" << options << "\n";
      return false;
    }
    po::notify(vm);
  } catch (const po::error& e) {
    throw Error(std::string(e.what()) + " (usage: " + usage + ")");
  }
  return true;
}

bool parse_options_with_positional(const Args& args, const std::string& usage,
                                   po::options_description& options, const char* positional,
                                   po::variables_map& vm) {
  po::positional_options_description pos;
  pos.add(positional, 1);
  return parse_options(args, usage, options, pos, vm);
}

}  // namespace sitfly::cli
