// CnfBuilder: constant folding keeps the encodings small where the model is deterministic
// (step 0 is fully known; cells no command can fill stay constant false).
#include "tilt/smt/cnf_builder.hpp"

#include <algorithm>

namespace tilt::smt::detail {

Lit CnfBuilder::new_var(const std::string& name) {
  if (name.empty()) {
    std::string aux(1, 'a');
    aux += std::to_string(names_.size() + 1);
    names_.push_back(std::move(aux));
  } else {
    names_.push_back(name);
  }
  if (names_.back().capacity() > 15) name_heap_bytes_ += names_.back().capacity() + 1;
  return static_cast<Lit>(names_.size());
}

std::size_t CnfBuilder::memory_bytes() const {
  // Hash and tree nodes: the value, the links, and the allocator's 16-byte header.
  constexpr std::size_t hash_node = sizeof(void*) + sizeof(std::pair<const std::uint64_t, Lit>) + 16;
  constexpr std::size_t tree_node = 4 * sizeof(void*) + sizeof(std::pair<const std::vector<Lit>, Lit>) + 16;
  return names_.capacity() * sizeof(std::string) + name_heap_bytes_ + lits_.capacity() * sizeof(Lit) +
         begin_.capacity() * sizeof(std::size_t) + and2_cache_.size() * hash_node +
         and2_cache_.bucket_count() * sizeof(void*) + andn_cache_.size() * tree_node + andn_key_bytes_ * sizeof(Lit);
}

void CnfBuilder::add(std::vector<Lit> clause) {
  std::vector<Lit> out;
  out.reserve(clause.size());
  for (Lit a : clause) {
    if (a == lit_true) return;
    if (a == lit_false) continue;
    out.push_back(a);
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  for (std::size_t i = 0; i < out.size() && out[i] < 0; ++i)
    if (std::binary_search(out.begin(), out.end(), -out[i])) return;  // tautology
  begin_.push_back(lits_.size());
  lits_.insert(lits_.end(), out.begin(), out.end());
}

Lit CnfBuilder::and2(Lit a, Lit b) {
  if (a == lit_false || b == lit_false) return lit_false;
  if (a == lit_true) return b;
  if (b == lit_true) return a;
  if (a == b) return a;
  if (a == -b) return lit_false;
  if (a > b) std::swap(a, b);
  const std::uint64_t key = (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) |
                            static_cast<std::uint32_t>(b);
  auto it = and2_cache_.find(key);
  if (it != and2_cache_.end()) return it->second;
  const Lit v = new_var();
  add({-v, a});
  add({-v, b});
  add({v, -a, -b});
  and2_cache_.emplace(key, v);
  return v;
}

Lit CnfBuilder::and_n(std::vector<Lit> in) {
  std::vector<Lit> xs;
  for (Lit a : in) {
    if (a == lit_false) return lit_false;
    if (a != lit_true) xs.push_back(a);
  }
  std::sort(xs.begin(), xs.end());
  xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
  for (std::size_t i = 0; i + 1 < xs.size(); ++i)
    if (std::binary_search(xs.begin() + static_cast<std::ptrdiff_t>(i) + 1, xs.end(), -xs[i])) return lit_false;
  if (xs.empty()) return lit_true;
  if (xs.size() == 1) return xs[0];
  if (xs.size() == 2) return and2(xs[0], xs[1]);
  auto it = andn_cache_.find(xs);
  if (it != andn_cache_.end()) return it->second;
  const Lit v = new_var();
  std::vector<Lit> big{v};
  for (Lit a : xs) {
    add({-v, a});
    big.push_back(-a);
  }
  add(big);
  andn_key_bytes_ += xs.size();
  andn_cache_.emplace(xs, v);
  return v;
}

Lit CnfBuilder::or_n(std::vector<Lit> in) {
  for (Lit& a : in) a = -a;
  return -and_n(std::move(in));
}

}  // namespace tilt::smt::detail
