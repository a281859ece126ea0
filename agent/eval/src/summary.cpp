#include "haif/eval/summary.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "haif/core/files.hpp"
#include "rounding.hpp"

namespace haif::eval {
namespace {

nlohmann::json median(std::vector<double> v) {
  if (v.empty()) return nullptr;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return round4(n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]));
}

nlohmann::json mean(const std::vector<double>& v) {
  if (v.empty()) return nullptr;
  double s = 0.0;
  for (const double x : v) s += x;
  return round4(s / static_cast<double>(v.size()));
}

nlohmann::json curve_statistics(const std::vector<const nlohmann::json*>& group) {
  int stride = 0;
  std::size_t length = 0;
  for (const auto* e : group) {
    if (!e->contains("coverage_curve")) continue;
    stride = (*e)["curve_stride"].get<int>();
    const int budget = (*e)["budget"].get<int>();
    length = std::max<std::size_t>(length, static_cast<std::size_t>((budget + stride - 1) / stride + 1));
  }
  if (stride == 0) return nullptr;
  std::vector<double> sum(length, 0.0), sum2(length, 0.0);
  int n = 0;
  for (const auto* e : group) {
    if (!e->contains("coverage_curve")) continue;
    const auto& c = (*e)["coverage_curve"];
    ++n;
    for (std::size_t i = 0; i < length; ++i) {
      // An episode that ended early keeps its final coverage for the rest of the budget.
      const double x = i < c.size() ? c[i].get<double>() : c.back().get<double>();
      sum[i] += x;
      sum2[i] += x * x;
    }
  }
  nlohmann::json m = nlohmann::json::array(), s = nlohmann::json::array();
  for (std::size_t i = 0; i < length; ++i) {
    const double mu = sum[i] / n;
    m.push_back(round4(mu));
    s.push_back(round4(std::sqrt(std::max(0.0, sum2[i] / n - mu * mu))));
  }
  return {{"stride", stride}, {"mean", m}, {"std", s}};
}

// The follow-up paper's measure (room_tour.hpp), where the episodes carry it: median room entries
// until every room, and every room and door, were walked, and the agent's place graph held them
// (over the episodes that got there), the share that got there, and the oracles' medians.
void add_room_tour_metrics(const std::vector<const nlohmann::json*>& group, nlohmann::json& m) {
  std::map<std::string, std::vector<double>> values;
  double episodes = 0.0, with_places = 0.0;
  for (const auto* e : group) {
    if (!e->contains("room_entries")) continue;
    episodes += 1.0;
    with_places += e->contains("room_entries_to_map") ? 1.0 : 0.0;
    for (const auto& [key, v] : e->items()) {
      if (key.rfind("room_entries", 0) == 0 || key.rfind("oracle_room_entries", 0) == 0) {
        if (v.is_number()) values[key].push_back(v.get<double>());
      }
    }
  }
  if (episodes == 0.0) return;
  m["room_entries_median"] = median(values["room_entries"]);
  for (const char* whole : {"rooms", "walk", "map_rooms", "map"}) {
    const std::string key = std::string("room_entries_to_") + whole;
    const bool by_places = key.find("map") != std::string::npos;
    if (by_places && with_places == 0.0) continue;
    m[key + "_median"] = median(values[key]);
    m[key + "_mean"] = mean(values[key]);
    m[std::string(whole) + "_complete_rate"] = round4(static_cast<double>(values[key].size()) / (by_places ? with_places : episodes));
  }
  m["oracle_room_entries_rooms_median"] = median(values["oracle_room_entries_rooms"]);
  m["oracle_room_entries_median"] = median(values["oracle_room_entries"]);
}

