#include "cli/options.hpp"

#include <cstdint>
#include <iostream>
#include <typeinfo>

#include "common/error.hpp"

namespace sitfly::cli {
namespace {

bool is_unsigned(const std::type_info& t) {
  return t == typeid(unsigned) || t == typeid(unsigned long) || t == typeid(unsigned long long) ||
         t == typeid(std::uint64_t) || t == typeid(std::size_t);
}

/// Boost converts an unsigned option with boost::lexical_cast, which takes "-1" and
/// wraps it to 2^64 - 1: refuse a negative value for an unsigned option instead.
void refuse_negative_unsigned(const po::parsed_options& parsed, const po::variables_map& vm) {
  for (const auto& o : parsed.options) {
    if (o.string_key.empty() || vm.count(o.string_key) == 0U) {
      continue;
    }
    const auto& value = vm[o.string_key].value();
    if (!is_unsigned(value.type())) {
      continue;
    }
    for (const auto& token : o.value) {
      if (token.find('-') != std::string::npos) {
        throw Error("--" + o.string_key + ": '" + token + "' is not a non-negative integer");
      }
    }
  }
}

}  // namespace

bool parse_options(const Args& args, const std::string& usage, po::options_description& options,
                   const po::positional_options_description& positional, po::variables_map& vm) {
  options.add_options()("help,h", "print this help");
  try {
    const po::parsed_options parsed =
        po::command_line_parser(args).options(options).positional(positional).run();
    po::store(parsed, vm);
    if (vm.count("help") != 0U) {
      std::cout << "usage: " << usage << "\n\n" << options << "\n";
      return false;
    }
    refuse_negative_unsigned(parsed, vm);
    po::notify(vm);
  } catch (const po::error& e) {
    throw Error(std::string(e.what()) + " (usage: " + usage + ")");
  }
  return true;
}

}  // namespace sitfly::cli
