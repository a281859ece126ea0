#include "haif/sweep/sweep_report.hpp"

#include <filesystem>
#include <map>
#include <set>
#include <sstream>

#include "haif/core/error.hpp"
#include "haif/eval/gnuplot.hpp"
#include "haif/eval/html.hpp"
#include "haif/sweep/collect.hpp"
#include "haif/sweep/store.hpp"

namespace haif::sweep {
namespace {

struct Row {
  std::map<std::string, std::string> labels;
  nlohmann::json metrics;
};

bool numeric(const std::string& text) {
  if (text.empty()) return false;
  char* end = nullptr;
  std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size();
}

// One figure: `metric` against the values of `key`, a line per configuration of the others.
std::string metric_figure(eval::Gnuplot& gp, const std::vector<Row>& rows, const std::vector<std::string>& columns, const std::string& key,
                          const std::string& metric, int figure_index) {
  std::vector<std::string> values;  // in table order
  for (const auto& r : rows) {
    const std::string& v = r.labels.at(key);
    if (!v.empty() && std::find(values.begin(), values.end(), v) == values.end()) values.push_back(v);
  }
  bool all_numeric = true;
  for (const auto& v : values) all_numeric = all_numeric && numeric(v);
  std::map<std::string, std::vector<std::pair<double, double>>> lines;
  std::vector<std::string> line_order;
  for (const auto& r : rows) {
    const std::string& v = r.labels.at(key);
    if (v.empty() || !r.metrics.contains(metric) || !r.metrics[metric].is_number()) continue;
    std::string name;
    for (const auto& c : columns) {
      if (c == key || r.labels.at(c).empty()) continue;
      name += (name.empty() ? "" : " ") + c + "=" + r.labels.at(c);
    }
    if (!lines.count(name)) line_order.push_back(name);
    const double x = all_numeric ? std::strtod(v.c_str(), nullptr)
                                 : static_cast<double>(std::find(values.begin(), values.end(), v) - values.begin());
    lines[name].emplace_back(x, r.metrics[metric].get<double>());
  }
  if (lines.empty()) return "";
  std::string script = "set title '" + eval::gnuplot_text(metric + " against " + key) + "'\nset xlabel '" + eval::gnuplot_text(key) + "'\nset ylabel '" +
                       eval::gnuplot_text(metric) + "'\nset grid lc rgb '#dddddd'\nset key outside right top\nset offsets 0.05, 0.05, 0, 0\n";
  if (!all_numeric) {
    script += "set xtics (";
    for (std::size_t i = 0; i < values.size(); ++i) script += (i ? ", '" : "'") + eval::gnuplot_text(values[i]) + "' " + std::to_string(i);
    script += ")\n";
  }
  std::string plot;
  int n = 0;
  for (const auto& name : line_order) {
    auto points = lines[name];
    std::sort(points.begin(), points.end());
    std::ostringstream data;
    for (const auto& [x, y] : points) data << x << " " << y << "\n";
    const std::string file = gp.data("sweep_" + std::to_string(figure_index) + "_" + std::to_string(n++) + ".dat", data.str());
    plot += (plot.empty() ? "plot " : ", ") + file + " using 1:2 with linespoints lw 2 pt 7 title '" + eval::gnuplot_text(name.empty() ? "all" : name) + "'";
  }
  return gp.png(script + plot + "\n", 760, 380);
}

}  // namespace

bool is_sweep_dir(const std::string& dir) { return std::filesystem::is_regular_file(dir + "/sweep.json"); }

std::vector<std::string> finished_run_dirs(const std::string& dir) {
  const SweepPlan plan = read_plan(dir);
  std::vector<std::string> out;
  for (const auto& run : plan.runs) {
    if (local_state(dir, run.id) == RunState::Done) out.push_back(run_dir(dir, run.id));
  }
  return out;
}

std::string sweep_report_section(const std::string& dir, eval::Gnuplot& gp) {
  const SweepPlan plan = read_plan(dir);
  std::vector<Row> rows;
  for (const auto& run : plan.runs) {
    if (local_state(dir, run.id) != RunState::Done) continue;
    Row row;
    for (const auto& [column, value] : run.labels) row.labels[column] = value;
    row.metrics = run_metrics(dir, run.id);
    rows.push_back(std::move(row));
  }
  if (rows.empty()) throw FormatError(dir + ": no run of the sweep has finished");
  std::ostringstream html;
  html << "<h2 id=\"sweep\">Sweep " << eval::html_escape(dir) << "</h2><p class=\"note\">" << rows.size() << " of " << plan.runs.size()
       << " runs finished (<code>sweep.csv</code>).</p>\n<table><tr>";
  for (const auto& c : plan.columns) html << "<th>" << eval::html_escape(c) << "</th>";
  html << "<th>episodes</th><th>success</th><th>steps / oracle (median)</th><th>coverage</th></tr>\n";
  for (const auto& r : rows) {
    html << "<tr>";
    for (const auto& c : plan.columns) html << "<td>" << eval::html_escape(r.labels.at(c)) << "</td>";
    for (const char* m : {"episodes", "success_rate", "steps_over_oracle_median", "coverage_mean"}) {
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
    for (const char* metric : {"success_rate", "steps_over_oracle_median"}) {
      const std::string png = metric_figure(gp, rows, plan.columns, key, metric, figure++);
      if (!png.empty()) html << "<figure>" << eval::html_png(png, std::string(metric) + " against " + key) << "</figure>\n";
    }
  }
  return html.str();
}

}  // namespace haif::sweep
