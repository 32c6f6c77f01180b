#include "reductions/world_search.hpp"

#include <algorithm>
#include <stdexcept>

#include "reductions/swarm.hpp"

namespace tilt::reductions {

std::string to_string(DeliverySearch::Status s) {
  switch (s) {
    case DeliverySearch::Status::Delivered: return "delivered";
    case DeliverySearch::Status::Undeliverable: return "undeliverable";
    case DeliverySearch::Status::LimitReached: return "limit reached";
  }
  return "?";
}

namespace {

// Configurations live in one flat arena of fixed stride; an open-addressing table of
// (hash, index) pairs finds them (load kept below 1/2).
class ConfigStore {
 public:
  explicit ConfigStore(std::size_t stride) : stride_(stride), slots_(1024, empty) {}
  std::size_t size() const { return count_; }
  const std::int32_t* at(std::uint32_t i) const { return data_.data() + std::size_t{i} * stride_; }
  /// Inserts `cfg` (stride values) unless present; returns (index, inserted).
  std::pair<std::uint32_t, bool> insert(const std::int32_t* cfg) {
    if (2 * (count_ + 1) > slots_.size()) grow();
    const std::uint64_t h = hash(cfg);
    std::size_t mask = slots_.size() - 1, k = static_cast<std::size_t>(h) & mask;
    while (slots_[k] != empty) {
      const auto id = static_cast<std::uint32_t>(slots_[k]);
      if ((slots_[k] >> 32) == (h >> 32) && std::equal(cfg, cfg + stride_, at(id))) return {id, false};
      k = (k + 1) & mask;
    }
    const auto id = static_cast<std::uint32_t>(count_++);
    data_.insert(data_.end(), cfg, cfg + stride_);
    slots_[k] = (h & 0xffffffff00000000ull) | id;
    return {id, true};
  }
  double bytes() const {
    return static_cast<double>(data_.capacity()) * 4 + static_cast<double>(slots_.size()) * 8;
  }

 private:
  static constexpr std::uint64_t empty = ~std::uint64_t{0};
  std::uint64_t hash(const std::int32_t* p) const {
    std::uint64_t h = 0x9e3779b97f4a7c15ull;
    for (std::size_t k = 0; k < stride_; ++k) {
      h ^= static_cast<std::uint32_t>(p[k]);
      h *= 0xff51afd7ed558ccdull;
      h ^= h >> 29;
    }
    return h;
  }
  void grow() {
    std::vector<std::uint64_t> old(slots_.size() * 2, empty);
    old.swap(slots_);
    const std::size_t mask = slots_.size() - 1;
    for (auto e : old) {
      if (e == empty) continue;
      std::size_t k = static_cast<std::size_t>(hash(at(static_cast<std::uint32_t>(e)))) & mask;
      while (slots_[k] != empty) k = (k + 1) & mask;
      slots_[k] = e;
    }
  }
  std::size_t stride_;
  std::vector<std::int32_t> data_;
  std::vector<std::uint64_t> slots_;
  std::size_t count_ = 0;
};

}  // namespace

DeliverySearch search_delivery(const World& world, const Limits& limits) {
  if (!world.designated()) throw std::invalid_argument("search_delivery: the world names no designated particle");
  const Deadline deadline(limits.max_seconds);
  DeliverySearch out;
  const Swarm swarm(world);
  const auto dirs = world.directions();

  std::vector<std::int32_t> start;
  start.push_back(*world.designated());
  for (auto c : world.particles())
    if (c != *world.designated()) start.push_back(c);

  ConfigStore store(start.size());
  store.insert(start.data());
  std::vector<std::uint32_t> parent{0};
  std::vector<std::uint8_t> move{255};
  std::vector<std::uint16_t> depth{0};
  out.configurations = 1;

  auto memory_mb = [&] {
    return (store.bytes() + static_cast<double>(parent.capacity()) * 7) / (1024.0 * 1024.0);
  };
  auto finish = [&](DeliverySearch::Status s, std::uint32_t goal) {
    out.status = s;
    if (s == DeliverySearch::Status::Delivered) {
      for (std::uint32_t i = goal; i != 0; i = parent[i]) out.plan.push_back(static_cast<Direction>(move[i]));
      std::reverse(out.plan.begin(), out.plan.end());
    }
    out.seconds = deadline.elapsed();
    out.memory_mb = std::max(out.memory_mb, memory_mb());
    return out;
  };

  if (world.is_target(start[0])) return finish(DeliverySearch::Status::Delivered, 0);

  std::vector<std::int32_t> cur, next;
  for (std::uint32_t head = 0; head < parent.size(); ++head) {
    if (limits.max_nodes && out.expanded >= limits.max_nodes) {
      out.limit = "nodes";
      return finish(DeliverySearch::Status::LimitReached, 0);
    }
    if ((out.expanded & 1023) == 0) {
      if (deadline.expired()) {
        out.limit = "seconds";
        return finish(DeliverySearch::Status::LimitReached, 0);
      }
      out.memory_mb = std::max(out.memory_mb, memory_mb());
      if (limits.max_memory_mb && out.memory_mb > static_cast<double>(limits.max_memory_mb)) {
        out.limit = "memory";
        return finish(DeliverySearch::Status::LimitReached, 0);
      }
    }
    if (limits.max_horizon && depth[head] >= limits.max_horizon) continue;
    ++out.expanded;
    cur.assign(store.at(head), store.at(head) + start.size());
    for (auto d : dirs) {
      // Maximal moves are idempotent: repeating the last command changes nothing.
      if (static_cast<std::uint8_t>(d) == move[head]) continue;
      next = cur;
      swarm.apply(next, d);
      const auto [id, fresh] = store.insert(next.data());
      if (!fresh) continue;
      parent.push_back(head);
      move.push_back(static_cast<std::uint8_t>(d));
      depth.push_back(static_cast<std::uint16_t>(std::min<int>(depth[head] + 1, 65535)));
      ++out.configurations;
      if (world.is_target(next[0])) return finish(DeliverySearch::Status::Delivered, id);
      if (id >= 0xfffffff0u) {
        out.limit = "memory";
        return finish(DeliverySearch::Status::LimitReached, 0);
      }
    }
  }
  return finish(DeliverySearch::Status::Undeliverable, 0);
}

}  // namespace tilt::reductions