// The figures present only where the episodes carry them (older results files do not):
// localisation, the map's rooms merged and split, and each mechanism's share of the decisions.
void add_map_and_mechanism_metrics(const std::vector<const nlohmann::json*>& group, nlohmann::json& m) {
  std::vector<double> localisation;
  std::map<std::string, double> mechanisms;
  double decisions = 0.0;
  double rooms = 0.0, merged = 0.0, split = 0.0, graphs = 0.0, graphs_equal = 0.0;
  for (const auto* e : group) {
    if (e->contains("localisation")) localisation.push_back((*e)["localisation"].get<double>());
    if (e->contains("rooms_visited") && e->contains("place_graph_equal")) {
      rooms += (*e)["rooms_visited"].get<double>();
      merged += (*e)["rooms_merged"].get<double>();
      split += (*e)["rooms_split"].get<double>();
      graphs += 1.0;
      graphs_equal += (*e)["place_graph_equal"].get<bool>() ? 1.0 : 0.0;
    }
    if (e->contains("mechanisms")) {
      for (const auto& [name, count] : (*e)["mechanisms"].items()) {
        mechanisms[name] += count.get<double>();
        decisions += count.get<double>();
      }
    }
  }
  // Wall-clock figures go to timing.json (timing_summary), so that the summary stays byte-identical.
  if (!localisation.empty()) m["localisation_mean"] = mean(localisation);
  double repainted = 0.0, kept = 0.0;
  for (const auto* e : group) {
    if (!e->contains("repainted_room_kept_place") || (*e)["repainted_room_kept_place"].is_null()) continue;
    repainted += 1.0;
    kept += (*e)["repainted_room_kept_place"].get<bool>() ? 1.0 : 0.0;
  }
  // Of the episodes whose agent gave the repainted room a place before and after the change.
  if (repainted > 0.0) m["repainted_room_kept_rate"] = round4(kept / repainted);
  double closed = 0.0, removed = 0.0;
  for (const auto* e : group) {
    if (!e->contains("closed_door_link_removed")) continue;
    closed += 1.0;
    removed += (*e)["closed_door_link_removed"].get<bool>() ? 1.0 : 0.0;
  }
  // Of the door-closes episodes whose agent met the walled-up door and reports places.
  if (closed > 0.0) m["closed_door_link_removed_rate"] = round4(removed / closed);
  if (graphs > 0.0) {
    // Shares of all rooms visited over the group's episodes, and of episodes.
    m["rooms_visited"] = rooms;
    m["rooms_merged_share"] = round4(rooms > 0.0 ? merged / rooms : 0.0);
    m["rooms_split_share"] = round4(rooms > 0.0 ? split / rooms : 0.0);
    m["place_graph_equal_rate"] = round4(graphs_equal / graphs);
  }
  if (decisions > 0.0) {
    nlohmann::json share = nlohmann::json::object();
    for (const auto& [name, count] : mechanisms) share[name] = round4(count / decisions);
    m["mechanism_share"] = share;
  }
}

// The detour suite (detour.hpp): per path, the walks out of the start room into it over all trials,
// those made after the block had been seen, after it had been met (bumped into), and each trial's
// first; the share of the walks after the block was seen (met) that went into a path it cuts; and
// the share of trials that reached the goal.
void add_detour_metrics(const std::vector<const nlohmann::json*>& group, nlohmann::json& m) {
  std::vector<double> chosen, after, after_met, first;
  double trials = 0.0, reached = 0.0;
  double after_total = 0.0, after_blocked = 0.0, met_total = 0.0, met_blocked = 0.0;
  auto add = [](std::vector<double>& sum, const nlohmann::json& counts) {
    if (sum.size() < counts.size()) sum.resize(counts.size(), 0.0);
    for (std::size_t k = 0; k < counts.size(); ++k) sum[k] += counts[k].get<double>();
  };
  for (const auto* e : group) {
    if (!e->contains("detour_choices")) continue;
    add(chosen, (*e)["detour_choices"]);
    add(after, (*e)["detour_choices_after_block_seen"]);
    add(after_met, (*e)["detour_choices_after_block_met"]);
    add(first, (*e)["detour_first_choices"]);
    // Each episode by its own map's blocks: the group "all" holds every map.
    const auto& paths = (*e)["detour_paths"];
    const auto& seen = (*e)["detour_choices_after_block_seen"];
    const auto& met = (*e)["detour_choices_after_block_met"];
    for (std::size_t k = 0; k < paths.size() && k < seen.size() && k < met.size(); ++k) {
      const bool blocked = paths[k]["blocked"].get<bool>();
      after_total += seen[k].get<double>();
      after_blocked += blocked ? seen[k].get<double>() : 0.0;
      met_total += met[k].get<double>();
      met_blocked += blocked ? met[k].get<double>() : 0.0;
    }
    for (const auto& t : (*e)["detour_trials"]) {
      trials += 1.0;
      reached += t["success"].get<bool>() ? 1.0 : 0.0;
    }
  }
  if (trials == 0.0) return;
  m["detour_choices"] = chosen;
  m["detour_choices_after_block_seen"] = after;
  m["detour_choices_after_block_met"] = after_met;
  m["detour_first_choices"] = first;
  m["detour_blocked_share_after_seen"] = after_total > 0.0 ? nlohmann::json(round4(after_blocked / after_total)) : nlohmann::json();
  m["detour_blocked_share_after_met"] = met_total > 0.0 ? nlohmann::json(round4(met_blocked / met_total)) : nlohmann::json();
  m["detour_trial_success_rate"] = round4(reached / trials);
}

