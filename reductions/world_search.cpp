#include "reductions/world_search.hpp"

#include <algorithm>
#include <stdexcept>
#include <unordered_set>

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

// Configurations live in one flat arena of fixed stride; the hash set holds indices.
struct Arena {
  std::size_t stride = 0;
  std::vector<std::int32_t> data;
  const std::int32_t* at(std::uint32_t i) const { return data.data() + std::size_t{i} * stride; }
};

struct KeyHash {
  const Arena* arena;
  std::size_t operator()(std::uint32_t i) const {
    const auto* p = arena->at(i);
    std::uint64_t h = 0x9e3779b97f4a7c15ull;
    for (std::size_t k = 0; k < arena->stride; ++k) {
      h ^= static_cast<std::uint32_t>(p[k]) + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
      h *= 0xff51afd7ed558ccdull;
    }
    return static_cast<std::size_t>(h ^ (h >> 29));
  }
};

struct KeyEq {
  const Arena* arena;
  bool operator()(std::uint32_t a, std::uint32_t b) const {
    return std::equal(arena->at(a), arena->at(a) + arena->stride, arena->at(b));
  }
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
  std::sort(start.begin() + 1, start.end());

  Arena arena;
  arena.stride = start.size();
  arena.data = start;
  // One extra slot at the end is the probe for lookups.
  std::vector<std::uint32_t> parent{0};
  std::vector<std::uint8_t> move{0};
  std::vector<std::uint16_t> depth{0};
  std::unordered_set<std::uint32_t, KeyHash, KeyEq> seen(1024, KeyHash{&arena}, KeyEq{&arena});
  seen.insert(0);
  out.configurations = 1;

  auto memory_mb = [&] {
    const double bytes = static_cast<double>(arena.data.capacity()) * 4 + static_cast<double>(parent.capacity()) * 7 +
                         static_cast<double>(seen.size()) * 24 + static_cast<double>(seen.bucket_count()) * 8;
    return bytes / (1024.0 * 1024.0);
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
    cur.assign(arena.at(head), arena.at(head) + arena.stride);
    for (auto d : dirs) {
      next = cur;
      swarm.apply(next, d);
      std::sort(next.begin() + 1, next.end());
      const auto id = static_cast<std::uint32_t>(parent.size());
      arena.data.insert(arena.data.end(), next.begin(), next.end());
      if (!seen.insert(id).second) {
        arena.data.resize(arena.data.size() - arena.stride);
        continue;
      }
      parent.push_back(head);
      move.push_back(static_cast<std::uint8_t>(d));
      depth.push_back(static_cast<std::uint16_t>(std::min<int>(depth[head] + 1, 65535)));
      ++out.configurations;
      if (world.is_target(next[0])) return finish(DeliverySearch::Status::Delivered, id);
      if (id == 0xffffffffu) {
        out.limit = "memory";
        return finish(DeliverySearch::Status::LimitReached, 0);
      }
    }
  }
  return finish(DeliverySearch::Status::Undeliverable, 0);
}

}  // namespace tilt::reductions
