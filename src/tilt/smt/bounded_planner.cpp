// solve_bounded: the incremental horizon loop over one Z3 solver. The encoding (pure CNF
// from encoding.cpp) is copied into Z3 as it grows; horizon k is asked under the
// assumption of its goal literal, so "unsat" at k means no plan of exactly k commands,
// and the first sat horizon is the optimum. A found plan is replayed by the fast engine
// here; the CLI and the tests replay it again with the independent validator.
//
// Limits. Time: Z3's timeout per query plus a watchdog that interrupts the context at the
// deadline; a horizon is not started when encoding it (as long as the last one took) would
// end past the deadline. Memory: the accounted bytes are the CnfBuilder's and Encoding's
// stores, the Z3 expressions of the variables, and Z3_get_estimated_alloc_size() (Z3's own
// allocator); a horizon is not started when the last horizon's growth would take them over
// the limit, and during copying and solving Z3's global memory_max_size is set to the limit
// minus tiltlab's own bytes (Z3 then throws, caught here as "memory limit"); it is reset to
// 0 (none) before anything else calls into Z3.
#include "tilt/smt/bounded_planner.hpp"

#include <z3++.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <mutex>
#include <thread>
#include <sstream>
#include <stdexcept>

#include "tilt/core/engine.hpp"
#include "tilt/core/input_error.hpp"
#include "tilt/smt/cnf_builder.hpp"
#include "tilt/smt/encoding.hpp"

namespace tilt::smt {
namespace {

using detail::CnfBuilder;
using detail::Encoding;
using detail::Lit;
using detail::lit_false;
using detail::lit_true;

double now_seconds() {
  using clock = std::chrono::steady_clock;
  static const auto t0 = clock::now();
  return std::chrono::duration<double>(clock::now() - t0).count();
}

// Z3's global memory_max_size (MiB) for the lifetime of the object, 0 (none) afterwards.
class Z3MemoryCap {
 public:
  explicit Z3MemoryCap(std::size_t mb) : active_(mb > 0) {
    if (active_) z3::set_param("memory_max_size", static_cast<int>(std::min<std::size_t>(mb, 1u << 30)));
  }
  ~Z3MemoryCap() {
    if (active_) z3::set_param("memory_max_size", 0);
  }
  Z3MemoryCap(const Z3MemoryCap&) = delete;
  Z3MemoryCap& operator=(const Z3MemoryCap&) = delete;

