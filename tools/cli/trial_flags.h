// The flags shared by `switchopt trial` and `switchopt bench`: every value of TrialOptions the paper
// leaves open (and every paper parameter) is overridable from the command line, with its default shown
// by `switchopt help trial`.
#pragma once

#include <string>

#include "planner/strategy/trial_options.h"
#include "tools/cli/flags.h"

namespace switchopt {

// Reads the solver/problem/SwitchOpt flags into `options` (scene, object, method, seed are not read here).
void ReadTrialTuningFlags(Flags& flags, TrialOptions* options);
// The scene of a trial: --scene ID (a shipped scene) or --scene-file PATH (the user's own MJCF, which
// makes options->scene kSceneFromFile); both at once is a usage error. Without either, options->scene
// keeps its value unless `required`.
void ReadSceneFlags(Flags& flags, TrialOptions* options, bool required);
// The grasp file of a trial of options->object: --grasp-file PATH, or --grasp-dir DIR (DIR/<object>.json);
// both at once is a usage error. Without either the candidates are generated.
void ReadGraspFileFlags(Flags& flags, TrialOptions* options);
// One line per flag, for help texts.
std::string TrialTuningFlagsHelp();

}  // namespace switchopt
