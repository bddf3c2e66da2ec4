// The Python form of a reduced campaign: the campaign read (campaign/campaign.hpp), the
// options and the result of reduction::reduce_campaign, kept together so that
// identify() can read the same coefficients.csv and reduction.json text the CLI writes.
#pragma once

#include <memory>

#include "campaign/campaign.hpp"
#include "reduction/reduce.hpp"

namespace sitfly::python {

struct Reduction {
  std::shared_ptr<const campaign::Campaign> campaign;
  reduction::Options options;
  reduction::Result result;
};

}  // namespace sitfly::python
