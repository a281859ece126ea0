#include "haif/eval/report.hpp"

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>

#include "haif/core/error.hpp"
#include "haif/core/files.hpp"
#include "haif/env/maze_config.hpp"
#include "haif/eval/gnuplot.hpp"
#include "haif/eval/html.hpp"
#include "haif/eval/results_file.hpp"
#include "haif/eval/suite.hpp"
#include "haif/eval/summary.hpp"
#include "report_figures.hpp"
#include "report_names.hpp"
#include "report_robustness.hpp"
#include "report_tables.hpp"

namespace haif::eval {
namespace {

namespace fs = std::filesystem;

struct SuiteData {
  std::vector<nlohmann::json> episodes;
  nlohmann::json summary;
};

// Everything the page is drawn from, read from the results folders.
struct Results {
  std::map<std::string, int> agent_index;  // by name: one colour per agent in every figure
  std::map<Suite, SuiteData> suites;
  std::map<std::string, nlohmann::json> by_key;  // episodes by "agent/suite/config/seed"
  std::vector<std::string> steps_files;
};

// steps/<agent>/<suite>/<config>/<seed>.jsonl
std::string suite_of_steps(const fs::path& p) { return p.parent_path().parent_path().filename().string(); }
std::string agent_of_steps(const fs::path& p) { return p.parent_path().parent_path().parent_path().filename().string(); }

Results read_results(const std::vector<std::string>& dirs) {
  Results r;
  std::vector<nlohmann::json> episodes;
  for (const auto& dir : dirs) {
    if (!fs::is_directory(dir)) throw FormatError(dir + ": no such results folder");
    for (auto& e : read_episodes(dir + "/episodes.jsonl")) episodes.push_back(std::move(e));
    if (fs::is_directory(dir + "/steps")) {
      for (const auto& entry : fs::recursive_directory_iterator(dir + "/steps")) {
        if (entry.is_regular_file() && entry.path().extension() == ".jsonl") r.steps_files.push_back(entry.path().string());
      }
    }
  }
  if (episodes.empty()) throw FormatError("no episodes in " + dirs.front() + "/episodes.jsonl");
  // Tables, legends and captions name agents by their options, not by the hash in their label.
  const auto names = agent_display_names(episodes);
  for (auto& e : episodes) {
    const Suite suite = parse_suite(e.at("suite").get<std::string>());
    e["agent"] = names.at(e["agent"].get<std::string>());
    r.agent_index.emplace(e["agent"].get<std::string>(), 0);
    r.by_key[e["key"].get<std::string>()] = e;
    r.suites[suite].episodes.push_back(std::move(e));
  }
  int next_index = 0;
  for (auto& [name, index] : r.agent_index) index = next_index++;
  return r;
}

// "random forward_probability=0.34, exploration 3x3, seed 100000"
std::string episode_caption(const nlohmann::json& e) {
  return e["agent"].get<std::string>() + ", " + e["suite"].get<std::string>() + " " + e["config"].get<std::string>() + ", seed " +
         std::to_string(e["seed"].get<std::uint64_t>());
}

// Variety first: the first file of each (agent, suite), suites interleaved; the rest after.
std::vector<std::string> variety_first(std::vector<std::string> steps_files) {
  std::sort(steps_files.begin(), steps_files.end());
  std::map<std::string, std::vector<std::string>> by_suite;
  std::set<std::string> taken;
  std::vector<std::string> rest;
  for (const auto& path : steps_files) {
    const fs::path p(path);
    if (taken.insert(agent_of_steps(p) + "/" + suite_of_steps(p)).second) {
      by_suite[suite_of_steps(p)].push_back(path);
    } else {
      rest.push_back(path);
    }
  }
  std::vector<std::string> ordered;
  for (std::size_t round = 0;; ++round) {
    bool any = false;
    for (const auto& [suite, files] : by_suite) {
      if (round < files.size()) {
        ordered.push_back(files[round]);
        any = true;
      }
    }
    if (!any) break;
  }
  ordered.insert(ordered.end(), rest.begin(), rest.end());
  return ordered;
}

std::string page_head(const std::vector<std::string>& dirs) {
  std::ostringstream html;
  html << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>haif evaluation report</title><style>"
          "body{font-family:sans-serif;max-width:1100px;margin:2em auto;color:#222;line-height:1.4}"
          "table{border-collapse:collapse;margin:0.8em 0}td,th{border:1px solid #bbb;padding:3px 8px;text-align:right}"
          "td:first-child,th:first-child{text-align:left}tr.published td{color:#666;font-style:italic;background:#f6f6f6}"
          "figure{display:inline-block;margin:0.5em;vertical-align:top}figcaption{font-size:0.85em;color:#555}"
          ".note{font-size:0.9em;color:#555}video{max-width:100%}h2{border-bottom:1px solid #ccc;margin-top:2em}</style></head><body>\n";
  html << "<h1>haif evaluation report</h1><p class=\"note\">Results folders:";
  for (const auto& d : dirs) html << " <code>" << html_escape(d) << "</code>";
  html << ". Rows marked <i>as reported</i> are the paper's published figures, not re-run here.</p>\n";
  return html.str();
}

std::string captioned(const std::string& img, const std::string& caption) {
  return "<figure>" + img + "<figcaption>" + caption + "</figcaption></figure>\n";
}

std::string coverage_figures(Gnuplot& gp, const SuiteData& data, const std::vector<std::string>& configs,
                             const std::map<std::string, int>& agent_index) {
  std::string html = "<h3>Coverage vs steps (mean, band: &plusmn; one standard deviation)</h3>\n";
  for (const auto& c : configs) {
    if (c == "all") continue;
    std::vector<std::pair<std::pair<int, std::string>, nlohmann::json>> curves;
    for (const auto& [agent, m] : data.summary.items()) {
      if (m.contains(c)) curves.push_back({{agent_index.at(agent), agent}, m[c]["coverage_curve"]});
    }
    html += captioned(html_png(figures::coverage_vs_steps(gp, "coverage, " + c + " rooms", curves), "coverage " + c), html_escape(c));
  }
  return html;
}

std::string ratio_figures(Gnuplot& gp, Suite suite, const SuiteData& data, const std::vector<std::string>& configs,
                          const std::map<std::string, int>& agent_index) {
  std::string html = "<h3>Steps relative to the oracle (successful episodes)</h3>\n";
  for (const auto& c : configs) {
    std::vector<std::pair<std::pair<int, std::string>, std::vector<double>>> ratios;
    std::map<std::string, std::vector<double>> values;
    for (const auto& e : data.episodes) {
      if (c != "all" && e["config"] != c) continue;
      auto& v = values[e["agent"].get<std::string>()];
      if (e.contains("steps_over_oracle") && e["steps_over_oracle"].is_number()) v.push_back(e["steps_over_oracle"].get<double>());
    }
    for (const auto& [agent, v] : values) ratios.push_back({{agent_index.at(agent), agent}, v});
    html += captioned(html_png(figures::ratio_boxes(gp, std::string(suite_name(suite)) + ", " + c, ratios), "ratios " + c), html_escape(c));
  }
  return html;
}

std::string suite_section(Gnuplot& gp, Suite suite, SuiteData& data, const std::map<std::string, int>& agent_index) {
  data.summary = summarise(data.episodes, suite);
  const auto configs = tables::configs_of(data.summary);
  std::ostringstream html;
  html << "<h2 id=\"" << suite_name(suite) << "\">Suite: " << suite_name(suite) << "</h2><p class=\"note\">"
       << tables::suite_definition(suite) << "</p>\n";
  html << "<h3>Success rate</h3>" << tables::success_table(suite, data.summary, configs);
  html << "<h3>Steps</h3>" << tables::steps_table(suite, data.summary, configs);
  html << "<h3>Failures by cause (all configurations)</h3>" << tables::failure_table(data.summary);
  if (suite == Suite::Detour) html << "<h3>Paths chosen</h3>" << tables::detour_table(data.summary, configs);
  html << robustness_section(gp, data.summary, agent_index);
  if (suite == Suite::Exploration) html << coverage_figures(gp, data, configs, agent_index);
  html << ratio_figures(gp, suite, data, configs, agent_index);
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
  return build_maze(source, episode["seed"].get<std::uint64_t>(), parse_suite(episode.at("suite").get<std::string>()));
}

bool has_haif_diagnostics(const std::vector<nlohmann::json>& steps) {
  for (const auto& s : steps) {
    if (s.contains("diagnostics") && (s["diagnostics"].contains("info_gain") || s["diagnostics"].contains("place_probabilities"))) return true;
  }
  return false;
}

using StepsByKey = std::vector<std::pair<std::string, std::vector<nlohmann::json>>>;

// Draws up to `max_drawn` trajectories; every recorded episode whose steps carry the haif agent's
// diagnostics lands in `haif_episodes`, drawn or not.
std::string trajectories_section(Gnuplot& gp, const Results& results, int max_drawn, StepsByKey& haif_episodes) {
  std::ostringstream html;
  html << "<h2 id=\"trajectories\">Example trajectories</h2><p class=\"note\">True poses from the episodes' steps.jsonl, drawn on the maze "
          "(the line runs through the cells visited).</p>\n";
  int drawn = 0;
  for (const auto& path : variety_first(results.steps_files)) {
    const fs::path p(path);
    const std::string key = agent_of_steps(p) + "/" + suite_of_steps(p) + "/" + p.parent_path().filename().string() + "/" + p.stem().string();
    const auto it = results.by_key.find(key);
    if (it == results.by_key.end()) continue;  // a steps file whose episode line is not recorded (killed run)
    const auto steps = read_steps(path);
    const auto& e = it->second;
    if (has_haif_diagnostics(steps)) haif_episodes.push_back({episode_caption(e), steps});
    if (drawn >= max_drawn) continue;
    html << captioned(html_png(figures::trajectory(gp, maze_of(e), steps), episode_caption(e)),
                      html_escape(episode_caption(e)) + ": " + (e.value("success", false) ? "success" : "failure") + " in " +
                          std::to_string(e["steps"].get<int>()) + " steps");
    ++drawn;
  }
  if (drawn == 0) html << "<p>No steps files (run <code>haif eval</code> with <code>--steps N</code>).</p>\n";
  return html.str();
}

std::string haif_section(Gnuplot& gp, const StepsByKey& haif_episodes) {
  if (haif_episodes.empty()) return "";
  std::ostringstream html;
  html << "<h2 id=\"haif\">haif episodes: information gain and place hypotheses</h2>\n";
  for (const auto& [key, steps] : haif_episodes) {
    html << "<h3>" << html_escape(key) << "</h3>";
    html << "<figure>" << html_png(figures::information_gain(gp, "information gain per step, " + key, steps), "information gain") << "</figure>";
    html << "<figure>" << html_png(figures::place_probabilities(gp, "place hypotheses, " + key, steps), "place probabilities") << "</figure>\n";
  }
  return html.str();
}

std::string videos_section(const std::vector<std::string>& videos) {
  if (videos.empty()) return "";
  std::string html = "<h2 id=\"videos\">Episode videos</h2>\n";
  for (const auto& path : videos) html += captioned(html_video(path), "<code>" + html_escape(path) + "</code>");
  return html;
}

}  // namespace

void build_report(const ReportOptions& options) {
  // A training sweep's report is its lead section alone: its runs hold no episodes.
  if (options.dirs.empty() && !options.lead_section) throw UsageError("name at least one results folder");
  Gnuplot gp;
  Results results = options.dirs.empty() ? Results{} : read_results(options.dirs);
  std::string html = page_head(options.dirs);
  if (options.lead_section) html += options.lead_section(gp);
  for (auto& [suite, data] : results.suites) html += suite_section(gp, suite, data, results.agent_index);
  StepsByKey haif_episodes;
  html += trajectories_section(gp, results, options.max_trajectories, haif_episodes);
  html += haif_section(gp, haif_episodes);
  html += videos_section(options.videos);
  html += "</body></html>\n";
  const fs::path out(options.out);
  if (out.has_parent_path()) ensure_directory(out.parent_path().string());
  write_file_atomic(options.out, html);
}

}  // namespace haif::eval
