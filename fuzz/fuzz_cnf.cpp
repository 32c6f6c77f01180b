// Fuzzes the DIMACS CNF reader: accept or throw InputError; an accepted formula has only
// literals in 1..V (by absolute value), never 0, and `satisfies` runs on it.
#include <cstdlib>

#include "fuzz_common.hpp"
#include "reductions/dimacs.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace tilt;
  std::optional<reductions::Cnf> f;
  if (!fuzz::accepts([&] { f.emplace(reductions::parse_dimacs(fuzz::as_text(data, size), "fuzz.cnf")); })) return 0;
  fuzz::check(f->variables >= 0, "negative variable count");
  for (const auto& c : f->clauses)
    for (int l : c) fuzz::check(l != 0 && std::abs(l) <= f->variables, "literal out of range");
  if (f->variables <= 1'000'000) {
    const reductions::Assignment a(static_cast<std::size_t>(f->variables) + 1, true);
    (void)reductions::satisfies(*f, a);
  }
  return 0;
}
