// `sitfly export` - PLACEHOLDER until its stage lands; replaced by the stage's owner.
#include <iostream>

#include "cli/commands.hpp"

namespace sitfly::cli {

int run_export(const Args& /*args*/) {
  std::cerr << "sitfly export: not implemented yet\n";
  return 3;
}

}  // namespace sitfly::cli
