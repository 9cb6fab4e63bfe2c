// `switchopt report DIR --render`: one recorded sequence re-executed attempt by attempt (each in the scene
// file it planned in, kept in DIR/scenes/) and rendered as one filmstrip: a row per attempt, with the grasp
// (end of the close), the carried object (end of the swing; end of the hold when it was not held) and the
// scene the attempt left; an attempt that was not executed shows its scene and why.
#pragma once

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "render/trial_figures.h"
#include "sim/world.h"

namespace switchopt {

// A record's "trajectory" (arrays of kDof joint values); std::runtime_error for a waypoint of another size.
std::vector<JointVector> RecordedTrajectory(const nlohmann::json& trajectory);

// The sequence keys recorded in DIR, sorted.
std::vector<std::string> RecordedSequences(const std::string& dir);

// Writes DIR/sequence_<key, '/' as '_'>.png and returns its path. UsageError for a key DIR does not hold;
// std::runtime_error when a scene file is missing or rendering fails.
std::string RenderSequence(const std::string& dir, const std::string& key, const render::FilmstripOptions& options);

}  // namespace switchopt
