// The flags shared by `switchopt trial` and `switchopt bench`: every value of TrialOptions the paper
// leaves open (and every paper parameter) is overridable from the command line, with its default shown
// by `switchopt help trial`.
#pragma once

#include <string>

#include "planner/trial_options.h"
#include "tools/flags.h"

namespace switchopt {

// Reads the solver/problem/SwitchOpt flags into `options` (scene, object, method, seed are not read here).
void ReadTrialTuningFlags(Flags& flags, TrialOptions* options);
// One line per flag, for help texts.
std::string TrialTuningFlagsHelp();

}  // namespace switchopt
