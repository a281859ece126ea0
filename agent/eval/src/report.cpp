#include "haif/eval/report.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>

#include "haif/core/error.hpp"
#include "haif/core/files.hpp"
#include "haif/env/maze_config.hpp"
#include "haif/eval/gnuplot.hpp"
#include "haif/eval/published.hpp"
#include "haif/eval/results_file.hpp"
#include "haif/eval/summary.hpp"
#include "report_figures.hpp"

namespace haif::eval {
namespace {

namespace fs = std::filesystem;

std::string escape(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '&': out += "&amp;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string image(const std::string& png, const std::string& alt) {
  return "<img alt=\"" + escape(alt) + "\" src=\"data:image/png;base64," + base64(png) + "\">";
}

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
  }
  return "";
}

struct SuiteData {
  Suite suite;
  std::vector<nlohmann::json> episodes;
  nlohmann::json summary;
};

std::vector<std::string> configs_of(const nlohmann::json& summary) {
  std::set<std::string> names;
  for (const auto& [agent, configs] : summary.items()) {
    for (const auto& [config, m] : configs.items()) names.insert(config);
  }
  // Configurations by size (3x3 before 10x10), then "all".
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

std::string success_table(const SuiteData& data, const std::vector<std::string>& configs) {
  std::ostringstream html;
  html << "<table><tr><th>agent (ours)</th>";
  for (const auto& c : configs) html << "<th>" << escape(c) << "</th>";
  html << "</tr>";
  for (const auto& [agent, m] : data.summary.items()) {
    html << "<tr><td>" << escape(agent) << "</td>";
    for (const auto& c : configs) {
      if (!m.contains(c)) {
        html << "<td>&ndash;</td>";
        continue;
      }
      html << "<td>" << percent(m[c]["success_rate"]) << " <small>(" << m[c]["episodes"].get<int>() << ")</small></td>";
    }
    html << "</tr>";
  }
  const auto& published = data.suite == Suite::Exploration ? published_exploration() : published_goal();
  if (data.suite == Suite::Exploration || data.suite == Suite::Goal) {
    for (const auto& column : published) {
      html << "<tr class=\"published\"><td>" << escape(column.model) << " <small>as reported</small></td>";
      for (const auto& c : configs) {
        const auto it = column.success_percent.find(c);
        html << "<td>" << (it == column.success_percent.end() ? "&ndash;" : std::to_string(static_cast<int>(it->second)) + " %") << "</td>";
      }
      html << "</tr>";
    }
  }
  html << "</table>";
  if (data.suite == Suite::Goal) {
    html << "<p class=\"note\">The paper reports goal success over all configurations only (its Table "
            "&ldquo;global_success_rate_goal&rdquo;, goal-with-prior as &ldquo;haif with prior&rdquo;).</p>";
  }
  return html.str();
}

std::string steps_table(const SuiteData& data, const std::vector<std::string>& configs) {
  std::ostringstream html;
  const bool explore = data.suite == Suite::Exploration;
  html << "<table><tr><th>agent</th><th>metric</th>";
  for (const auto& c : configs) html << "<th>" << escape(c) << "</th>";
  html << "</tr>";
  const std::vector<std::pair<const char*, const char*>> rows = {
      {"steps_median", explore ? "median steps to 90 %" : "median steps to the goal"},
      {"oracle_steps_median", "median oracle steps"},
      {"steps_over_oracle_median", "median steps / oracle"},
      {"coverage_mean", "mean final coverage"}};
  for (const auto& [agent, m] : data.summary.items()) {
    bool first = true;
    for (const auto& [key, label] : rows) {
      html << "<tr><td>" << (first ? escape(agent) : "") << "</td><td>" << label << "</td>";
      for (const auto& c : configs) html << "<td>" << (m.contains(c) ? number(m[c][key]) : "&ndash;") << "</td>";
      html << "</tr>";
      first = false;
    }
  }
  html << "</table>";
  return html.str();
}

std::string failure_table(const SuiteData& data) {
  std::ostringstream html;
  html << "<table><tr><th>agent</th><th>episodes</th><th>success</th><th>budget</th><th>error</th><th>wrong goal</th><th>gave up</th></tr>";
  for (const auto& [agent, m] : data.summary.items()) {
    const auto& all = m["all"];
    html << "<tr><td>" << escape(agent) << "</td><td>" << all["episodes"].get<int>() << "</td><td>" << all["successes"].get<int>() << "</td>";
    for (const char* f : {"budget", "error", "wrong_goal", "gave_up"}) html << "<td>" << all["failures"][f].get<int>() << "</td>";
    html << "</tr>";
  }
  html << "</table>";
  return html.str();
}

std::vector<nlohmann::json> read_steps(const std::string& path) {
  std::vector<nlohmann::json> steps;
  std::istringstream in(read_file(path));
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty()) continue;
    auto s = nlohmann::json::parse(line, nullptr, false);
    if (s.is_discarded() || !s.is_object() || !s.contains("step") || !s.contains("x") || !s.contains("y") || !s.contains("dir")) {
      throw FormatError(path + ":" + std::to_string(number) + ": not a step record");
    }
    steps.push_back(std::move(s));
  }
  return steps;
}

