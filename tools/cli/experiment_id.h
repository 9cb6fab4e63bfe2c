// ExperimentId: what produced the results in one bench folder, so a folder never silently mixes trials of
// other code, other data or other tuning.
//
// Every results line carries "tuning", "code_version" and "data_fingerprint". DIR/experiment.json holds the
// identity of the folder's first writer, created atomically, so that `bench --one` (run by the thousand
// under GNU parallel or Slurm) can check it without reading the whole results file.
#pragma once

#include <nlohmann/json.hpp>

#include <string>

namespace switchopt {

struct ExperimentId {
  std::string tuning;            // the tuning flags as given (see cmd_bench.cc)
  std::string code_version;      // CodeVersion()
  std::string data_fingerprint;  // DataFingerprint()
  std::string inputs;            // the scene and grasp files' names and hashes (BenchInputs::Identity), "" = none
};

// "urdf <16 hex> scenes <16 hex>": hashes of the URDF and of every shipped scene file (name and bytes)
// under DataDirectory().
std::string DataFingerprint();

// This binary's identity with the given tuning flags and input files.
ExperimentId CurrentExperiment(const std::string& tuning, const std::string& inputs);

// Writes the fields into a results line ("inputs" only when there are input files).
void StampLine(const ExperimentId& id, nlohmann::json* line);

// "" when `line` (a results line or experiment.json) has the identity `id`, else a one-line reason.
// Other code or data is accepted when `allow_mixed_code`; other tuning or input files never are.
std::string IdentityMismatch(const nlohmann::json& line, const ExperimentId& id, bool allow_mixed_code);

// What to do about a mismatch `why` (from IdentityMismatch): "; use another --out[ or --allow-mixed-code]".
std::string MismatchAdvice(const std::string& why);

// Creates DIR/experiment.json for `id` if absent (atomically: one of many concurrent writers wins), else
// checks `id` against it. Throws UsageError (exit 2) on a mismatch; std::runtime_error on I/O errors.
void ClaimExperimentFolder(const std::string& dir, const ExperimentId& id, bool allow_mixed_code);

}  // namespace switchopt