nlohmann::json metrics(const std::vector<const nlohmann::json*>& group, Suite suite, bool with_curve) {
  std::vector<double> steps, ratios, oracle, coverage, to90;
  int successes = 0, all_rooms = 0;
  std::map<std::string, int> failures{{"budget", 0}, {"error", 0}, {"wrong_goal", 0}, {"gave_up", 0}};
  for (const auto* e : group) {
    const auto& r = *e;
    if (r.value("success", false)) {
      ++successes;
      steps.push_back(r["steps"].get<double>());
      if (!r["steps_over_oracle"].is_null()) ratios.push_back(r["steps_over_oracle"].get<double>());
    } else if (r.contains("failure") && r["failure"].is_string()) {
      ++failures[r["failure"].get<std::string>()];
    }
    if (r.contains("oracle_steps") && !r["oracle_steps"].is_null()) oracle.push_back(r["oracle_steps"].get<double>());
    if (r.contains("coverage")) coverage.push_back(r["coverage"].get<double>());
    const char* rooms_key = suite == Suite::Exploration ? "all_rooms_entered" : "exploration_all_rooms_entered";
    if (r.value(rooms_key, false)) ++all_rooms;
    if (r.contains("steps_to_90") && !r["steps_to_90"].is_null()) to90.push_back(r["steps_to_90"].get<double>());
  }
  const auto n = static_cast<double>(group.size());
  nlohmann::json m = {{"suite", suite_name(suite)},
                      {"episodes", group.size()},
                      {"successes", successes},
                      {"success_rate", round4(successes / n)},
                      {"steps_median", median(steps)},
                      {"steps_mean", mean(steps)},
                      {"oracle_steps_median", median(oracle)},
                      {"steps_over_oracle_median", median(ratios)},
                      {"steps_over_oracle_mean", mean(ratios)},
                      {"coverage_mean", mean(coverage)},
                      {"all_rooms_entered_rate", has_exploration_phase(suite) ? nlohmann::json(round4(all_rooms / n)) : nlohmann::json()},
                      {"failures", failures}};
  add_map_and_mechanism_metrics(group, m);
  add_room_tour_metrics(group, m);
  if (suite == Suite::Detour) add_detour_metrics(group, m);
  if (suite == Suite::Exploration) {
    m["steps_to_90_median"] = median(to90);
    if (with_curve) m["coverage_curve"] = curve_statistics(group);
  }
  return m;
}

std::string cell(const nlohmann::json& v) {
  if (v.is_null()) return "";
  std::ostringstream out;
  out << v.dump();
  return out.str();
}

}  // namespace

nlohmann::json summarise(const std::vector<nlohmann::json>& episodes, Suite suite) {
  std::map<std::string, std::map<std::string, std::vector<const nlohmann::json*>>> groups;
  for (const auto& e : episodes) {
    groups[e["agent"].get<std::string>()][e["config"].get<std::string>()].push_back(&e);
    groups[e["agent"].get<std::string>()]["all"].push_back(&e);
  }
  nlohmann::json summary = nlohmann::json::object();
  for (const auto& [agent, configs] : groups) {
    for (const auto& [config, group] : configs) summary[agent][config] = metrics(group, suite, config != "all");
  }
  return summary;
}

nlohmann::json timing_summary(const std::vector<nlohmann::json>& episodes) {
  std::map<std::string, std::map<std::string, std::pair<std::vector<double>, std::vector<double>>>> groups;
  for (const auto& e : episodes) {
    if (!e.contains("decision_ms_median")) continue;
    for (const std::string& config : {e["config"].get<std::string>(), std::string("all")}) {
      auto& g = groups[e["agent"].get<std::string>()][config];
      g.first.push_back(e["decision_ms_median"].get<double>());
      g.second.push_back(e["decision_ms_p95"].get<double>());
    }
  }
  nlohmann::json out = nlohmann::json::object();
  for (const auto& [agent, configs] : groups) {
    for (const auto& [config, g] : configs) {
      out[agent][config] = {{"episodes", g.first.size()}, {"decision_ms_median", median(g.first)}, {"decision_ms_p95", median(g.second)}};
    }
  }
  return out;
}

std::string summary_csv(const nlohmann::json& summary) {
  static const char* kColumns[] = {"suite", "episodes", "successes", "success_rate", "steps_median", "steps_mean", "oracle_steps_median",
                                   "steps_over_oracle_median", "steps_over_oracle_mean", "coverage_mean", "all_rooms_entered_rate",
                                   "steps_to_90_median", "localisation_mean", "rooms_merged_share",
                                   "rooms_split_share", "place_graph_equal_rate", "room_entries_median",
                                   "room_entries_to_rooms_median", "oracle_room_entries_rooms_median", "room_entries_to_map_rooms_median",
                                   "room_entries_to_walk_median", "oracle_room_entries_median", "room_entries_to_map_median"};
  std::ostringstream out;
  out << "agent,config";
  for (const char* c : kColumns) out << "," << c;
  out << ",failures_budget,failures_error,failures_wrong_goal,failures_gave_up\n";
  for (const auto& [agent, configs] : summary.items()) {
    for (const auto& [config, m] : configs.items()) {
      out << agent << "," << config;
      for (const char* c : kColumns) out << "," << (m.contains(c) ? (m[c].is_string() ? m[c].get<std::string>() : cell(m[c])) : "");
      for (const char* f : {"budget", "error", "wrong_goal", "gave_up"}) out << "," << m["failures"][f].get<int>();
      out << "\n";
    }
  }
  return out.str();
}

void write_summary(const std::string& dir, const nlohmann::json& summary) {
  write_file_atomic(dir + "/summary.json", summary.dump(2) + "\n");
  write_file_atomic(dir + "/summary.csv", summary_csv(summary));
}

}  // namespace haif::eval
