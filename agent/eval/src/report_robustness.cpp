#include "report_robustness.hpp"

#include <algorithm>
#include <set>
#include <sstream>
#include <tuple>
#include <vector>

#include "haif/eval/html.hpp"
#include "haif/perturb/perturb_spec.hpp"
#include "report_figures.hpp"
#include "report_tables.hpp"

namespace haif::eval {
namespace {

struct ConfigParts {
  std::string layout, level;
};

// "3x3~moderate-1a2b3c4d" -> {"3x3", "moderate"}; "3x3" -> {"3x3", "none"}.
ConfigParts split_config(const std::string& config) {
  const auto tilde = config.find('~');
  if (tilde == std::string::npos) return {config, "none"};
  const std::string tag = config.substr(tilde + 1);
  const auto dash = tag.rfind('-');
  return {config.substr(0, tilde), dash == std::string::npos ? tag : tag.substr(0, dash)};
}

// The named levels mildest first (with "none" before them), then any other in name order.
std::vector<std::string> ordered_levels(const std::set<std::string>& levels) {
  std::vector<std::string> out;
  if (levels.count("none")) out.push_back("none");
  for (const std::string& name : perturb::level_names()) {
    if (name == "none") continue;
    if (levels.count(name)) out.push_back(name);
  }
  for (const std::string& name : levels) {
    if (std::find(out.begin(), out.end(), name) == out.end()) out.push_back(name);
  }
  return out;
}

const nlohmann::json* metrics_at(const nlohmann::json& configs, const std::string& layout, const std::string& level) {
  for (const auto& [config, m] : configs.items()) {
    const ConfigParts parts = split_config(config);
    if (parts.layout == layout && parts.level == level) return &m;
  }
  return nullptr;
}

// `metric` against the levels, one line per agent (its colour in every figure of the page).
std::string level_figure(Gnuplot& gp, const nlohmann::json& summary, const std::map<std::string, int>& agent_index, const std::string& layout,
                         const std::vector<std::string>& levels, const std::string& metric, const std::string& label, bool rate) {
  std::string script = "set title '" + gnuplot_text(label + " against perturbation, " + layout) + "'\nset ylabel '" +
                       gnuplot_text(label) + "'\nset grid lc rgb '#dddddd'\nset border lc rgb '#555555'\nset key below\n";
  script += rate ? "set yrange [0:1.05]\n" : "set yrange [0:*]\n";
  std::string tics;
  for (std::size_t i = 0; i < levels.size(); ++i) tics += (i ? ", '" : "'") + gnuplot_text(levels[i]) + "' " + std::to_string(i);
  script += "set xtics (" + tics + ")\nset xrange [-0.3:" + std::to_string(static_cast<double>(levels.size()) - 0.7) + "]\n";
  std::string plot;
  for (const auto& [agent, configs] : summary.items()) {
    std::ostringstream data;
    for (std::size_t i = 0; i < levels.size(); ++i) {
      const nlohmann::json* m = metrics_at(configs, layout, levels[i]);
      if (m && m->contains(metric) && (*m)[metric].is_number()) data << i << " " << (*m)[metric].get<double>() << "\n";
    }
    if (data.str().empty()) continue;
    const int index = agent_index.count(agent) ? agent_index.at(agent) : 0;
    const std::string file = gp.data("robust_" + metric + "_" + layout + "_" + std::to_string(index) + ".dat", data.str());
    plot += (plot.empty() ? "plot " : ", ") + file + " using 1:2 with linespoints lw 2 pt 7 lc rgb '" + figures::colour_of(index) + "' title '" +
            gnuplot_text(agent) + "'";
  }
  if (plot.empty()) return "";
  return gp.png(script + plot + "\n", 640, 420);
}

}  // namespace

std::string robustness_section(Gnuplot& gp, const nlohmann::json& summary, const std::map<std::string, int>& agent_index) {
  std::set<std::string> layouts, levels;
  bool perturbed = false;
  for (const auto& [agent, configs] : summary.items()) {
    for (const auto& [config, m] : configs.items()) {
      const ConfigParts parts = split_config(config);
      layouts.insert(parts.layout);
      levels.insert(parts.level);
      perturbed = perturbed || parts.level != "none";
    }
  }
  if (!perturbed) return "";
  const std::vector<std::string> order = ordered_levels(levels);
  std::ostringstream html;
  html << "<h3>Robustness: against the perturbation level</h3><p class=\"note\">Each cell: success (episodes), median steps over the "
          "oracle's. Levels as docs/ROBUSTNESS.md defines them; a configuration's tag names its parameters' hash.</p>\n";
  for (const std::string& layout : layouts) {
    html << "<table><tr><th>" << html_escape(layout) << "</th>";
    for (const auto& level : order) html << "<th>" << html_escape(level) << "</th>";
    html << "</tr>";
    for (const auto& [agent, configs] : summary.items()) {
      html << "<tr><td>" << html_escape(agent) << "</td>";
      for (const auto& level : order) {
        const nlohmann::json* m = metrics_at(configs, layout, level);
        if (!m) {
          html << "<td>&ndash;</td>";
          continue;
        }
        const auto ratio = m->value("steps_over_oracle_median", nlohmann::json());
        html << "<td>" << tables::percent(m->value("success_rate", nlohmann::json())) << " <small>(" << m->value("episodes", 0) << ")</small>"
             << (ratio.is_number() ? " &middot; " + tables::number(ratio) : std::string()) << "</td>";
      }
      html << "</tr>";
    }
    html << "</table>\n";
    for (const auto& [metric, label, rate] : {std::tuple<const char*, const char*, bool>{"success_rate", "success rate", true},
                                              {"steps_over_oracle_median", "steps over the oracle (median)", false}}) {
      const std::string png = level_figure(gp, summary, agent_index, layout, order, metric, label, rate);
      if (!png.empty()) html << "<figure>" << html_png(png, std::string(label) + " against perturbation, " + layout) << "</figure>\n";
    }
  }
  return html.str();
}

}  // namespace haif::eval
