#include "haif/core/config.hpp"

#include <algorithm>
#include <fstream>
#include <limits>
#include <sstream>

#include "haif/core/error.hpp"

namespace haif {
namespace {

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

const char* type_name(const nlohmann::json& value) { return value.type_name(); }

}  // namespace

ConfigReader::ConfigReader(const nlohmann::json& object, std::string where)
    : object_(object), where_(std::move(where)) {
  if (!object_.is_object()) {
    throw ConfigError(where_ + ": expected a JSON object, got " + type_name(object_));
  }
}

std::string ConfigReader::path(const char* key) const {
  return where_.empty() ? std::string(key) : where_ + "." + key;
}

bool ConfigReader::has(const char* key) const { return object_.contains(key); }

const nlohmann::json* ConfigReader::find(const char* key) {
  consumed_.insert(key);
  auto it = object_.find(key);
  return it == object_.end() ? nullptr : &*it;
}

void ConfigReader::read(const char* key, bool& value) {
  if (const auto* v = find(key)) {
    if (!v->is_boolean()) throw ConfigError(path(key) + ": expected true or false, got " + v->dump());
    value = v->get<bool>();
  }
}

void ConfigReader::read(const char* key, std::int64_t& value) {
  if (const auto* v = find(key)) {
    if (!v->is_number_integer()) throw ConfigError(path(key) + ": expected an integer, got " + v->dump());
    if (v->is_number_unsigned() && v->get<std::uint64_t>() > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max())) {
      throw ConfigError(path(key) + ": integer too large: " + v->dump());
    }
    value = v->get<std::int64_t>();
  }
}

void ConfigReader::read(const char* key, int& value) {
  std::int64_t wide = value;
  read(key, wide);
  if (wide < std::numeric_limits<int>::min() || wide > std::numeric_limits<int>::max()) {
    throw ConfigError(path(key) + ": integer out of range: " + std::to_string(wide));
  }
  value = static_cast<int>(wide);
}

void ConfigReader::read(const char* key, std::uint64_t& value) {
  if (const auto* v = find(key)) {
    if (!v->is_number_integer() || (v->is_number_integer() && !v->is_number_unsigned() && v->get<std::int64_t>() < 0)) {
      throw ConfigError(path(key) + ": expected a non-negative integer, got " + v->dump());
    }
    value = v->get<std::uint64_t>();
  }
}

void ConfigReader::read(const char* key, double& value) {
  if (const auto* v = find(key)) {
    if (!v->is_number()) throw ConfigError(path(key) + ": expected a number, got " + v->dump());
    value = v->get<double>();
  }
}

void ConfigReader::read(const char* key, std::string& value) {
  if (const auto* v = find(key)) {
    if (!v->is_string()) throw ConfigError(path(key) + ": expected a string, got " + v->dump());
    value = v->get<std::string>();
  }
}

void ConfigReader::read(const char* key, std::vector<std::string>& value) {
  if (const auto* v = find(key)) {
    if (!v->is_array()) throw ConfigError(path(key) + ": expected an array of strings, got " + v->dump());
    std::vector<std::string> out;
    for (const auto& item : *v) {
      if (!item.is_string()) throw ConfigError(path(key) + ": expected an array of strings, got " + v->dump());
      out.push_back(item.get<std::string>());
    }
    value = std::move(out);
  }
}

void ConfigReader::read(const char* key, std::vector<int>& value) {
  if (const auto* v = find(key)) {
    if (!v->is_array()) throw ConfigError(path(key) + ": expected an array of integers, got " + v->dump());
    std::vector<int> out;
    for (const auto& item : *v) {
      if (!item.is_number_integer()) throw ConfigError(path(key) + ": expected an array of integers, got " + v->dump());
      out.push_back(item.get<int>());
    }
    value = std::move(out);
  }
}

ConfigReader ConfigReader::child(const char* key) {
  const auto* v = find(key);
  static const nlohmann::json kEmpty = nlohmann::json::object();
  if (v == nullptr) return ConfigReader(kEmpty, path(key));
  return ConfigReader(*v, path(key));
}

void ConfigReader::finish() const {
  for (const auto& item : object_.items()) {
    if (consumed_.count(item.key())) continue;
    std::string message = path(item.key().c_str()) + ": unknown key";
    std::string best;
    std::size_t best_distance = 3;
    for (const auto& known : consumed_) {
      const std::size_t d = edit_distance(item.key(), known);
      if (d < best_distance) {
        best_distance = d;
        best = known;
      }
    }
    if (!best.empty()) message += " (did you mean '" + best + "'?)";
    throw ConfigError(message);
  }
}

nlohmann::json parse_json_text(const std::string& text, const std::string& source) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    // Syntax errors, and numbers too large for a double (out_of_range.406, found by fuzzing).
    std::string what = e.what();
    // nlohmann prefixes "[json.exception.parse_error.101] "; the byte position is what helps.
    const auto bracket = what.find("] ");
    if (bracket != std::string::npos) what = what.substr(bracket + 2);
    throw FormatError(source + ": invalid JSON: " + what);
  }
}

nlohmann::json load_json_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw FormatError(path + ": cannot open file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return parse_json_text(buffer.str(), path);
}

void require_config(bool condition, const std::string& where, const std::string& message) {
  if (!condition) throw ConfigError(where + ": " + message);
}

}  // namespace haif