env::Maze maze_of(const nlohmann::json& episode) {
  MazeSource source;
  if (episode.contains("map")) {
    source.map_path = episode["map"].get<std::string>();
  } else {
    source.config = env::MazeConfig::from_json(episode.at("maze"), "episode maze");
  }
  return build_maze(source, episode["seed"].get<std::uint64_t>());
}

bool has_haif_diagnostics(const std::vector<nlohmann::json>& steps) {
  for (const auto& s : steps) {
    if (s.contains("diagnostics") && (s["diagnostics"].contains("info_gain") || s["diagnostics"].contains("place_probabilities"))) return true;
  }
  return false;
}

}  // namespace

void build_report(const ReportOptions& options) {
  if (options.dirs.empty()) throw UsageError("name at least one results folder");
  Gnuplot gp;
  std::map<std::string, int> agent_index;
  std::map<Suite, SuiteData> suites;
  std::map<std::string, nlohmann::json> by_key;
  std::vector<std::string> steps_files;
  for (const auto& dir : options.dirs) {
    if (!fs::is_directory(dir)) throw FormatError(dir + ": no such results folder");
    for (auto& e : read_episodes(dir + "/episodes.jsonl")) {
      const Suite suite = parse_suite(e.at("suite").get<std::string>());
      agent_index.emplace(e["agent"].get<std::string>(), 0);
      by_key[e["key"].get<std::string>()] = e;
      auto& data = suites.try_emplace(suite, SuiteData{suite, {}, nullptr}).first->second;
      data.episodes.push_back(std::move(e));
    }
    if (fs::is_directory(dir + "/steps")) {
      for (const auto& entry : fs::recursive_directory_iterator(dir + "/steps")) {
        if (entry.is_regular_file() && entry.path().extension() == ".jsonl") steps_files.push_back(entry.path().string());
      }
    }
  }
  if (suites.empty()) throw FormatError("no episodes in " + options.dirs.front() + "/episodes.jsonl");
  int next_index = 0;
  for (auto& [name, index] : agent_index) index = next_index++;
  std::sort(steps_files.begin(), steps_files.end());
  // Variety first: the first file of each (agent, suite), suites interleaved; the rest after.
  {
    std::map<std::string, std::vector<std::string>> by_suite;
    std::set<std::string> taken;
    std::vector<std::string> rest;
    for (const auto& path : steps_files) {
      const fs::path p(path);
      const std::string suite = p.parent_path().parent_path().filename().string();
      const std::string agent = p.parent_path().parent_path().parent_path().filename().string();
      if (taken.insert(agent + "/" + suite).second) {
        by_suite[suite].push_back(path);
      } else {
        rest.push_back(path);
      }
    }
    steps_files.clear();
    for (std::size_t round = 0;; ++round) {
      bool any = false;
      for (const auto& [suite, files] : by_suite) {
        if (round < files.size()) {
          steps_files.push_back(files[round]);
          any = true;
        }
      }
      if (!any) break;
    }
    steps_files.insert(steps_files.end(), rest.begin(), rest.end());
  }

  std::ostringstream html;
  html << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>haif evaluation report</title><style>"
          "body{font-family:sans-serif;max-width:1100px;margin:2em auto;color:#222;line-height:1.4}"
          "table{border-collapse:collapse;margin:0.8em 0}td,th{border:1px solid #bbb;padding:3px 8px;text-align:right}"
          "td:first-child,th:first-child{text-align:left}tr.published td{color:#666;font-style:italic;background:#f6f6f6}"
          "figure{display:inline-block;margin:0.5em;vertical-align:top}figcaption{font-size:0.85em;color:#555}"
          ".note{font-size:0.9em;color:#555}h2{border-bottom:1px solid #ccc;margin-top:2em}</style></head><body>\n";
  html << "<h1>haif evaluation report</h1><p class=\"note\">Results folders:";
  for (const auto& d : options.dirs) html << " <code>" << escape(d) << "</code>";
  html << ". Rows marked <i>as reported</i> are the paper's published figures, not re-run here.</p>\n";
  if (options.lead_section) html << options.lead_section(gp);

  for (auto& [suite, data] : suites) {
    data.summary = summarise(data.episodes, suite);
    const auto configs = configs_of(data.summary);
    html << "<h2 id=\"" << suite_name(suite) << "\">Suite: " << suite_name(suite) << "</h2><p class=\"note\">" << suite_definition(suite) << "</p>\n";
    html << "<h3>Success rate</h3>" << success_table(data, configs);
    html << "<h3>Steps</h3>" << steps_table(data, configs);
    html << "<h3>Failures by cause (all configurations)</h3>" << failure_table(data);
    if (suite == Suite::Exploration) {
      html << "<h3>Coverage vs steps (mean, band: &plusmn; one standard deviation)</h3>\n";
      for (const auto& c : configs) {
        if (c == "all") continue;
        std::vector<std::pair<std::pair<int, std::string>, nlohmann::json>> curves;
        for (const auto& [agent, m] : data.summary.items()) {
          if (m.contains(c)) curves.push_back({{agent_index[agent], agent}, m[c]["coverage_curve"]});
        }
        html << "<figure>" << image(figures::coverage_vs_steps(gp, "coverage, " + c + " rooms", curves), "coverage " + c)
             << "<figcaption>" << escape(c) << "</figcaption></figure>\n";
      }
    }
    html << "<h3>Steps relative to the oracle (successful episodes)</h3>\n";
    for (const auto& c : configs) {
      std::vector<std::pair<std::pair<int, std::string>, std::vector<double>>> ratios;
      std::map<std::string, std::vector<double>> values;
      for (const auto& e : data.episodes) {
        if (c != "all" && e["config"] != c) continue;
        auto& v = values[e["agent"].get<std::string>()];
        if (e.contains("steps_over_oracle") && e["steps_over_oracle"].is_number()) v.push_back(e["steps_over_oracle"].get<double>());
      }
      for (const auto& [agent, v] : values) ratios.push_back({{agent_index[agent], agent}, v});
      html << "<figure>" << image(figures::ratio_boxes(gp, std::string(suite_name(suite)) + ", " + c, ratios), "ratios " + c)
           << "<figcaption>" << escape(c) << "</figcaption></figure>\n";
    }
  }

  html << "<h2 id=\"trajectories\">Example trajectories</h2><p class=\"note\">True poses from the episodes' steps.jsonl, drawn on the maze "
          "(the line runs through the cells visited).</p>\n";
  int drawn = 0;
  std::vector<std::pair<std::string, std::vector<nlohmann::json>>> haif_episodes;
  for (const auto& path : steps_files) {
    // steps/<agent>/<suite>/<config>/<seed>.jsonl
    const fs::path p(path);
    const std::string seed = p.stem().string(), config = p.parent_path().filename().string();
    const std::string suite = p.parent_path().parent_path().filename().string();
    const std::string agent = p.parent_path().parent_path().parent_path().filename().string();
    const std::string key = agent + "/" + suite + "/" + config + "/" + seed;
    const auto it = by_key.find(key);
    if (it == by_key.end()) continue;  // a steps file whose episode line is not recorded (killed run)
    const auto steps = read_steps(path);
    if (has_haif_diagnostics(steps)) haif_episodes.push_back({key, steps});
    if (drawn >= options.max_trajectories) continue;
    const auto& e = it->second;
    html << "<figure>" << image(figures::trajectory(gp, maze_of(e), steps), key) << "<figcaption>" << escape(key) << ": "
         << (e.value("success", false) ? "success" : "failure") << " in " << e["steps"].get<int>() << " steps</figcaption></figure>\n";
    ++drawn;
  }
  if (drawn == 0) html << "<p>No steps files (run <code>haif eval</code> with <code>--steps N</code>).</p>\n";

  if (!haif_episodes.empty()) {
    html << "<h2 id=\"haif\">haif episodes: information gain and place hypotheses</h2>\n";
    for (const auto& [key, steps] : haif_episodes) {
      html << "<h3>" << escape(key) << "</h3>";
      html << "<figure>" << image(figures::information_gain(gp, "information gain per step, " + key, steps), "information gain") << "</figure>";
      html << "<figure>" << image(figures::place_probabilities(gp, "place hypotheses, " + key, steps), "place probabilities") << "</figure>\n";
    }
  }
  html << "</body></html>\n";
  const fs::path out(options.out);
  if (out.has_parent_path()) ensure_directory(out.parent_path().string());
  write_file_atomic(options.out, html.str());
}

}  // namespace haif::eval
