#include "report_figures.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "haif/core/files.hpp"
#include "haif/core/image_io.hpp"
#include "haif/env/environment.hpp"
#include "haif/env/render.hpp"

namespace haif::eval::figures {
namespace {

std::string header(const std::string& title, const std::string& xlabel, const std::string& ylabel) {
  return "set title '" + gnuplot_text(title) + "'\nset xlabel '" + gnuplot_text(xlabel) + "'\nset ylabel '" + gnuplot_text(ylabel) +
         "'\nset grid lc rgb '#dddddd'\nset border lc rgb '#555555'\n";
}

}  // namespace

std::string colour_of(int agent_index) {
  static const char* kPalette[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b", "#e377c2", "#17becf", "#7f7f7f"};
  return kPalette[agent_index % 9];
}

std::string coverage_vs_steps(Gnuplot& gp, const std::string& title,
                              const std::vector<std::pair<std::pair<int, std::string>, nlohmann::json>>& curves) {
  std::string script = header(title, "steps", "fraction of observable cells seen");
  script += "set yrange [0:1.02]\nset key bottom right\nset style fill transparent solid 0.18 noborder\n";
  std::string bands, lines;
  for (const auto& [agent, curve] : curves) {
    if (curve.is_null()) continue;
    const int stride = curve["stride"].get<int>();
    std::ostringstream data;
    for (std::size_t i = 0; i < curve["mean"].size(); ++i) {
      const double m = curve["mean"][i].get<double>(), s = curve["std"][i].get<double>();
      data << i * stride << " " << m << " " << std::max(0.0, m - s) << " " << std::min(1.0, m + s) << "\n";
    }
    const std::string file = gp.data("coverage_" + std::to_string(agent.first) + "_" + std::to_string(std::hash<std::string>{}(title)) + ".dat", data.str());
    const std::string colour = colour_of(agent.first);
    bands += (bands.empty() ? "" : ", ") + file + " using 1:3:4 with filledcurves lc rgb '" + colour + "' notitle";
    lines += ", " + file + " using 1:2 with lines lw 2 lc rgb '" + colour + "' title '" + gnuplot_text(agent.second) + "'";
  }
  script += "plot " + bands + lines + "\n";
  return gp.png(script, 640, 400);
}

std::string ratio_boxes(Gnuplot& gp, const std::string& title,
                        const std::vector<std::pair<std::pair<int, std::string>, std::vector<double>>>& ratios) {
  std::string script = header(title, "", "steps / oracle steps (successful episodes)");
  script += "set style fill solid 0.35 border -1\nset style boxplot outliers pointtype 7\nset style data boxplot\n";
  script += "set logscale y\nset key off\nset pointsize 0.4\n";
  std::string tics, plots;
  int position = 1;
  for (const auto& [agent, values] : ratios) {
    tics += (tics.empty() ? "" : ", ") + std::string("'") + gnuplot_text(agent.second) + "' " + std::to_string(position);
    if (!values.empty()) {
      std::ostringstream data;
      for (const double v : values) data << std::max(v, 1e-3) << "\n";
      const std::string file = gp.data("ratios_" + std::to_string(agent.first) + "_" + std::to_string(std::hash<std::string>{}(title)) + ".dat", data.str());
      plots += (plots.empty() ? "" : ", ") + file + " using (" + std::to_string(position) + "):1:(0.5) lc rgb '" + colour_of(agent.first) + "'";
    }
    ++position;
  }
  script += "set xtics (" + tics + ")\nset xrange [0.4:" + std::to_string(position - 0.4) + "]\n";
  // Agents named by their options ("random forward_probability=0.34") do not fit side by side.
  std::size_t longest = 0;
  for (const auto& [agent, values] : ratios) longest = std::max(longest, agent.second.size());
  if (longest > 10) script += "set xtics rotate by -30 left\n";
  if (plots.empty()) {
    // Nothing succeeded: an empty frame says so rather than failing the report.
    script += "unset logscale y\nset yrange [0:1]\nset label 1 'no successful episode' at graph 0.5, graph 0.5 center\nplot 2 notitle\n";
  } else {
    script += "plot " + plots + "\n";
  }
  // Rotated names reach below and to the right of the last box: the canvas grows by their length.
  const int name_px = longest > 10 ? 6 * static_cast<int>(std::min<std::size_t>(longest, 40)) : 0;
  return gp.png(script, std::max(350, 70 * static_cast<int>(ratios.size()) + 120) + name_px, 300 + name_px * 3 / 4);
}

std::string information_gain(Gnuplot& gp, const std::string& title, const std::vector<nlohmann::json>& steps) {
  std::map<std::string, int> place_index;
  std::ostringstream data;
  for (const auto& s : steps) {
    if (!s.contains("diagnostics") || !s["diagnostics"].contains("info_gain") || !s["diagnostics"]["info_gain"].is_number()) continue;
    const auto& d = s["diagnostics"];
    const std::string place = d.contains("place") ? (d["place"].is_string() ? d["place"].get<std::string>() : d["place"].dump()) : "?";
    const int index = place_index.emplace(place, static_cast<int>(place_index.size())).first->second;
    data << s["step"].get<int>() << " " << d["info_gain"].get<double>() << " " << index << "\n";
  }
  const std::string file = gp.data("info_gain_" + std::to_string(std::hash<std::string>{}(title)) + ".dat", data.str());
  std::string script = header(title, "step", "information gain");
  script += "set key outside right\nset style fill solid 1.0\n";
  std::string plots;
  for (const auto& [place, index] : place_index) {
    plots += (plots.empty() ? "" : ", ") + file + " using ($3==" + std::to_string(index) + " ? $1 : 1/0):2 with impulses lw 2 lc rgb '" +
             colour_of(index) + "' title 'place " + gnuplot_text(place) + "'";
  }
  script += "plot " + plots + "\n";
  return gp.png(script, 720, 320);
}

std::string place_probabilities(Gnuplot& gp, const std::string& title, const std::vector<nlohmann::json>& steps) {
  std::map<std::string, std::ostringstream> series;
  for (const auto& s : steps) {
    if (!s.contains("diagnostics") || !s["diagnostics"].contains("place_probabilities")) continue;
    const auto& p = s["diagnostics"]["place_probabilities"];
    if (!p.is_object()) continue;
    for (const auto& [place, value] : p.items()) {
      if (value.is_number()) series[place] << s["step"].get<int>() << " " << value.get<double>() << "\n";
    }
  }
  std::string script = header(title, "step", "probability of the place hypothesis");
  script += "set yrange [0:1.02]\nset key outside right\n";
  std::string plots;
  int index = 0;
  for (auto& [place, data] : series) {
    const std::string file = gp.data("place_" + std::to_string(index) + "_" + std::to_string(std::hash<std::string>{}(title)) + ".dat", data.str());
    plots += (plots.empty() ? "" : ", ") + file + " using 1:2 with lines lw 2 lc rgb '" + colour_of(index) + "' title 'place " + gnuplot_text(place) + "'";
    ++index;
  }
  script += "plot " + plots + "\n";
  return gp.png(script, 720, 320);
}

std::string trajectory(Gnuplot& gp, const env::Maze& maze, const std::vector<nlohmann::json>& steps) {
  std::vector<env::Pose> poses;
  for (const auto& s : steps) poses.push_back(env::Pose{s["x"].get<int>(), s["y"].get<int>(), s["dir"].get<int>()});
  env::Environment environment(maze, env::RenderMode::SymbolicOnly);
  environment.reset();
  env::MapRenderOptions options;
  options.tile_size = 12;
  options.highlight_view = false;
  options.trajectory = &poses;
  const std::string path = gp.path("trajectory.png");
  write_png(path, env::render_map(environment.current_grid(), poses.empty() ? maze.start : poses.back(), options));
  return read_file(path);
}

}  // namespace haif::eval::figures
