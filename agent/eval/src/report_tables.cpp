#include "report_tables.hpp"

#include <algorithm>
#include <cstdio>
#include <set>
#include <sstream>

#include "haif/core/error.hpp"
#include "haif/env/maze_config.hpp"
#include "haif/eval/html.hpp"
#include "haif/eval/published.hpp"

namespace haif::eval::tables {

std::string percent(const nlohmann::json& rate) {
  if (rate.is_null()) return "&ndash;";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.0f %%", rate.get<double>() * 100.0);
  return buffer;
}

std::string number(const nlohmann::json& v) {
  if (v.is_null()) return "&ndash;";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.4g", v.get<double>());
  return buffer;
}

const char* suite_definition(Suite suite) {
  switch (suite) {
    case Suite::Exploration:
      return "Success: at least 90 % of the observable cells seen within rows&middot;cols&middot;room_tiles&middot;18 steps. "
             "Steps: to 90 %. Every agent but the oracle keeps exploring after success, as in the paper.";
    case Suite::Goal:
      return "Success: standing on the white tile within the budget, starting without any knowledge of the maze.";
    case Suite::GoalWithPrior:
      return "Explore first (until 90 % coverage or the budget), then be put back at the start pose and reach the white tile "
             "(the paper's &ldquo;ours wt prior&rdquo;). Steps count the goal phase only.";
    case Suite::Aliasing:
      return "The aliased 2x2 map: explore, be moved to an undisclosed pose, then reach the white tile.";
    case Suite::ExploreThenGoal:
      return "Explore until 90 % of the observable cells are seen (or the budget ends), then reach the white tile from where the "
             "agent stands. Steps count the goal phase only.";
    case Suite::Repaint:
      return "As goal-with-prior, but while the agent is put back at the start the room holding the white tile changes its "
             "floor colour (a changed maze). Also scored: whether that room keeps its place in the agent's map.";
    case Suite::DoorCloses:
      return "As goal-with-prior, but while the agent is put back at the start a door on the shortest way to the white tile "
             "is walled up (a changed maze; one whose closing leaves the goal reachable). Steps are over the shortest path "
             "after the change.";
    case Suite::Detour:
      return "Tolman's detour maze (env/maps/tolman_detour*.map): explore as goal-with-prior, then the map's block (none, A "
             "or B) is walled up and the agent walks from the start to the white tile three times, put back at the start after "
             "each. Success: all three reach it; steps are their sum, over the sum of the shortest paths after the change. Also "
             "counted: which of the three paths out of the start room each walk took, before and after the block was seen.";
  }
  return "";
}

std::vector<std::string> configs_of(const nlohmann::json& summary) {
  std::set<std::string> names;
  for (const auto& [agent, configs] : summary.items()) {
    for (const auto& [config, m] : configs.items()) names.insert(config);
  }
  std::vector<std::string> ordered(names.begin(), names.end());
  auto size = [](const std::string& c) {
    int rows = 0, cols = 0;
    try {
      env::parse_room_layout(c, rows, cols);
    } catch (const Error&) {
      return 1 << 30;
    }
    return rows * cols * 100 + rows;
  };
  std::sort(ordered.begin(), ordered.end(), [&](const std::string& a, const std::string& b) {
    if ((a == "all") != (b == "all")) return b == "all";
    return std::make_pair(size(a), a) < std::make_pair(size(b), b);
  });
  return ordered;
}

std::string success_table(Suite suite, const nlohmann::json& summary, const std::vector<std::string>& configs) {
  std::ostringstream html;
  html << "<table><tr><th>agent (ours)</th>";
  for (const auto& c : configs) html << "<th>" << html_escape(c) << "</th>";
  html << "</tr>";
  for (const auto& [agent, m] : summary.items()) {
    html << "<tr><td>" << html_escape(agent) << "</td>";
    for (const auto& c : configs) {
      if (!m.contains(c)) {
        html << "<td>&ndash;</td>";
        continue;
      }
      html << "<td>" << percent(m[c]["success_rate"]) << " <small>(" << m[c]["episodes"].get<int>() << ")</small></td>";
    }
    html << "</tr>";
  }
  const auto& published = suite == Suite::Exploration ? published_exploration() : published_goal();
  if (suite == Suite::Exploration || suite == Suite::Goal) {
    for (const auto& column : published) {
      html << "<tr class=\"published\"><td>" << html_escape(column.model) << " <small>as reported</small></td>";
      for (const auto& c : configs) {
        const auto it = column.success_percent.find(c);
        html << "<td>" << (it == column.success_percent.end() ? "&ndash;" : std::to_string(static_cast<int>(it->second)) + " %") << "</td>";
      }
      html << "</tr>";
    }
  }
  html << "</table>";
  if (suite == Suite::Goal) {
    html << "<p class=\"note\">The paper reports goal success over all configurations only (its Table "
            "&ldquo;global_success_rate_goal&rdquo;, goal-with-prior as &ldquo;haif with prior&rdquo;).</p>";
  }
  return html.str();
}

std::string steps_table(Suite suite, const nlohmann::json& summary, const std::vector<std::string>& configs) {
  std::ostringstream html;
  const bool explore = suite == Suite::Exploration;
  html << "<table><tr><th>agent</th><th>metric</th>";
  for (const auto& c : configs) html << "<th>" << html_escape(c) << "</th>";
  html << "</tr>";
  const std::vector<std::pair<const char*, const char*>> rows = {
      {"steps_median", explore ? "median steps to 90 %" : "median steps to the goal"},
      {"oracle_steps_median", "median oracle steps"},
      {"steps_over_oracle_median", "median steps / oracle"},
      {"coverage_mean", "mean final coverage"}};
  for (const auto& [agent, m] : summary.items()) {
    bool first = true;
    for (const auto& [key, label] : rows) {
      html << "<tr><td>" << (first ? html_escape(agent) : "") << "</td><td>" << label << "</td>";
      for (const auto& c : configs) html << "<td>" << (m.contains(c) ? number(m[c][key]) : "&ndash;") << "</td>";
      html << "</tr>";
      first = false;
    }
  }
  html << "</table>";
  return html.str();
}

std::string failure_table(const nlohmann::json& summary) {
  std::ostringstream html;
  html << "<table><tr><th>agent</th><th>episodes</th><th>success</th><th>budget</th><th>error</th><th>wrong goal</th><th>gave up</th></tr>";
  for (const auto& [agent, m] : summary.items()) {
    const auto& all = m["all"];
    html << "<tr><td>" << html_escape(agent) << "</td><td>" << all["episodes"].get<int>() << "</td><td>" << all["successes"].get<int>() << "</td>";
    for (const char* f : {"budget", "error", "wrong_goal", "gave_up"}) html << "<td>" << all["failures"][f].get<int>() << "</td>";
    html << "</tr>";
  }
  html << "</table>";
  return html.str();
}

std::string detour_table(const nlohmann::json& summary, const std::vector<std::string>& configs) {
  auto counts = [](const nlohmann::json& v) {
    if (!v.is_array()) return std::string("&ndash;");
    std::string text;
    for (const auto& c : v) text += (text.empty() ? "" : " / ") + std::to_string(static_cast<int>(c.get<double>()));
    return text;
  };
  std::ostringstream html;
  html << "<table><tr><th>agent</th><th>map</th><th>walks into path 1 / 2 / 3</th><th>of them after the block was seen</th>"
          "<th>into a blocked path, after it was seen</th><th>after it was met (bumped into)</th><th>into a blocked path, after it was met</th>"
          "<th>trials reaching the goal</th></tr>";
  for (const auto& [agent, m] : summary.items()) {
    for (const auto& c : configs) {
      if (c == "all" || !m.contains(c) || !m[c].contains("detour_choices")) continue;
      const auto& s = m[c];
      html << "<tr><td>" << html_escape(agent) << "</td><td>" << html_escape(c) << "</td><td>" << counts(s["detour_choices"]) << "</td><td>"
           << counts(s["detour_choices_after_block_seen"]) << "</td><td>" << percent(s["detour_blocked_share_after_seen"]) << "</td><td>"
           << counts(s["detour_choices_after_block_met"]) << "</td><td>" << percent(s["detour_blocked_share_after_met"]) << "</td><td>"
           << percent(s["detour_trial_success_rate"]) << "</td></tr>";
    }
  }
  html << "</table>";
  return html.str();
}

}  // namespace haif::eval::tables
