#include "tools/cli/results_file.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>

#include "models/input_error.h"
#include "planner/trial_data/trial_result_json.h"
#include "tools/cli/sequence_attempt.h"

namespace switchopt {
namespace {

using nlohmann::json;

std::runtime_error SystemError(const std::string& what, const std::string& path) {
  return std::runtime_error(what + " '" + path + "': " + std::strerror(errno));
}

// True when the file is empty or its last byte is '\n', i.e. the previous writer finished its line.
bool EndsWithNewline(int fd) {
  struct stat st {};
  if (fstat(fd, &st) != 0 || st.st_size == 0) return true;
  char last = '\n';
  return pread(fd, &last, 1, st.st_size - 1) != 1 || last == '\n';
}

void WriteAll(int fd, const std::string& text, const std::string& path) {
  for (size_t done = 0; done < text.size();) {
    const ssize_t n = write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw SystemError("cannot append to", path);
    done += static_cast<size_t>(n);
  }
}

// The parsed line if it is a complete record (IsCompleteRecord), else a discarded value.
json ParseLine(const std::string& line) {
  json j = json::parse(line, nullptr, false);
  if (j.is_discarded() || !IsCompleteRecord(j)) return json(json::value_t::discarded);
  return j;
}

// Results files are read line by line: a folder reads as empty and a FIFO blocks, so both are refused.
void CheckReadable(const std::string& path) {
  struct stat st {};
  if (stat(path.c_str(), &st) != 0) return;  // missing: no lines
  if (!S_ISREG(st.st_mode)) throw InputError("'" + path + "' is not a regular file (a results file is one JSON line per trial)");
}

}  // namespace

std::string ResultsPath(const std::string& dir) { return dir + "/results.jsonl"; }

ResultsWriter::ResultsWriter(const std::string& path) : path_(path) {
  fd_ = open(path.c_str(), O_RDWR | O_APPEND | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw SystemError("cannot open", path);
}

ResultsWriter::~ResultsWriter() {
  if (fd_ >= 0) close(fd_);
}

void ResultsWriter::Append(const json& j) { AppendLocked(j.dump() + "\n", nullptr); }

bool ResultsWriter::AppendUnlessRecorded(const json& j, const std::string& key) {
  return AppendLocked(j.dump() + "\n", &key);
}

bool ResultsWriter::AppendLocked(const std::string& line_text, const std::string* unless_key) {
  std::string line = line_text;
  std::lock_guard<std::mutex> lock(mutex_);  // flock is per open file, so threads need the mutex too
  if (flock(fd_, LOCK_EX) != 0) throw SystemError("cannot lock", path_);
  bool appended = false;
  try {
    if (!unless_key || !FindResult(path_, *unless_key, nullptr)) {
      if (!EndsWithNewline(fd_)) line.insert(line.begin(), '\n');  // end a torn line left by a killed writer
      WriteAll(fd_, line, path_);
      if (fsync(fd_) != 0) throw SystemError("cannot fsync", path_);
      appended = true;
    }
  } catch (...) {
    flock(fd_, LOCK_UN);
    throw;
  }
  flock(fd_, LOCK_UN);
  return appended;
}

bool IsCompleteRecord(const json& j) {
  if (!j.is_object() || !j.contains("key") || !j["key"].is_string()) return false;
  try {
    // The two kinds of record: a sequence attempt (`switchopt sequence`) or a trial's result.
    if (j.contains("protocol") && j["protocol"] == "sequence")
      SequenceAttemptFromJson(j);
    else
      TrialResultFromJson(j);
  } catch (const std::exception&) {
    return false;
  }
  return true;
}

int ForEachResult(const std::string& path, const std::function<void(const json&, int)>& visit, bool warn) {
  CheckReadable(path);
  std::ifstream in(path);
  int skipped = 0, number = 0;
  for (std::string line; std::getline(in, line);) {
    ++number;
    if (line.empty()) continue;  // the newline that ended a torn line
    const json j = ParseLine(line);
    if (j.is_discarded()) {
      if (warn)
        std::fprintf(stderr, "warning: %s line %d is not a complete result (torn write?); skipped, its trial will rerun\n",
                   path.c_str(), number);
      ++skipped;
      continue;
    }
    visit(j, number);
  }
  return skipped;
}

bool FirstResult(const std::string& path, json* line_out) {
  CheckReadable(path);
  std::ifstream in(path);
  for (std::string line; std::getline(in, line);) {
    if (line.empty()) continue;
    json j = ParseLine(line);
    if (j.is_discarded()) continue;
    *line_out = std::move(j);
    return true;
  }
  return false;
}

bool FindResult(const std::string& path, const std::string& key, json* line_out) {
  CheckReadable(path);
  std::ifstream in(path);
  const std::string needle = "\"key\":" + json(key).dump();
  for (std::string line; std::getline(in, line);) {
    if (line.find(needle) == std::string::npos) continue;
    const json j = ParseLine(line);
    if (j.is_discarded() || j["key"] != key) continue;
    if (line_out) *line_out = j;
    return true;
  }
  return false;
}

}  // namespace switchopt
