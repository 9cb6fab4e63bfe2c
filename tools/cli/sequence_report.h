// The report of a `switchopt sequence` folder: SceneReplica's outcome columns per (method, order) (planning,
// grasp and pick-and-place successes out of 5 x the scenes run, i.e. out of 100 for all 20 scenes; disturbed
// objects; planning time) and, beside them, the published numbers (shared facts scenereplica_all20.md §3),
// labelled by where they were measured: a real Fetch with perception, or PyBullet with ground-truth poses
// (GTO, OMG-Planner). Neither is like-for-like with a TIAGo++ in MuJoCo planning on known poses.
#pragma once

#include <set>
#include <string>
#include <vector>

#include "tools/cli/sequence_attempt.h"

namespace switchopt {

struct SequenceResults {
  std::vector<SequenceAttempt> attempts;
  int skipped_lines = 0;
  std::set<std::string> tunings, code_versions;
};

// Whether DIR/results.jsonl holds sequence attempts (its first complete line says protocol "sequence").
bool IsSequenceFolder(const std::string& dir);
SequenceResults ReadSequenceResults(const std::string& results_path);

// Sequences whose recorded positions are not 1..N for their scene's order (N = 5 for SceneReplica's scenes;
// a scene file's sequences are not checked), as "key (k of N)".
std::vector<std::string> IncompleteSequences(const SequenceResults& results);

// DIR/sequence_table.md's text: our table, then the published one.
std::string SequenceTableMarkdown(const SequenceResults& results);

}  // namespace switchopt
