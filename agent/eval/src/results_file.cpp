#include "haif/eval/results_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <map>

#include <spdlog/spdlog.h>

#include "haif/core/error.hpp"
#include "haif/core/files.hpp"

namespace haif::eval {
namespace {

struct Parsed {
  std::vector<nlohmann::json> episodes;
  std::size_t complete_bytes = 0;  // up to and including the last newline
  std::string kept_text;           // the complete lines without the dropped duplicates
  int duplicates = 0;              // exact repeats of an earlier record, dropped
  int first_duplicate_line = 0;
};

// Two writers on one folder (before folders were locked) ran the same episodes: their records
// agree but for the decision times, which are wall clock.
bool same_episode(nlohmann::json a, nlohmann::json b) {
  for (const char* field : {"decision_ms_median", "decision_ms_p95"}) {
    a.erase(field);
    b.erase(field);
  }
  return a == b;
}

void warn_duplicates(const std::string& path, const Parsed& parsed, const char* action) {
  if (parsed.duplicates == 0) return;
  spdlog::warn("{}: dropped {} duplicate episode record(s), the first at line {} (the same episode recorded twice; {})", path,
               parsed.duplicates, parsed.first_duplicate_line, action);
}

// The fields the summary, the timing summary and the report read, with the types they read them
// as: a hand-edited or foreign line fails here with its line number, not deep in a summary.
void check_episode_fields(const nlohmann::json& e, const std::string& where) {
  auto fail = [&](const char* field, const char* what) { throw FormatError(where + ": episode field '" + field + "' " + what); };
  auto is_number = [](const nlohmann::json& v) { return v.is_number(); };
  for (const char* field : {"agent", "config", "suite"}) {
    if (!e.contains(field) || !e[field].is_string()) fail(field, "must be a string");
  }
  for (const char* field : {"success", "all_rooms_entered", "exploration_all_rooms_entered"}) {
    if (e.contains(field) && !e[field].is_boolean()) fail(field, "must be true or false");
  }
  for (const char* field : {"steps", "coverage", "localisation"}) {
    if (e.contains(field) && !is_number(e[field])) fail(field, "must be a number");
  }
  for (const char* field : {"steps_over_oracle", "oracle_steps", "steps_to_90"}) {
    if (e.contains(field) && !is_number(e[field]) && !e[field].is_null()) fail(field, "must be a number or null");
  }
  if (e.contains("failure") && !e["failure"].is_string() && !e["failure"].is_null()) fail("failure", "must be a string or null");
  if (e.value("success", false)) {
    if (!e.contains("steps")) fail("steps", "is required for a success");
    if (!e.contains("steps_over_oracle")) fail("steps_over_oracle", "is required for a success");
  }
  if (e.contains("mechanisms")) {
    if (!e["mechanisms"].is_object()) fail("mechanisms", "must be an object of counts");
    for (const auto& item : e["mechanisms"].items()) {
      if (!is_number(item.value())) fail("mechanisms", "must be an object of counts");
    }
  }
  if (e.contains("coverage_curve")) {
    const auto& curve = e["coverage_curve"];
    if (!curve.is_array() || curve.empty()) fail("coverage_curve", "must be a non-empty list of numbers");
    for (const auto& x : curve) {
      if (!is_number(x)) fail("coverage_curve", "must be a non-empty list of numbers");
    }
    // The curve's length comes from these two: bounded, so a corrupt line cannot ask for gigabytes.
    if (!e.contains("curve_stride") || !e["curve_stride"].is_number_integer() || e["curve_stride"].get<std::int64_t>() < 1 ||
        e["curve_stride"].get<std::int64_t>() > 1000000) {
      fail("curve_stride", "must be an integer in 1..1000000 beside a coverage curve");
    }
    if (!e.contains("budget") || !e["budget"].is_number_integer() || e["budget"].get<std::int64_t>() < 0 || e["budget"].get<std::int64_t>() > 10000000) {
      fail("budget", "must be an integer in 0..10000000 beside a coverage curve");
    }
  }
  if (e.contains("decision_ms_median")) {
    for (const char* field : {"decision_ms_median", "decision_ms_p95"}) {
      if (!e.contains(field) || !is_number(e[field])) fail(field, "must be a number");
    }
  }
}

Parsed parse(const std::string& path, const std::string& text) {
  Parsed parsed;
  const auto last_newline = text.rfind('\n');
  parsed.complete_bytes = last_newline == std::string::npos ? 0 : last_newline + 1;
  std::map<std::string, std::pair<std::size_t, int>> seen;  // key -> (index in episodes, line)
  std::vector<int> line_numbers;
  std::size_t begin = 0;
  int line_number = 0;
  while (begin < parsed.complete_bytes) {
    const std::size_t end = text.find('\n', begin);
    ++line_number;
    const std::string line = text.substr(begin, end - begin);
    begin = end + 1;
    if (line.empty()) {
      parsed.kept_text += "\n";
      continue;
    }
    nlohmann::json episode = nlohmann::json::parse(line, nullptr, false);
    if (episode.is_discarded() || !episode.is_object() || !episode.contains("key") || !episode["key"].is_string()) {
      throw FormatError(path + ":" + std::to_string(line_number) + ": not an episode record (a JSON object with a \"key\")");
    }
    const std::string key = episode["key"].get<std::string>();
    const auto earlier = seen.find(key);
    if (earlier != seen.end()) {
      if (!same_episode(parsed.episodes[earlier->second.first], episode)) {
        throw FormatError(path + ":" + std::to_string(line_number) + ": episode " + key + " appears twice with different results (lines " +
                          std::to_string(earlier->second.second) + " and " + std::to_string(line_number) + ")");
      }
      if (parsed.duplicates++ == 0) parsed.first_duplicate_line = line_number;
      continue;
    }
    seen.emplace(key, std::make_pair(parsed.episodes.size(), line_number));
    parsed.kept_text += line + "\n";
    parsed.episodes.push_back(std::move(episode));
    line_numbers.push_back(line_number);
  }
  // After the whole file, so that a broken or repeated line is reported as such first.
  for (std::size_t i = 0; i < parsed.episodes.size(); ++i) check_episode_fields(parsed.episodes[i], path + ":" + std::to_string(line_numbers[i]));
  return parsed;
}

}  // namespace

ResultsFile::ResultsFile(std::string path) : path_(std::move(path)) {
  std::string text;
  if (std::filesystem::exists(path_)) text = read_file(path_);
  const Parsed parsed = parse(path_, text);
  for (const auto& e : parsed.episodes) keys_.insert(e["key"].get<std::string>());
  dropped_partial_ = parsed.complete_bytes != text.size();
  dropped_duplicates_ = parsed.duplicates;
  if (dropped_partial_ || dropped_duplicates_ > 0) {
    // A run killed mid-write leaves an unfinished line, whose episode will be run again.
    warn_duplicates(path_, parsed, "the file is rewritten without them");
    write_file_atomic(path_, parsed.kept_text);
  }
  fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd_ < 0) throw Error(path_ + ": cannot open for appending: " + std::strerror(errno));
}

