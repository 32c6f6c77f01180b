#pragma once
// The shared words of the JSON vocabulary (docs/json.md): the model, a plan with its length
// and validation, an Outcome's stop reason, bounds, counters, memory and seconds, cells.
// Every command and the Python package build their answers from these, so the same thing
// has the same name and type everywhere.
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "tilt/core/direction.hpp"
#include "tilt/core/model.hpp"
#include "tilt/core/outcome.hpp"
#include "tilt/core/slip.hpp"
#include "tilt/core/world.hpp"

namespace tilt {

/// Seconds as printed everywhere: fixed, six decimals ("0.000775", "12.500000").
std::string format_seconds(double seconds);
/// Seconds rounded to microseconds, as a JSON number.
double rounded_seconds(double seconds);

/// [x, y] or [x, y, z] for a grid index.
nlohmann::json cell_json(const World& w, std::int32_t i);
/// `model` ("discrete"/"maximal"), `particles` ("small"/"large"), `sticky` (bool).
void model_json(nlohmann::json& j, const Model& model, bool sticky);
/// `plan` (string or null), `length` (integer or null), `verified` (bool when there is a
/// plan, null when there is none).
void plan_json(nlohmann::json& j, const std::optional<Plan>& plan, std::optional<bool> verified);
/// `stop_reason`, `lower_bound`, `lower_bound_method`, `upper_bounds` ([{length,
/// algorithm}]), `nodes_expanded`, `nodes_generated`, `peak_memory_mb`, `seconds`, `note`.
void outcome_json(nlohmann::json& j, const Outcome& o);
/// A slip estimate (`simulate --slip`, `collect --evaluate-slip`): `p`, `trials`, `seed`,
/// `collected`, `probability`, `interval` ([low, high]), `mean_lost`, `mean_unique`.
nlohmann::json slip_json(const SlipStats& s);

}  // namespace tilt
