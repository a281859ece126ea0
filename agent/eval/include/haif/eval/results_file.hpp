#pragma once
// The append-only episodes.jsonl of a run folder: one JSON object per finished episode, each
// written with a single write() and flushed, so a killed run leaves at most one partial last
// line. Opening the file drops such a line and any exact repeat of an earlier record (what two
// unlocked writers used to leave; the decision times, wall clock, may differ), rewriting the file
// atomically, and collects the keys already there, so that a rerun skips them and never writes
// an episode twice.
#include <mutex>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace haif::eval {

class ResultsFile {
 public:
  // Creates the file when missing. Throws FormatError for a complete line that is not a JSON
  // object with a "key", or for a key that appears twice with different results (naming both
  // lines); warns (one line) when it drops repeated records.
  explicit ResultsFile(std::string path);
  ~ResultsFile();
  ResultsFile(const ResultsFile&) = delete;
  ResultsFile& operator=(const ResultsFile&) = delete;

  bool contains(const std::string& key) const;
  // Thread-safe. Throws Error when the write fails.
  void append(const nlohmann::json& episode);
  const std::string& path() const { return path_; }
  bool dropped_partial_line() const { return dropped_partial_; }
  int dropped_duplicates() const { return dropped_duplicates_; }

 private:
  std::string path_;
  int fd_ = -1;
  std::set<std::string> keys_;
  bool dropped_partial_ = false;
  int dropped_duplicates_ = 0;
  mutable std::mutex mutex_;
};

// Every episode of a file, sorted by key (partial last line and repeated records ignored, with a
// one-line warning for the repeats; the file is left as it is). Throws FormatError as above.
std::vector<nlohmann::json> read_episodes(const std::string& path);

}  // namespace haif::eval
