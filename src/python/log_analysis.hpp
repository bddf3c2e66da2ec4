// The Python form of an analysed jump log (jumplog/jumplog.hpp Analysis), shared by the
// log binding and the flights that hold the model against it.
#pragma once

#include "common/json.hpp"
#include "jumplog/jumplog.hpp"

namespace sitfly::python {

struct LogAnalysis {
  jumplog::Analysis analysis;
  /// jump.json's document, provenance naming the Python module.
  Json jump() const;
};

}  // namespace sitfly::python
