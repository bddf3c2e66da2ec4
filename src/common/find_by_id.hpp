// The look-up of an element by its `id` in the tables read from manifests and specs
// (runs, configurations, layouts): the first whose `id` equals the given one.
//
// Usage:
//   const RunSpec* run = find_by_id(campaign.runs, "A-1");   // nullptr when absent
#pragma once

#include <string_view>

namespace sitfly {

template <typename Items>
const typename Items::value_type* find_by_id(const Items& items, std::string_view id) {
  for (const auto& item : items) {
    if (item.id == id) {
      return &item;
    }
  }
  return nullptr;
}

}  // namespace sitfly
