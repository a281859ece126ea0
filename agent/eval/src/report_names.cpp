#include "report_names.hpp"

#include <set>

namespace haif::eval {
namespace {

constexpr std::size_t kLongestAllOptionsName = 60;

void flatten_into(const nlohmann::json& value, const std::string& prefix, std::map<std::string, std::string>& out) {
  if (value.is_object()) {
    for (const auto& [key, child] : value.items()) flatten_into(child, prefix.empty() ? key : prefix + "." + key, out);
    return;
  }
  out[prefix] = value.is_string() ? value.get<std::string>() : value.dump();
}

std::string base_of(const std::string& label) { return label.substr(0, label.find('@')); }

std::string joined(const std::string& base, const std::map<std::string, std::string>& options, const std::set<std::string>& keys) {
  std::string name = base;
  for (const auto& key : keys) {
    const auto it = options.find(key);
    name += " " + key + "=" + (it == options.end() ? "default" : it->second);
  }
  return name;
}

}  // namespace

std::map<std::string, std::string> flatten_options(const nlohmann::json& options) {
  std::map<std::string, std::string> out;
  if (options.is_object()) flatten_into(options, "", out);
  return out;
}

std::map<std::string, std::string> agent_display_names(const std::vector<nlohmann::json>& episodes) {
  std::map<std::string, std::map<std::string, std::string>> options_of;  // variant label -> its options
  std::set<std::string> labels;
  for (const auto& e : episodes) {
    const std::string label = e.value("agent", "");
    labels.insert(label);
    if (label.find('@') != std::string::npos && !options_of.count(label)) options_of[label] = flatten_options(e.value("agent_options", nlohmann::json::object()));
  }
  std::map<std::string, std::vector<std::string>> variants_of;  // agent -> its variant labels
  for (const auto& [label, options] : options_of) variants_of[base_of(label)].push_back(label);

  std::map<std::string, std::string> names;
  for (const auto& label : labels) names[label] = label;
  for (const auto& [base, variants] : variants_of) {
    std::set<std::string> differing;
    for (const auto& label : variants) {
      for (const auto& [key, value] : options_of[label]) {
        for (const auto& other : variants) {
          const auto it = options_of[other].find(key);
          if (it == options_of[other].end() || it->second != value) differing.insert(key);
        }
      }
    }
    for (const auto& label : variants) {
      const auto& options = options_of[label];
      if (!differing.empty()) {
        names[label] = joined(base, options, differing);
        continue;
      }
      std::set<std::string> all;
      for (const auto& [key, value] : options) all.insert(key);
      const std::string full = joined(base, options, all);
      if (full.size() <= kLongestAllOptionsName) names[label] = full;
      else if (!labels.count(base)) names[label] = base;
    }
  }
  std::map<std::string, int> uses;
  for (const auto& [label, name] : names) ++uses[name];
  for (auto& [label, name] : names) {
    if (uses[name] > 1) name = label;
  }
  return names;
}

}  // namespace haif::eval
