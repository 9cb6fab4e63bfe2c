// `switchopt sequence --replay DIR`: the physics of every recorded, planned attempt of a sequence folder
// executed again (sim/pick_and_place.h) from its recorded trajectory, in the scene file it planned in (kept
// in DIR/scenes/), with the physics flags of this run; no planning. It shows what a change of the physics
// does to the executions that were planned, one attempt at a time (later attempts of a sequence would plan
// in the scene the changed execution leaves, which a replay does not follow: a full rerun measures that).
#pragma once

#include <string>

#include "sim/pick_and_place.h"

namespace switchopt {

struct ReplayCounts {
  int attempts = 0;        // planned attempts replayed
  int skipped = 0;         // planned attempts whose scene no longer loads (named on stderr)
  int grasped_before = 0, grasped_now = 0;
  int placed_before = 0, placed_now = 0;
  int changed = 0;         // attempts whose (grasped, placed) differs from the record
};

// Replays the attempts of DIR (only those whose key starts with one of the comma-separated key_prefix; all for ""), `jobs` at once; prints one
// line per attempt to stdout (key, object, recorded and new outcome, new failure) and returns the counts.
ReplayCounts ReplaySequenceFolder(const std::string& dir, const std::string& key_prefix, const PickAndPlaceOptions& pick,
                                  int jobs);

}  // namespace switchopt