 private:
  bool active_;
};

std::string snake(std::string s) {
  for (char& c : s)
    if (c == ' ' || c == '-' || c == '.') c = '_';
  return s;
}

// The fast engine's verdict on a plan (a self-check; not the independent validator).
bool engine_meets_goal(const World& world, const SmtOptions& o, std::optional<std::int32_t> designated, const Plan& plan) {
  const Engine engine(world, o.model);
  Bitset config = engine.start();
  std::int32_t tracked = no_cell;
  bool delivered = false;
  if (designated) {
    if (engine.sticky() && world.is_target(*designated))
      delivered = true;
    else
      tracked = *designated;
  }
  for (auto d : plan) {
    if (tracked != no_cell) {
      tracked = engine.track(config, tracked, d);
      if (tracked == no_cell) delivered = true;
    }
    engine.apply(config, d);
  }
  switch (o.goal.kind) {
    case GoalKind::Collect:
      if (!engine.collected(config)) return false;
      if (o.goal.cell && !engine.model().large())
        return config.count() == 1 && config.test(static_cast<std::size_t>(*o.goal.cell));
      return true;
    case GoalKind::Deliver: return delivered || (tracked != no_cell && world.is_target(tracked));
    case GoalKind::Occupy: return config.test(static_cast<std::size_t>(*o.goal.cell));
    case GoalKind::Reach: return config == *o.goal.configuration;
  }
  return false;
}

std::string smt2_text(const CnfBuilder& cnf, Lit goal, std::uint32_t k) {
  std::ostringstream out;
  out << "; tiltlab smt: bounded-horizon query, horizon " << k << " (pure CNF over Booleans)\n"
      << "; o<t>_<x>_<y>: cell occupied after t commands; x<t>_<letter>: command t; others auxiliary\n"
      << "(set-logic QF_UF)\n";
  for (int v = 1; v <= cnf.variables(); ++v) out << "(declare-const " << cnf.name(v) << " Bool)\n";
  auto lit = [&](Lit a) {
    if (a == lit_true) return std::string("true");
    if (a == lit_false) return std::string("false");
    return a > 0 ? cnf.name(a) : "(not " + cnf.name(-a) + ")";
  };
  for (std::size_t i = 0; i < cnf.clause_count(); ++i) {
    const Lit* b = cnf.clause_begin(i);
    const Lit* e = cnf.clause_end(i);
    if (e - b == 0) {
      out << "(assert false)\n";
    } else if (e - b == 1) {
      out << "(assert " << lit(*b) << ")\n";
    } else {
      out << "(assert (or";
      for (const Lit* p = b; p != e; ++p) out << ' ' << lit(*p);
      out << "))\n";
    }
  }
  out << "(assert " << lit(goal) << ")\n(check-sat)\n";
  return out.str();
}

}  // namespace

std::string_view to_string(SmtStatus s) {
  switch (s) {
    case SmtStatus::Found: return "found";
    case SmtStatus::NoneWithinHorizon: return "none_within_horizon";
    case SmtStatus::Unknown: return "unknown";
  }
  return "unknown";
}

SmtAnswer solve_bounded(const World& world, const SmtOptions& o) {
  // Exits with sticky targets (lost or delivered: the count of each is not encoded) and a
  // tracked particle that may be lost are refused, never guessed.
  if (!world.exits().empty() && sticky_targets(world, o.model))
    throw InputError("the SMT encodings do not model sticky targets together with exit cells; use collect or analyze");
  if (!world.exits().empty() && o.goal.kind == GoalKind::Deliver)
    throw InputError("the SMT encodings do not model delivery in a world with exit cells; use collect or analyze");
  const double t_begin = now_seconds();
  SmtAnswer ans;
  std::optional<std::int32_t> designated = o.designated ? o.designated : world.designated();
  if (o.goal.kind != GoalKind::Deliver) designated.reset();
  CnfBuilder cnf;
  Encoding enc(world, o.model, o.goal, designated, o.prune_repeats, cnf);

  z3::context ctx;
  z3::solver solver(ctx, "QF_FD");
  std::vector<z3::expr> vars;
  std::size_t copied = 0;
  auto z3lit = [&](Lit a) -> z3::expr {
    if (a == lit_true) return ctx.bool_val(true);
    if (a == lit_false) return ctx.bool_val(false);
    return a > 0 ? vars[static_cast<std::size_t>(a - 1)] : !vars[static_cast<std::size_t>(-a - 1)];
  };
  auto sync = [&] {
    while (static_cast<int>(vars.size()) < cnf.variables())
      vars.push_back(ctx.bool_const(cnf.name(static_cast<int>(vars.size()) + 1).c_str()));
    for (; copied < cnf.clause_count(); ++copied) {
      z3::expr_vector lits(ctx);
      for (const Lit* p = cnf.clause_begin(copied); p != cnf.clause_end(copied); ++p) lits.push_back(z3lit(*p));
      solver.add(z3::mk_or(lits));
    }
  };

  const std::size_t mib = std::size_t{1} << 20;
  const std::size_t limit_bytes = o.max_memory_mb * mib;
  auto own_bytes = [&] { return cnf.memory_bytes() + enc.memory_bytes() + vars.capacity() * sizeof(z3::expr); };
  auto used_bytes = [&] { return own_bytes() + static_cast<std::size_t>(Z3_get_estimated_alloc_size()); };
  std::size_t peak_bytes = 0, used_before_step = 0;
  double last_encode_seconds = 0;
  auto stop_unknown = [&](std::uint32_t k, const char* why) {
    ans.status = SmtStatus::Unknown;
    ans.horizon = k;
    ans.reason_unknown = why;
  };

  Lit last_goal = lit_false;
  bool stopped = false;
  for (std::uint32_t k = 0; k <= o.max_horizon; ++k) {
    const double t_k = now_seconds();
    // Predicted from the last horizon: its encoding time and its memory growth.
    if (o.max_seconds > 0 && t_k - t_begin + (k > 0 ? last_encode_seconds : 0) >= o.max_seconds) {
      stop_unknown(k, "time limit");
      stopped = true;
      break;
    }
    const std::size_t used = used_bytes();
    peak_bytes = std::max(peak_bytes, used);
    if (limit_bytes > 0 && k > 0 && used + (used > used_before_step ? used - used_before_step : 0) > limit_bytes) {
      stop_unknown(k, "memory limit");
      stopped = true;
      break;
    }
    used_before_step = used;
    z3::check_result r = z3::unknown;
    Lit g = lit_false;
    bool memory_out = false;
    try {
      if (k > 0) enc.add_step();
      g = enc.goal_literal();
      last_goal = g;
      // Z3 may use what tiltlab's own stores leave of the limit (they do not grow below).
      const std::size_t own = own_bytes() + (cnf.variables() - vars.size()) * sizeof(z3::expr);
      Z3MemoryCap cap(limit_bytes == 0 ? 0 : std::max<std::size_t>(1, (limit_bytes - std::min(limit_bytes, own)) / mib));
      sync();
      last_encode_seconds = now_seconds() - t_k;
      if (g == lit_false) {
        r = z3::unsat;
      } else {
        if (o.max_seconds > 0) {
          const double left = std::max(0.001, o.max_seconds - (now_seconds() - t_begin));
          z3::params p(ctx);
          p.set("timeout", static_cast<unsigned>(std::min(4.0e9, std::ceil(left * 1000.0))));
          solver.set(p);
        }
        z3::expr_vector assumptions(ctx);
        if (g != lit_true) assumptions.push_back(z3lit(g));
        if (o.max_seconds > 0) {
          // Z3's own timeout is not always honoured promptly (preprocessing of a large
          // increment); a watchdog interrupts the context at the deadline as well.
          const double deadline = t_begin + o.max_seconds;
          std::mutex mu;
          std::condition_variable cv;
          bool done = false;
          std::thread watchdog([&] {
            std::unique_lock<std::mutex> lock(mu);
            while (!done) {
              const double left = deadline - now_seconds();
              if (left <= 0) {
                ctx.interrupt();
                return;
              }
              cv.wait_for(lock, std::chrono::duration<double>(std::min(left, 0.05)));
            }
          });
          try {
            r = solver.check(assumptions);
          } catch (const z3::exception&) {
            r = z3::unknown;  // interrupted, or over the memory cap
            memory_out = limit_bytes > 0 && used_bytes() + mib >= limit_bytes;
          }
          {
            std::lock_guard<std::mutex> lock(mu);
            done = true;
          }
          cv.notify_all();
          watchdog.join();
        } else {
          r = solver.check(assumptions);
        }
      }
    } catch (const z3::exception&) {
      // Only the memory cap makes Z3 throw while clauses are copied or checked.
      if (limit_bytes == 0) throw;
      r = z3::unknown;
      memory_out = true;
    }
    peak_bytes = std::max(peak_bytes, used_bytes());
    if (memory_out) {
      HorizonRecord rec;
      rec.horizon = k;
      rec.answer = "unknown";
      rec.seconds = now_seconds() - t_k;
      rec.variables = cnf.variables();
      rec.clauses = cnf.clause_count();
      ans.horizons.push_back(rec);
      stop_unknown(k, "memory limit");
      stopped = true;
      break;
    }
    HorizonRecord rec;
    rec.horizon = k;
    rec.answer = r == z3::sat ? "sat" : r == z3::unsat ? "unsat" : "unknown";
    rec.seconds = now_seconds() - t_k;
    rec.variables = cnf.variables();
    rec.clauses = cnf.clause_count();
    ans.horizons.push_back(rec);
    if (r == z3::unsat) {
      ans.proven_none_up_to = k;
      continue;
    }
    ans.horizon = k;
    if (r == z3::sat) {
      ans.status = SmtStatus::Found;
      z3::model m = solver.get_model();
      for (std::uint32_t t = 0; t < k; ++t) {
        const auto& dirs = enc.directions();
        for (std::size_t di = 0; di < dirs.size(); ++di)
          if (m.eval(z3lit(enc.command(static_cast<int>(t), di)), true).is_true()) {
            ans.plan.push_back(dirs[di]);
            break;
          }
      }
      ans.engine_replay_ok = ans.plan.size() == k && engine_meets_goal(world, o, designated, ans.plan);
    } else {
      ans.status = SmtStatus::Unknown;
      ans.reason_unknown = solver.reason_unknown();
      if (o.max_seconds > 0 && now_seconds() - t_begin >= o.max_seconds * 0.999) ans.reason_unknown = "time limit";
      if (ans.reason_unknown == "max. memory exceeded" || ans.reason_unknown.find("memory") != std::string::npos)
        ans.reason_unknown = "memory limit";
    }
    stopped = true;
    break;
  }
  if (!stopped) {
    ans.status = SmtStatus::NoneWithinHorizon;
    ans.horizon = o.max_horizon;
  }
  const z3::stats st = solver.statistics();
  for (unsigned i = 0; i < st.size(); ++i) {
    const std::string key = snake(st.key(i));
    const double v = st.is_uint(i) ? static_cast<double>(st.uint_value(i)) : st.double_value(i);
    ans.statistics.emplace_back(key, v);
    auto as_u = static_cast<std::uint64_t>(v);
    if (key.find("conflicts") != std::string::npos) ans.conflicts += as_u;
    else if (key.find("decisions") != std::string::npos) ans.decisions += as_u;
    else if (key.find("propagations") != std::string::npos) ans.propagations += as_u;
  }
  ans.variables = cnf.variables();
  ans.clauses = cnf.clause_count();
  if (o.want_smt2) ans.smt2 = smt2_text(cnf, last_goal, ans.horizon);
  ans.seconds = now_seconds() - t_begin;
  ans.peak_memory_mb = static_cast<double>(std::max(peak_bytes, used_bytes())) / static_cast<double>(mib);
  return ans;
}

EncodingGrowth encoding_growth(const World& world, const SmtOptions& o, std::uint32_t k) {
  std::optional<std::int32_t> designated = o.designated ? o.designated : world.designated();
  if (o.goal.kind != GoalKind::Deliver) designated.reset();
  CnfBuilder cnf;
  Encoding enc(world, o.model, o.goal, designated, o.prune_repeats, cnf);
  EncodingGrowth g;
  for (std::uint32_t t = 0; t <= k; ++t) {
    if (t > 0) enc.add_step();
    enc.goal_literal();
    g.variables.push_back(cnf.variables());
    g.clauses.push_back(cnf.clause_count());
  }
  return g;
}

}  // namespace tilt::smt