ResultsFile::~ResultsFile() {
  if (fd_ >= 0) ::close(fd_);
}

bool ResultsFile::contains(const std::string& key) const {
  std::lock_guard<std::mutex> lock(mutex_);
  return keys_.count(key) != 0;
}

void ResultsFile::append(const nlohmann::json& episode) {
  const std::string key = episode.at("key").get<std::string>();
  const std::string line = episode.dump() + "\n";
  std::lock_guard<std::mutex> lock(mutex_);
  if (!keys_.insert(key).second) throw Error(path_ + ": episode " + key + " is already recorded");
  std::size_t written = 0;
  while (written < line.size()) {
    const ssize_t n = ::write(fd_, line.data() + written, line.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw Error(path_ + ": write failed: " + std::strerror(errno));
    written += static_cast<std::size_t>(n);
  }
}

std::vector<nlohmann::json> read_episodes(const std::string& path) {
  if (!std::filesystem::exists(path)) throw FormatError(path + ": no such results file");
  Parsed parsed = parse(path, read_file(path));
  warn_duplicates(path, parsed, "rerunning the evaluation rewrites the file without them");
  std::sort(parsed.episodes.begin(), parsed.episodes.end(),
            [](const nlohmann::json& a, const nlohmann::json& b) { return a["key"].get<std::string>() < b["key"].get<std::string>(); });
  return std::move(parsed.episodes);
}

}  // namespace haif::eval
