// `sitfly simulate` - PLACEHOLDER until its stage lands; replaced by the stage's owner.
#include <iostream>

#include "cli/commands.hpp"

namespace sitfly::cli {

int run_simulate(const Args& /*args*/) {
  std::cerr << "sitfly simulate: not implemented yet\n";
  return 3;
}

}  // namespace sitfly::cli
