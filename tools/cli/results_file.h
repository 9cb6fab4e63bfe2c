// DIR/results.jsonl: one JSON object per finished trial, one per line, append-only.
//
// Writers (the threads of one bench, or many `bench --one` processes of GNU parallel or a Slurm array)
// append whole lines under a mutex and an flock, each flushed and fsync'd before the next trial is
// counted as done, so kill -9 loses at most the line being written. A torn last line is tolerated:
// readers skip lines that are not complete JSON objects (with a warning), and the next append first ends
// the torn line so it cannot swallow the next good one.
#pragma once

#include <nlohmann/json.hpp>

#include <functional>
#include <mutex>
#include <string>

namespace switchopt {

std::string ResultsPath(const std::string& dir);  // dir + "/results.jsonl"

class ResultsWriter {
 public:
  explicit ResultsWriter(const std::string& path);  // creates the file if needed; throws std::runtime_error
  ~ResultsWriter();
  ResultsWriter(const ResultsWriter&) = delete;
  ResultsWriter& operator=(const ResultsWriter&) = delete;
  // Appends j.dump() + "\n" durably; safe to call from several threads and processes.
  void Append(const nlohmann::json& j);
  // The same, unless the file already holds a line for `key` (checked under the lock): concurrent
  // `bench --one` runs of one key record it once. Returns whether it appended.
  bool AppendUnlessRecorded(const nlohmann::json& j, const std::string& key);

 private:
  bool AppendLocked(const std::string& line_text, const std::string* unless_key);

  std::string path_;
  int fd_ = -1;
  std::mutex mutex_;
};

// The one definition of a complete record, shared by bench (a key it need not rerun) and report (a trial
// it counts): a JSON object with a string "key" that TrialResultFromJson accepts, or, for a line with
// "protocol": "sequence" (`switchopt sequence`), SequenceAttemptFromJson (tools/cli/sequence_attempt.h). Anything else (a torn
// write, a line cut to a few fields) is skipped by both, so a rerun of bench repairs it.
bool IsCompleteRecord(const nlohmann::json& j);

// Calls visit(line_json, line_number) for every complete record of `path`; skips the other lines, with
// a warning on stderr for each unless `warn` is false. A missing file has no lines; one that is not a
// regular file (a folder, a FIFO) is InputError. Returns the number of skipped lines.
int ForEachResult(const std::string& path, const std::function<void(const nlohmann::json&, int)>& visit,
                  bool warn = true);

// The first complete record of `path` into *line; false when there is none. Reads no further than it.
bool FirstResult(const std::string& path, nlohmann::json* line);

// Whether `path` holds a complete record for `key`; if it does and `line` is not null, *line gets it.
// Parses only lines that mention the key, so it stays cheap on a large file (one call per `bench --one`).
bool FindResult(const std::string& path, const std::string& key, nlohmann::json* line);

}  // namespace switchopt
