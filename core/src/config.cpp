#include "haif/core/config.hpp"

#include <algorithm>
#include <cmath>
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
    : ConfigReader(object, std::move(where), Errors::kConfig, "") {
  if (!value_.is_object()) fail(std::string("expected a JSON object, got ") + type_name(value_));
}

ConfigReader::ConfigReader(const nlohmann::json& value, std::string where, Errors errors, std::string source)
    : value_(value), where_(std::move(where)), errors_(errors), source_(std::move(source)) {}

ConfigReader ConfigReader::for_file(const nlohmann::json& value, std::string source, std::string where) {
  return ConfigReader(value, std::move(where), Errors::kFormat, std::move(source));
}

void ConfigReader::fail_at(const std::string& where, const std::string& message) const {
  if (errors_ == Errors::kFormat) throw FormatError(source_ + ": " + where + ": " + message);
  throw ConfigError(where + ": " + message);
}

void ConfigReader::fail(const std::string& message) const { fail_at(where_, message); }

std::string ConfigReader::path(const char* key) const {
  return where_.empty() ? std::string(key) : where_ + "." + key;
}

bool ConfigReader::has(const char* key) const { return value_.contains(key); }

const nlohmann::json* ConfigReader::find(const char* key) {
  if (!value_.is_object()) fail("expected an object");
  consumed_.insert(key);
  auto it = value_.find(key);
  return it == value_.end() ? nullptr : &*it;
}

void ConfigReader::read(const char* key, bool& value) {
  if (const auto* v = find(key)) {
    if (!v->is_boolean()) fail_at(path(key), "expected true or false, got " + v->dump());
    value = v->get<bool>();
  }
}

void ConfigReader::read(const char* key, std::int64_t& value) {
  if (const auto* v = find(key)) {
    if (!v->is_number_integer()) fail_at(path(key), "expected an integer, got " + v->dump());
    if (v->is_number_unsigned() && v->get<std::uint64_t>() > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max())) {
      fail_at(path(key), "integer too large: " + v->dump());
    }
    value = v->get<std::int64_t>();
  }
}

void ConfigReader::read(const char* key, int& value) {
  std::int64_t wide = value;
  read(key, wide);
  if (wide < std::numeric_limits<int>::min() || wide > std::numeric_limits<int>::max()) {
    fail_at(path(key), "integer out of range: " + std::to_string(wide));
  }
  value = static_cast<int>(wide);
}

void ConfigReader::read(const char* key, std::uint64_t& value) {
  if (const auto* v = find(key)) {
    if (!v->is_number_integer() || (v->is_number_integer() && !v->is_number_unsigned() && v->get<std::int64_t>() < 0)) {
      fail_at(path(key), "expected a non-negative integer, got " + v->dump());
    }
    value = v->get<std::uint64_t>();
  }
}

void ConfigReader::read(const char* key, double& value) {
  if (const auto* v = find(key)) {
    if (!v->is_number()) fail_at(path(key), "expected a number, got " + v->dump());
    value = v->get<double>();
  }
}

void ConfigReader::read(const char* key, std::string& value) {
  if (const auto* v = find(key)) {
    if (!v->is_string()) fail_at(path(key), "expected a string, got " + v->dump());
    value = v->get<std::string>();
  }
}

void ConfigReader::read(const char* key, std::vector<std::string>& value) {
  if (const auto* v = find(key)) {
    if (!v->is_array()) fail_at(path(key), "expected an array of strings, got " + v->dump());
    std::vector<std::string> out;
    for (const auto& item : *v) {
      if (!item.is_string()) fail_at(path(key), "expected an array of strings, got " + v->dump());
      out.push_back(item.get<std::string>());
    }
    value = std::move(out);
  }
}

void ConfigReader::read(const char* key, std::vector<int>& value) {
  if (const auto* v = find(key)) {
    if (!v->is_array()) fail_at(path(key), "expected an array of integers, got " + v->dump());
    std::vector<int> out;
    for (const auto& item : *v) {
      if (!item.is_number_integer()) fail_at(path(key), "expected an array of integers, got " + v->dump());
      out.push_back(item.get<int>());
    }
    value = std::move(out);
  }
}

ConfigReader ConfigReader::child(const char* key) {
  const auto* v = find(key);
  static const nlohmann::json kEmpty = nlohmann::json::object();
  ConfigReader section(v == nullptr ? kEmpty : *v, path(key), errors_, source_);
  if (!section.value_.is_object()) section.fail(std::string("expected a JSON object, got ") + type_name(section.value_));
  return section;
}

void ConfigReader::finish() const {
  if (!value_.is_object()) fail("expected an object");
  for (const auto& item : value_.items()) {
    if (consumed_.count(item.key())) continue;
    std::string message = "unknown key";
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
    fail_at(path(item.key().c_str()), message);
  }
}

ConfigReader ConfigReader::required(const char* key) {
  const auto* v = find(key);
  if (v == nullptr) fail(std::string("missing key \"") + key + "\"");
  return ConfigReader(*v, path(key), errors_, source_);
}

void ConfigReader::only_keys(std::initializer_list<const char*> keys) {
  if (!value_.is_object()) fail("expected an object");
  const std::set<std::string> allowed(keys.begin(), keys.end());
  for (auto it = value_.begin(); it != value_.end(); ++it) {
    if (allowed.count(it.key()) == 0) fail("unknown key \"" + it.key() + "\"");
  }
  consumed_.insert(allowed.begin(), allowed.end());
}

ConfigReader ConfigReader::at(std::size_t index) const {
  if (index >= size()) fail("has no element " + std::to_string(index));
  return ConfigReader(value_[index], where_ + "[" + std::to_string(index) + "]", errors_, source_);
}

std::size_t ConfigReader::size() const {
  if (!value_.is_array()) fail("expected an array");
  return value_.size();
}

bool ConfigReader::is_null() const { return value_.is_null(); }

double ConfigReader::number() const {
  if (!value_.is_number()) fail("expected a number");
  const double v = value_.get<double>();
  if (!std::isfinite(v)) fail("not a finite number");
  return v;
}

std::int64_t ConfigReader::integer(std::int64_t lo, std::int64_t hi) const {
  if (!value_.is_number_integer()) fail("expected an integer");
  // Values beyond int64 wrap to negative ones (2^64-1 reads as -1), as the map reader's always
  // have; kept so that saved files are judged as before.
  const auto v = value_.get<std::int64_t>();
  if (v < lo || v > hi) fail("must be in " + std::to_string(lo) + ".." + std::to_string(hi) + ", got " + std::to_string(v));
  return v;
}

bool ConfigReader::boolean() const {
  if (!value_.is_boolean()) fail("expected true or false");
  return value_.get<bool>();
}

std::string ConfigReader::text() const {
  if (!value_.is_string()) fail("expected a string");
  return value_.get<std::string>();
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
