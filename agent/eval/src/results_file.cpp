#include "haif/eval/results_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>

#include "haif/core/error.hpp"
#include "haif/core/files.hpp"

namespace haif::eval {
namespace {

struct Parsed {
  std::vector<nlohmann::json> episodes;
  std::size_t complete_bytes = 0;  // up to and including the last newline
};

Parsed parse(const std::string& path, const std::string& text) {
  Parsed parsed;
  const auto last_newline = text.rfind('\n');
  parsed.complete_bytes = last_newline == std::string::npos ? 0 : last_newline + 1;
  std::set<std::string> keys;
  std::size_t begin = 0;
  int line_number = 0;
  while (begin < parsed.complete_bytes) {
    const std::size_t end = text.find('\n', begin);
    ++line_number;
    const std::string line = text.substr(begin, end - begin);
    begin = end + 1;
    if (line.empty()) continue;
    nlohmann::json episode = nlohmann::json::parse(line, nullptr, false);
    if (episode.is_discarded() || !episode.is_object() || !episode.contains("key") || !episode["key"].is_string()) {
      throw FormatError(path + ":" + std::to_string(line_number) + ": not an episode record (a JSON object with a \"key\")");
    }
    if (!keys.insert(episode["key"].get<std::string>()).second) {
      throw FormatError(path + ":" + std::to_string(line_number) + ": episode " + episode["key"].get<std::string>() + " appears twice");
    }
    parsed.episodes.push_back(std::move(episode));
  }
  return parsed;
}

}  // namespace

ResultsFile::ResultsFile(std::string path) : path_(std::move(path)) {
  std::string text;
  if (std::filesystem::exists(path_)) text = read_file(path_);
  const Parsed parsed = parse(path_, text);
  for (const auto& e : parsed.episodes) keys_.insert(e["key"].get<std::string>());
  if (parsed.complete_bytes != text.size()) {
    // A run killed mid-write: the tail is an unfinished line, whose episode will be run again.
    write_file_atomic(path_, text.substr(0, parsed.complete_bytes));
    dropped_partial_ = true;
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
  std::sort(parsed.episodes.begin(), parsed.episodes.end(),
            [](const nlohmann::json& a, const nlohmann::json& b) { return a["key"].get<std::string>() < b["key"].get<std::string>(); });
  return std::move(parsed.episodes);
}

}  // namespace haif::eval
