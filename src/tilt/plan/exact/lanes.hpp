#pragma once
// Internal to the exact solver: the search's worker threads.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <thread>
#include <vector>

namespace tilt::plan::exact {

// Runs job(k, lane) for k in [0, count) on the calling thread (lane 0) and persistent
// helper threads (lanes 1..), which claim runs of consecutive items. Results go to
// per-item slots, so what a run computes does not depend on which thread took which item.
// A run is over when its items are done, not when every helper has looked at it: a helper
// woken late (a run of the search is short) finds nothing to claim,
// and the caller does not wait for it. Between runs the helpers spin for a while before
// they sleep, as the next run usually follows within a fraction of a millisecond.
class Lanes {
 public:
  explicit Lanes(unsigned lanes) {
    for (unsigned t = 1; t < lanes; ++t) helpers_.emplace_back([this, t] { serve(t); });
  }
  Lanes(const Lanes&) = delete;
  Lanes& operator=(const Lanes&) = delete;
  ~Lanes() {
    stop_ = true;
    generation_.fetch_add(1);
    generation_.notify_all();
    for (auto& th : helpers_) th.join();
  }
  unsigned size() const { return static_cast<unsigned>(helpers_.size()) + 1; }
  template <class F>
  void run(std::size_t count, F&& job) {
    if (helpers_.empty() || count < 2) {
      for (std::size_t k = 0; k < count; ++k) job(k, 0u);
      return;
    }
    job_ = [&job](std::size_t k, unsigned lane) { job(k, lane); };
    end_.store(count, std::memory_order_relaxed);
    // Runs of consecutive items: neighbouring result slots are then written by one thread
    // (no cache line bouncing between the cores).
    chunk_.store(std::max<std::size_t>(1, count / (4 * size())), std::memory_order_relaxed);
    done_.store(0, std::memory_order_relaxed);
    const std::uint32_t g = generation_.load(std::memory_order_relaxed) + 1;
    claim_.store(std::uint64_t{g} << 32, std::memory_order_release);  // the run's items, none claimed yet
    generation_.store(g, std::memory_order_release);
    generation_.notify_all();
    work(g, 0);
    // What is left is at most one helper's last run of items.
    while (done_.load(std::memory_order_acquire) < count) pause();
  }

 private:
  static void pause() {
#if defined(__x86_64__) || defined(__i386__)
    __builtin_ia32_pause();
#endif
  }
  // Claims and does runs of items of generation g until none is left (or a newer run has
  // replaced it: the claim word then carries another generation, and the claim fails).
  void work(std::uint32_t g, unsigned lane) {
    std::uint64_t c = claim_.load(std::memory_order_acquire);
    while (true) {
      if ((c >> 32) != g) return;
      const std::size_t k0 = c & 0xFFFFFFFFu, end = end_.load(std::memory_order_relaxed);
      const std::size_t chunk = chunk_.load(std::memory_order_relaxed);
      if (k0 >= end) return;
      if (!claim_.compare_exchange_weak(c, c + chunk, std::memory_order_acq_rel, std::memory_order_acquire)) continue;
      const std::size_t k1 = std::min(end, k0 + chunk);
      for (std::size_t k = k0; k < k1; ++k) job_(k, lane);
      done_.fetch_add(k1 - k0, std::memory_order_release);
      c = claim_.load(std::memory_order_acquire);
    }
  }
  void serve(unsigned lane) {
    std::uint32_t seen = 0;
    while (true) {
      std::uint32_t g = generation_.load(std::memory_order_acquire);
      if (g == seen) {  // spin up to ~0.5 ms, then sleep until the next run
        const auto until = std::chrono::steady_clock::now() + std::chrono::microseconds(500);
        for (int i = 1; (g = generation_.load(std::memory_order_acquire)) == seen; ++i) {
          pause();
          if ((i & 255) == 0 && std::chrono::steady_clock::now() > until) {
            generation_.wait(seen, std::memory_order_acquire);
            i = 0;
          }
        }
      }
      seen = g;
      if (stop_) return;
      work(g, lane);
    }
  }
  std::vector<std::thread> helpers_;
  std::function<void(std::size_t, unsigned)> job_;
  std::atomic<std::size_t> end_{0}, chunk_{1}, done_{0};
  std::atomic<std::uint64_t> claim_{0};  // generation << 32 | items claimed
  std::atomic<std::uint32_t> generation_{0};
  std::atomic<bool> stop_{false};
};

}  // namespace tilt::plan::exact
