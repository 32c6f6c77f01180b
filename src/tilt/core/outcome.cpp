#include "tilt/core/outcome.hpp"

#include <algorithm>

namespace tilt {

void Outcome::add_upper_bound(std::uint64_t length, const std::string& algorithm) {
  auto it = std::find_if(upper_bounds.begin(), upper_bounds.end(), [&](const UpperBound& u) { return u.algorithm == algorithm; });
  if (it != upper_bounds.end()) {
    if (it->length <= length) return;
    upper_bounds.erase(it);
  }
  upper_bounds.push_back({length, algorithm});
  std::stable_sort(upper_bounds.begin(), upper_bounds.end(), [](const UpperBound& a, const UpperBound& b) { return a.length < b.length; });
}

void Outcome::raise_lower_bound(std::uint64_t bound, const std::string& method) {
  if (bound <= lower_bound) return;
  lower_bound = bound;
  lower_bound_method = method;
}

void Outcome::remark(const std::string& text) {
  if (text.empty()) return;
  if (!note.empty()) note += "; ";
  note += text;
}

}  // namespace tilt
