#pragma once
// The global commands. 2D worlds use u d l r; 3D worlds add f (z-1) and b (z+1).
#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace tilt {

/// One global command: every particle is pushed this way.
enum class Direction : std::uint8_t { Up = 0, Down = 1, Left = 2, Right = 3, Front = 4, Back = 5 };

/// All six directions in letter order u d l r f b; a 2D world uses the first four.
inline constexpr std::array<Direction, 6> all_directions = {
    Direction::Up, Direction::Down, Direction::Left, Direction::Right, Direction::Front, Direction::Back};

/// The move letter of a direction (u d l r f b).
constexpr char to_letter(Direction d) { return "udlrfb"[static_cast<int>(d)]; }

/// The direction of a move letter, or nothing for any other character.
constexpr std::optional<Direction> from_letter(char c) {
  switch (c) {
    case 'u': return Direction::Up;
    case 'd': return Direction::Down;
    case 'l': return Direction::Left;
    case 'r': return Direction::Right;
    case 'f': return Direction::Front;
    case 'b': return Direction::Back;
    default: return std::nullopt;
  }
}

/// The opposite command.
constexpr Direction opposite(Direction d) { return static_cast<Direction>(static_cast<int>(d) ^ 1); }

/// (dx, dy, dz) of a direction.
constexpr std::array<int, 3> delta(Direction d) {
  switch (d) {
    case Direction::Up: return {0, -1, 0};
    case Direction::Down: return {0, 1, 0};
    case Direction::Left: return {-1, 0, 0};
    case Direction::Right: return {1, 0, 0};
    case Direction::Front: return {0, 0, -1};
    case Direction::Back: return {0, 0, 1};
  }
  return {0, 0, 0};
}

/// A plan: a sequence of commands.
using Plan = std::vector<Direction>;

/// The plan as a string of move letters.
std::string to_string(const Plan& plan);

/// Parses a string of move letters; `dimensions` (2 or 3) limits the alphabet.
/// Whitespace is ignored. Throws InputError("<moves>", 1, col, ...) on a bad letter.
Plan parse_plan(std::string_view letters, int dimensions, const std::string& source = "<moves>");

}  // namespace tilt
