// `sitfly body` - PLACEHOLDER until its stage lands; replaced by the stage's owner.
#include <iostream>

#include "cli/commands.hpp"

namespace sitfly::cli {

int run_body(const Args& /*args*/) {
  std::cerr << "sitfly body: not implemented yet\n";
  return 3;
}

}  // namespace sitfly::cli
