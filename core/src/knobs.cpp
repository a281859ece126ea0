#include "haif/core/knobs.hpp"

#include <algorithm>
#include <sstream>

#include "haif/core/error.hpp"

namespace haif::knobs {
namespace {

Rule range(double lo, double hi, bool open_lo, bool open_hi, std::string text) {
  Rule r;
  r.lo = lo;
  r.hi = hi;
  r.open_lo = open_lo;
  r.open_hi = open_hi;
  r.text = std::move(text);
  return r;
}

std::string number_text(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

bool out_of_range(double value, const Rule& r) {
  const bool low = r.open_lo ? value <= r.lo : value < r.lo;
  const bool high = r.open_hi ? value >= r.hi : value > r.hi;
  return low || high;
}

bool is_choice(const std::string& value, const Rule& r) { return std::find(r.choices.begin(), r.choices.end(), value) != r.choices.end(); }

// Integers print exactly; a double's range test would round the largest of them.
template <class Integer>
void check_integer(const std::string& path, Integer value, const Rule& r) {
  if (out_of_range(static_cast<double>(value), r) || (r.odd && value % 2 == 0)) reject(path, r.text + ", got " + std::to_string(value));
}

}  // namespace

Rule closed(double lo, double hi, std::string text) { return range(lo, hi, false, false, std::move(text)); }
Rule open(double lo, double hi, std::string text) { return range(lo, hi, true, true, std::move(text)); }
Rule open_closed(double lo, double hi, std::string text) { return range(lo, hi, true, false, std::move(text)); }
Rule at_least(double lo, std::string text) {
  return range(lo, 1e300, false, false, text.empty() ? "expected >= " + std::to_string(static_cast<int>(lo)) : std::move(text));
}
Rule above(double lo, std::string text) { return range(lo, 1e300, true, false, std::move(text)); }
Rule odd_in(int lo, int hi, std::string text) {
  Rule r = closed(lo, hi, std::move(text));
  r.odd = true;
  return r;
}
Rule one_of(std::vector<std::string> choices) {
  Rule r;
  r.text = "expected ";
  for (std::size_t k = 0; k < choices.size(); ++k) r.text += (k ? (k + 1 == choices.size() ? " or " : ", ") : "") + ("\"" + choices[k] + "\"");
  r.choices = std::move(choices);
  return r;
}
Rule anything() { return Rule{}; }
Rule list_of(std::size_t size, double lo, double hi, std::string text) {
  Rule r = closed(lo, hi, std::move(text));
  r.size = size;
  return r;
}

Rule omitted_at_default(Rule rule) {
  rule.omitted_at_default = true;
  return rule;
}

std::pair<std::string, std::string> split_key(const std::string& key) {
  const auto dot = key.find('.');
  return dot == std::string::npos ? std::make_pair(std::string(), key) : std::make_pair(key.substr(0, dot), key.substr(dot + 1));
}

void reject(const std::string& path, const std::string& message) { throw ConfigError(path + ": " + message); }

void check(const std::string& path, double value, const Rule& r) {
  if (out_of_range(value, r)) reject(path, r.text + ", got " + number_text(value));
}
void check(const std::string& path, int value, const Rule& r) { check_integer(path, value, r); }
void check(const std::string& path, std::int64_t value, const Rule& r) { check_integer(path, value, r); }
void check(const std::string& path, std::uint64_t value, const Rule& r) { check_integer(path, value, r); }
void check(const std::string&, bool, const Rule&) {}
void check(const std::string& path, const std::string& value, const Rule& r) {
  if (!r.choices.empty() && !is_choice(value, r)) reject(path, r.text + ", got \"" + value + "\"");
}
void check(const std::string& path, const std::vector<std::string>& values, const Rule& r) {
  for (const std::string& v : values) {
    if (!r.choices.empty() && !is_choice(v, r)) reject(path, r.text + ", got \"" + v + "\"");
  }
}
void check(const std::string& path, const std::vector<int>& values, const Rule& r) {
  if (r.size != 0 && values.size() != r.size) reject(path, r.text);
  for (int v : values) check(path, v, r);
}

bool Writer::is_default(const std::string& key, const nlohmann::json& value) const {
  if (defaults == nullptr) return false;
  const auto [section, name] = split_key(key);
  const nlohmann::json* object = defaults;
  if (!section.empty()) {
    const auto it = defaults->find(section);
    if (it == defaults->end()) return false;
    object = &*it;
  }
  const auto it = object->find(name);
  return it != object->end() && *it == value;
}

ConfigReader& Reader::section_reader(const std::string& section) {
  if (section.empty()) return top_;
  auto it = sections_.find(section);
  if (it == sections_.end()) it = sections_.emplace(section, top_.child(section.c_str())).first;
  return it->second;
}

void Reader::finish() const {
  for (const auto& [section, reader] : sections_) reader.finish();
  top_.finish();
}

}  // namespace haif::knobs
