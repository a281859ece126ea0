#pragma once
// Behaviour lists in the field tables of configs (knobs.hpp): collect's policies, places' walks.
// A list travels as its names; the config checks its members itself.
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "haif/core/error.hpp"
#include "haif/core/knobs.hpp"
#include "haif/training/behaviour.hpp"

namespace haif::training {

template <class Value>
constexpr bool is_behaviour_list = std::is_same_v<std::decay_t<Value>, std::vector<BehaviourKind>>;

inline std::vector<std::string> behaviour_names(const std::vector<BehaviourKind>& kinds) {
  std::vector<std::string> names;
  for (const BehaviourKind kind : kinds) names.emplace_back(behaviour_name(kind));
  return names;
}

// knobs::Reader, for a table with behaviour lists; a name no behaviour has fails as
// "<path>: unknown <noun> '<name>' (<known>)".
class BehaviourKnobReader {
 public:
  BehaviourKnobReader(knobs::Reader& reader, std::string noun, std::string known)
      : reader_(reader), noun_(std::move(noun)), known_(std::move(known)) {}
  template <class T>
  void operator()(const char* key, T& value, const knobs::Rule& rule) {
    if constexpr (is_behaviour_list<T>) {
      std::vector<std::string> names = behaviour_names(value);
      reader_.read(key, names);
      value.clear();
      for (const std::string& name : names) {
        const auto kind = parse_behaviour(name);
        if (!kind) throw ConfigError(path(key) + ": unknown " + noun_ + " '" + name + "' (" + known_ + ")");
        value.push_back(*kind);
      }
    } else {
      reader_(key, value, rule);
    }
  }

 private:
  std::string path(const char* key) {
    const auto [section, name] = knobs::split_key(key);
    return reader_.section_reader(section).path(name.c_str());
  }

  knobs::Reader& reader_;
  std::string noun_, known_;
};

// knobs::Writer, for a table with behaviour lists.
struct BehaviourKnobWriter {
  knobs::Writer writer;
  template <class T>
  void operator()(const char* key, const T& value, const knobs::Rule& rule) const {
    if constexpr (is_behaviour_list<T>) {
      writer(key, behaviour_names(value), rule);
    } else {
      writer(key, value, rule);
    }
  }
};

// knobs::Checker, for a table with behaviour lists (checked by their config).
struct BehaviourKnobChecker {
  knobs::Checker checker;
  template <class T>
  void operator()(const char* key, const T& value, const knobs::Rule& rule) const {
    if constexpr (!is_behaviour_list<T>) checker(key, value, rule);
  }
};

}  // namespace haif::training
