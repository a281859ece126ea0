#include "haif/sweep/sweep_report.hpp"

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>

#include "haif/core/error.hpp"
#include "haif/core/files.hpp"
#include "haif/eval/gnuplot.hpp"
#include "haif/eval/html.hpp"
#include "haif/sweep/checkpoint_quality.hpp"
#include "haif/sweep/collect.hpp"
#include "haif/sweep/store.hpp"
#include "sweep_figures.hpp"

namespace haif::sweep {
namespace {

struct Row {
  std::string id;
  std::map<std::string, std::string> labels;
  nlohmann::json metrics;
};

bool has_metric(const Row& r, const std::string& metric) { return r.metrics.contains(metric) && r.metrics[metric].is_number(); }

// A series is named by the other columns that vary: the agent by its name, an agent's own key
// ("random:forward_probability") as "random forward_probability=0.34".
std::string series_name(const Row& r, const std::vector<std::string>& varying) {
  std::string name;
  auto add = [&name](const std::string& part) { name += (name.empty() ? "" : " ") + part; };
  const auto agent = r.labels.find("agent");
  const bool agent_shown = agent != r.labels.end() && std::find(varying.begin(), varying.end(), "agent") != varying.end();
  for (const auto& c : varying) {
    const std::string& v = r.labels.at(c);
    if (v.empty()) continue;
    const auto colon = c.find(':');
    if (c == "agent") {
      add(v);
    } else if (colon != std::string::npos) {
      const std::string scope = c.substr(0, colon), key = c.substr(colon + 1);
      add((agent_shown && agent->second == scope ? "" : scope + " ") + key + "=" + v);
    } else {
      add(c + "=" + v);
    }
  }
  return name;
}

// `metric` against the values of `key`, a series per configuration of the other columns.
std::string metric_figure(eval::Gnuplot& gp, const std::vector<Row>& rows, const std::vector<std::string>& columns, const std::string& key,
                          const std::string& metric, int figure_index, bool reversed_x = false) {
  std::vector<const Row*> drawn;
  for (const auto& r : rows) {
    if (!r.labels.at(key).empty() && has_metric(r, metric)) drawn.push_back(&r);
  }
  if (drawn.empty()) return "";
  std::vector<std::string> varying;
  for (const auto& c : columns) {
    if (c == key) continue;
    std::set<std::string> values;
    for (const Row* r : drawn) values.insert(r->labels.at(c));
    if (values.size() > 1) varying.push_back(c);
  }
  figures::MetricFigure figure;
  figure.title = metric + " against " + key;
  figure.key = key;
  figure.metric = metric;
  figure.reversed_x = reversed_x;
  figure.rate = metric == "success_rate" || metric == "coverage_mean" || metric == "goal_success" || metric == "coverage" || metric == "explored_90";
  for (const Row* r : drawn) {
    const std::string& x = r->labels.at(key);
    const std::string series = series_name(*r, varying);
    if (std::find(figure.x_values.begin(), figure.x_values.end(), x) == figure.x_values.end()) figure.x_values.push_back(x);
    if (std::find(figure.series.begin(), figure.series.end(), series) == figure.series.end()) figure.series.push_back(series);
    figure.points.push_back({series, x, r->metrics[metric].get<double>()});
  }
  return figures::metric_against_key(gp, figure, figure_index);
}

// One figure per validation measure: every finished training run's validations against its
// updates, from the metrics file its trainer names (relative to the run folder).
std::string learning_curves(eval::Gnuplot& gp, const std::string& dir, const SweepPlan& plan, int& figure_index) {
  std::ostringstream html;
  for (const char* metric : {"goal_success", "coverage", "return"}) {
    figures::MetricFigure figure;
    figure.title = std::string("validation ") + metric + " against updates";
    figure.key = "updates";
    figure.metric = metric;
    figure.rate = std::string(metric) != "return";
    std::set<long long> steps;
    for (const auto& run : plan.runs) {
      if (local_state(dir, run.id) != RunState::Done) continue;
      const nlohmann::json metrics = run_metrics(dir, run.id);
      if (!metrics.contains("metrics_file")) continue;
      std::string series;
      for (const auto& [column, value] : run.labels) series += (series.empty() ? "" : " ") + (column == "method" ? value : column + "=" + value);
      std::istringstream lines(read_file(run_dir(dir, run.id) + "/" + metrics["metrics_file"].get<std::string>()));
      for (std::string line; std::getline(lines, line);) {
        const nlohmann::json record = nlohmann::json::parse(line, nullptr, false);
        if (!record.is_object() || record.value("split", "") != "validation" || !record.contains(metric)) continue;
        const long long step = record.at("step").get<long long>();
        steps.insert(step);
        figure.points.push_back({series, std::to_string(step), record[metric].get<double>()});
      }
      if (std::find(figure.series.begin(), figure.series.end(), series) == figure.series.end()) figure.series.push_back(series);
    }
    if (figure.points.empty()) continue;
    for (const long long step : steps) figure.x_values.push_back(std::to_string(step));
    const std::string png = figures::metric_against_key(gp, figure, figure_index++);
    html << "<figure>" << eval::html_png(png, figure.title) << "</figure>\n";
  }
  const std::string figures = html.str();
  return figures.empty() ? "" : "<h3>Learning curves</h3>\n" + figures;
}

// The checkpoint axis drawn against what each checkpoint's models measured on their own held-out
// data (their cards): "does a better model make a better agent" as a figure, not as names.
std::string checkpoint_quality_section(eval::Gnuplot& gp, const SweepPlan& plan, const std::vector<Row>& rows,
                                       const std::vector<std::string>& figure_metrics, int& figure_index) {
  if (std::find(plan.columns.begin(), plan.columns.end(), "checkpoint") == plan.columns.end()) return "";
  const std::map<std::string, CheckpointQuality> qualities = checkpoint_qualities(plan);
  if (qualities.size() < 2) return "";
  std::ostringstream html;
  html << "<h3>Checkpoints against their models' quality</h3>\n<p class=\"note\">Each checkpoint's figures come from the model cards "
          "beside its weights (<code>haif export</code>): lower is better, so the axes below fall to the right.</p>\n"
          "<table><tr><th>checkpoint</th><th>ego steps</th><th>"
       << eval::html_escape(kEgoQualityName) << "</th><th>place steps</th><th>" << eval::html_escape(kAlloQualityName) << "</th></tr>\n";
  auto cell = [](const ModelQuality& q) {
    return "<td>" + (q.step >= 0 ? std::to_string(q.step) : std::string("&ndash;")) + "</td><td>" +
           (q.error ? figures::short_number(*q.error) : "&ndash; (" + eval::html_escape(q.problem) + ")") + "</td>";
  };
  for (const auto& [name, q] : qualities) html << "<tr><td>" << eval::html_escape(name) << "</td>" << cell(q.ego) << cell(q.allo) << "</tr>\n";
  html << "</table>\n";
  std::vector<std::string> columns;
  for (const auto& c : plan.columns) {
    if (c != "checkpoint") columns.push_back(c);
  }
  for (const bool ego : {true, false}) {
    const std::string key = ego ? kEgoQualityName : kAlloQualityName;
    std::vector<Row> drawn;
    for (const auto& r : rows) {
      const auto name = r.labels.find("checkpoint");
      if (name == r.labels.end() || !qualities.count(name->second)) continue;
      const ModelQuality& q = ego ? qualities.at(name->second).ego : qualities.at(name->second).allo;
      if (!q.error) continue;
      Row copy = r;
      copy.labels.erase("checkpoint");
      copy.labels[key] = figures::short_number(*q.error);
      drawn.push_back(std::move(copy));
    }
    if (drawn.empty()) continue;
    std::vector<std::string> with_key = columns;
    with_key.push_back(key);
    for (const auto& metric : figure_metrics) {
      const std::string png = metric_figure(gp, drawn, with_key, key, metric, figure_index++, true);
      if (!png.empty()) html << "<figure>" << eval::html_png(png, metric + " against " + key) << "</figure>\n";
    }
  }
  return html.str();
}

}  // namespace

bool is_sweep_dir(const std::string& dir) { return std::filesystem::is_regular_file(dir + "/sweep.json"); }

bool is_training_sweep(const std::string& dir) { return is_training_plan(read_plan(dir)); }

std::vector<std::string> finished_run_dirs(const std::string& dir) {
  const SweepPlan plan = read_plan(dir);
  std::vector<std::string> out;
  for (const auto& run : plan.runs) {
    // A training run holds no episodes: the sweep's own section reports it.
    if (!is_training_run(run) && local_state(dir, run.id) == RunState::Done) out.push_back(run_dir(dir, run.id));
  }
  return out;
}

std::string sweep_report_section(const std::string& dir, eval::Gnuplot& gp) {
  const SweepPlan plan = read_plan(dir);
  std::vector<Row> rows;
  for (const auto& run : plan.runs) {
    if (local_state(dir, run.id) != RunState::Done) continue;
    Row row;
    row.id = run.id;
    for (const auto& [column, value] : run.labels) row.labels[column] = value;
    row.metrics = run_metrics(dir, run.id);
    rows.push_back(std::move(row));
  }
  if (rows.empty()) throw FormatError(dir + ": no run of the sweep has finished");
  std::ostringstream html;
  html << "<h2 id=\"sweep\">Sweep " << eval::html_escape(dir) << "</h2><p class=\"note\">" << rows.size() << " of " << plan.runs.size()
       << " runs finished (<code>sweep.csv</code>; a run's id names its folder <code>runs/ID</code>).</p>\n<table><tr><th>id</th>";
  for (const auto& c : plan.columns) html << "<th>" << eval::html_escape(c) << "</th>";
  // A training sweep's rows are validations of the trained policies, with their own measures.
  const bool training = is_training_plan(plan);
  const std::vector<std::string> table_metrics = training ? std::vector<std::string>{"frames", "frames_per_s", "episodes", "goal_success", "coverage", "explored_90"}
                                                          : std::vector<std::string>{"episodes", "success_rate", "steps_over_oracle_median", "coverage_mean"};
  const std::vector<std::string> figure_metrics = training ? std::vector<std::string>{"goal_success", "coverage", "explored_90"}
                                                           : std::vector<std::string>{"success_rate", "steps_over_oracle_median", "coverage_mean"};
  html << (training ? "<th>frames</th><th>frames/s</th><th>validation episodes</th><th>goal success</th><th>coverage</th><th>&ge; 90 % seen</th></tr>\n"
                    : "<th>episodes</th><th>success</th><th>steps / oracle (median)</th><th>coverage</th></tr>\n");
  for (const auto& r : rows) {
    html << "<tr><td><code>" << eval::html_escape(r.id) << "</code></td>";
    for (const auto& c : plan.columns) html << "<td>" << eval::html_escape(r.labels.at(c)) << "</td>";
    for (const auto& m : table_metrics) {
      html << "<td>" << (r.metrics.contains(m) && !r.metrics[m].is_null() ? r.metrics[m].dump() : "&ndash;") << "</td>";
    }
    html << "</tr>\n";
  }
  html << "</table>\n";
  int figure = 0;
  for (const auto& key : plan.columns) {
    std::set<std::string> distinct;
    for (const auto& r : rows) {
      if (!r.labels.at(key).empty()) distinct.insert(r.labels.at(key));
    }
    if (distinct.size() < 2) continue;
    html << "<h3>Swept: " << eval::html_escape(key) << "</h3>\n";
    for (const auto& metric : figure_metrics) {
      const std::string png = metric_figure(gp, rows, plan.columns, key, metric, figure++);
      if (!png.empty()) html << "<figure>" << eval::html_png(png, metric + " against " + key) << "</figure>\n";
    }
  }
  if (training) html << learning_curves(gp, dir, plan, figure);
  if (!training) html << checkpoint_quality_section(gp, plan, rows, figure_metrics, figure);
  return html.str();
}

}  // namespace haif::sweep
