#pragma once
// The field-table idiom of configs. A config names each knob once, in a template
//   template <class Config, class Visit> void for_each_x_knob(Config& c, Visit&& visit)
// that calls visit(key, member, rule) for every knob; its checks, its reading and its writing all
// run over that table, with the visitors below. A key "section.name" lives in the JSON object
// "section", so one table covers a config with sections.
#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "haif/core/config.hpp"

namespace haif::knobs {

// What a knob may hold. Numbers are checked against a range (each end open or closed), strings
// against a list; lists of strings or integers check every element.
struct Rule {
  double lo = -1e300, hi = 1e300;
  bool open_lo = false, open_hi = false;
  std::vector<std::string> choices;
  std::size_t size = 0;  // a list of exactly this many elements (0: any)
  bool odd = false;      // integers: odd ones only
  std::string text;      // the expectation, as an error states it
  // Written only where it differs from its default (Writer::defaults): a knob added after files
  // were written without it, so that those files' records and digests stay as they were.
  bool omitted_at_default = false;
};

Rule closed(double lo, double hi, std::string text);  // [lo, hi]
Rule open(double lo, double hi, std::string text);    // (lo, hi)
Rule open_closed(double lo, double hi, std::string text);  // (lo, hi]
Rule at_least(double lo, std::string text = "");       // >= lo; the text defaults to "expected >= lo"
Rule above(double lo, std::string text);               // > lo
Rule odd_in(int lo, int hi, std::string text);         // an odd integer in lo..hi
Rule one_of(std::vector<std::string> choices);         // the text: expected "a", "b" or "c"
Rule anything();
Rule list_of(std::size_t size, double lo, double hi, std::string text);  // `size` numbers in [lo, hi]
Rule omitted_at_default(Rule rule);  // the rule, for a knob written only where it is not the default

// "section.name" -> {"section", "name"}; "name" -> {"", "name"}.
std::pair<std::string, std::string> split_key(const std::string& key);

// Throws ConfigError("<path>: <message>").
[[noreturn]] void reject(const std::string& path, const std::string& message);

// Each throws ConfigError("<path>: <rule.text>, got <value>") where `value` breaks `rule`.
void check(const std::string& path, double value, const Rule& rule);
void check(const std::string& path, int value, const Rule& rule);
void check(const std::string& path, std::int64_t value, const Rule& rule);
void check(const std::string& path, std::uint64_t value, const Rule& rule);
void check(const std::string& path, bool value, const Rule& rule);
void check(const std::string& path, const std::string& value, const Rule& rule);
void check(const std::string& path, const std::vector<std::string>& values, const Rule& rule);
void check(const std::string& path, const std::vector<int>& values, const Rule& rule);

// The table's visitors: for_each_x_knob(config, Checker{"train."}) checks every knob, naming
// it "train.<key>" in errors.
struct Checker {
  std::string prefix;
  template <class T>
  void operator()(const char* key, const T& value, const Rule& rule) const {
    check(prefix + key, value, rule);
  }
};

// Writes each knob under its key (into its section's object for "section.name"). A knob whose
// rule is omitted_at_default is left out where it equals its value in `defaults` (the default
// config, as Writer without defaults writes it).
struct Writer {
  nlohmann::json& out;
  const nlohmann::json* defaults = nullptr;
  template <class T>
  void operator()(const char* key, const T& value, const Rule& rule) const {
    nlohmann::json json = value;
    if (rule.omitted_at_default && is_default(key, json)) return;
    const auto [section, name] = split_key(key);
    (section.empty() ? out : out[section])[name] = std::move(json);
  }
  bool is_default(const std::string& key, const nlohmann::json& value) const;
};

// Reads each knob the object names (a missing one keeps its value); finish() then rejects every
// key no knob has, in the sections first.
class Reader {
 public:
  explicit Reader(ConfigReader& top) : top_(top) {}
  template <class T>
  void operator()(const char* key, T& value, const Rule&) {
    read(key, value);
  }
  template <class T>
  void read(const std::string& key, T& value) {
    const auto [section, name] = split_key(key);
    section_reader(section).read(name.c_str(), value);
  }
  // The reader of `section` (the top one for ""), made on first use.
  ConfigReader& section_reader(const std::string& section);
  void finish() const;

 private:
  ConfigReader& top_;
  std::map<std::string, ConfigReader> sections_;
};

}  // namespace haif::knobs
