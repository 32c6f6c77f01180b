#pragma once
// A clause store with constant folding and structurally hashed gates: the encodings of
// smt/ write plain CNF through it (so their size per step is exact and the query can be
// dumped for any solver), and the Z3 front end reads the clauses added since its last
// look. No Z3 type appears here.
#include <cstdint>
#include <limits>
#include <map>
#include <string>
#include <unordered_map>
#include <vector>

namespace tilt::smt::detail {

/// A literal: +v / -v for variable v >= 1, or one of the two constants below.
using Lit = int;
/// The constant true (its negation -lit_true is the constant false).
inline constexpr Lit lit_true = std::numeric_limits<int>::max();
/// The constant false.
inline constexpr Lit lit_false = -lit_true;
/// Whether a literal is one of the two constants.
constexpr bool is_const(Lit a) { return a == lit_true || a == lit_false; }

/// Clause store with constant folding and hashed AND gates (OR gates via De Morgan).
class CnfBuilder {
 public:
  /// A fresh variable (1, 2, ...); `name` is kept for the SMT-LIB dump.
  Lit new_var(const std::string& name = {});
  /// Number of variables so far.
  int variables() const { return static_cast<int>(names_.size()); }
  /// Number of clauses stored so far (after folding).
  std::size_t clause_count() const { return begin_.size(); }
  /// Total literal occurrences stored so far.
  std::size_t literal_count() const { return lits_.size(); }
  /// Bytes held by the store (vector capacities, name strings, gate caches with their
  /// nodes), an estimate within a few percent used by the memory limit of solve_bounded.
  std::size_t memory_bytes() const;

  /// Adds a clause: false literals are dropped, a clause with a true literal is dropped,
  /// duplicate literals are merged and tautologies dropped; an empty result is stored
  /// (the formula is then unsatisfiable).
  void add(std::vector<Lit> clause);
  /// a AND b, folded and shared.
  Lit and2(Lit a, Lit b);
  /// a OR b.
  Lit or2(Lit a, Lit b) { return -and2(-a, -b); }
  /// AND of any number of literals (true when empty), folded and shared.
  Lit and_n(std::vector<Lit> in);
  /// OR of any number of literals (false when empty).
  Lit or_n(std::vector<Lit> in);

  /// Literals of clause i.
  const Lit* clause_begin(std::size_t i) const { return lits_.data() + begin_[i]; }
  /// One past the last literal of clause i.
  const Lit* clause_end(std::size_t i) const {
    return lits_.data() + (i + 1 < begin_.size() ? begin_[i + 1] : lits_.size());
  }
  /// Name of variable v (1-based).
  const std::string& name(int v) const { return names_[static_cast<std::size_t>(v - 1)]; }

 private:
  std::vector<std::string> names_;
  std::vector<Lit> lits_;
  std::vector<std::size_t> begin_;
  std::unordered_map<std::uint64_t, Lit> and2_cache_;
  std::map<std::vector<Lit>, Lit> andn_cache_;
  std::size_t name_heap_bytes_ = 0;  // names longer than the short-string buffer
  std::size_t andn_key_bytes_ = 0;   // literals held by andn_cache_'s keys
};

}  // namespace tilt::smt::detail
