#include "sweep_figures.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <sstream>

namespace haif::sweep::figures {
namespace {

constexpr int kWidth = 760, kPlotHeight = 380, kLegendRow = 20;

const char* colour(std::size_t i) {
  static const char* kPalette[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b", "#e377c2", "#17becf", "#7f7f7f"};
  return kPalette[i % 9];
}

bool numeric(const std::string& text) {
  if (text.empty()) return false;
  char* end = nullptr;
  std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size();
}

// A series without a name of its own is named after its only x value (the one agent it is),
// else after the defaults it runs with.
std::vector<std::string> legend_names(const MetricFigure& f) {
  std::vector<std::string> names;
  for (const auto& s : f.series) {
    if (!s.empty()) {
      names.push_back(s);
      continue;
    }
    std::vector<std::string> xs;
    for (const auto& p : f.points) {
      if (p.series == s && std::find(xs.begin(), xs.end(), p.x) == xs.end()) xs.push_back(p.x);
    }
    names.push_back(xs.size() == 1 ? xs.front() : "other keys at their defaults");
  }
  return names;
}

std::string frame(const MetricFigure& f, std::size_t legend_entries) {
  std::string script = "set title '" + eval::gnuplot_text(f.title) + "'\nset xlabel '" + eval::gnuplot_text(f.key) + "'\nset ylabel '" +
                       eval::gnuplot_text(f.metric) + "'\nset grid ytics lc rgb '#dddddd'\nset border 3 lc rgb '#555555'\nset tics nomirror\n";
  script += f.rate ? "set yrange [0:1]\nset ytics 0, 0.2, 1\n" : "set yrange [0:*]\n";
  if (legend_entries > 1) {
    script += "set key below center vertical maxrows " + std::to_string(legend_entries) + " height 1 noautotitle\n";
  } else {
    script += "set key off\n";
  }
  return script;
}

int height_for(std::size_t legend_entries) { return kPlotHeight + (legend_entries > 1 ? kLegendRow * static_cast<int>(legend_entries) + 20 : 0); }

std::string bars(eval::Gnuplot& gp, const MetricFigure& f, int figure_index) {
  const std::vector<std::string> names = legend_names(f);
  // Within a group only the series that have a value there, centred on the group.
  std::size_t widest = 1;
  std::map<std::string, std::vector<std::size_t>> in_group;
  for (const auto& x : f.x_values) {
    for (std::size_t s = 0; s < f.series.size(); ++s) {
      for (const auto& p : f.points) {
        if (p.x == x && p.series == f.series[s]) {
          in_group[x].push_back(s);
          break;
        }
      }
    }
    widest = std::max(widest, in_group[x].size());
  }
  const double width = 0.8 / static_cast<double>(widest);
  std::vector<std::ostringstream> data(f.series.size());
  std::ostringstream labels;
  std::string tics;
  for (std::size_t g = 0; g < f.x_values.size(); ++g) {
    const auto& members = in_group[f.x_values[g]];
    tics += (g ? ", '" : "'") + eval::gnuplot_text(f.x_values[g]) + "' " + std::to_string(g);
    for (std::size_t k = 0; k < members.size(); ++k) {
      const double x = static_cast<double>(g) + (static_cast<double>(k) - (static_cast<double>(members.size()) - 1) / 2) * width;
      for (const auto& p : f.points) {
        if (p.x != f.x_values[g] || p.series != f.series[members[k]]) continue;
        data[members[k]] << x << " " << p.y << "\n";
        labels << x << " " << p.y << " \"" << short_number(p.y) << "\"\n";
      }
    }
  }
  std::string script = frame(f, f.series.size());
  script += "set xtics (" + tics + ")\nset xrange [-0.6:" + std::to_string(static_cast<double>(f.x_values.size()) - 0.4) + "]\n";
  script += "set style fill solid 0.85 border lc rgb '#333333'\nset boxwidth " + std::to_string(width * 0.92) + " absolute\n";
  std::string plot;
  for (std::size_t s = 0; s < f.series.size(); ++s) {
    const std::string file = gp.data("sweep_" + std::to_string(figure_index) + "_" + std::to_string(s) + ".dat", data[s].str());
    plot += (plot.empty() ? "plot " : ", ") + file + " using 1:2 with boxes lc rgb '" + colour(s) + "' title '" + eval::gnuplot_text(names[s]) + "'";
  }
  const std::string label_file = gp.data("sweep_" + std::to_string(figure_index) + "_labels.dat", labels.str());
  plot += ", " + label_file + " using 1:2:3 with labels offset 0,0.7 font ',9' notitle";
  return gp.png(script + plot + "\n", kWidth, height_for(f.series.size()));
}

std::string lines(eval::Gnuplot& gp, const MetricFigure& f, int figure_index) {
  const std::vector<std::string> names = legend_names(f);
  double low = 0, high = 0;
  std::string tics;
  for (std::size_t i = 0; i < f.x_values.size(); ++i) {
    const double x = std::strtod(f.x_values[i].c_str(), nullptr);
    low = i ? std::min(low, x) : x;
    high = i ? std::max(high, x) : x;
    tics += (i ? ", '" : "'") + eval::gnuplot_text(f.x_values[i]) + "' " + f.x_values[i];
  }
  const double pad = high > low ? 0.06 * (high - low) : 0.5;
  std::string script = frame(f, f.series.size());
  const std::string from = short_number(f.reversed_x ? high + pad : low - pad), to = short_number(f.reversed_x ? low - pad : high + pad);
  script += "set xtics (" + tics + ")\nset xrange [" + from + ":" + to + "]\n";
  std::string plot;
  for (std::size_t s = 0; s < f.series.size(); ++s) {
    std::vector<std::pair<double, double>> points;
    for (const auto& p : f.points) {
      if (p.series == f.series[s]) points.emplace_back(std::strtod(p.x.c_str(), nullptr), p.y);
    }
    std::sort(points.begin(), points.end());
    std::ostringstream data;
    for (const auto& [x, y] : points) data << x << " " << y << " \"" << short_number(y) << "\"\n";
    const std::string file = gp.data("sweep_" + std::to_string(figure_index) + "_" + std::to_string(s) + ".dat", data.str());
    plot += (plot.empty() ? "plot " : ", ") + file + " using 1:2 with linespoints lw 2 pt 7 ps 1.3 lc rgb '" + colour(s) + "' title '" +
            eval::gnuplot_text(names[s]) + "', " + file + " using 1:2:3 with labels offset 0,1 font ',9' notitle";
  }
  return gp.png(script + plot + "\n", kWidth, height_for(f.series.size()));
}

}  // namespace

std::string short_number(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.3g", v);
  return buffer;
}

std::string metric_against_key(eval::Gnuplot& gp, const MetricFigure& figure, int figure_index) {
  bool all_numeric = true;
  for (const auto& v : figure.x_values) all_numeric = all_numeric && numeric(v);
  return all_numeric ? lines(gp, figure, figure_index) : bars(gp, figure, figure_index);
}

}  // namespace haif::sweep::figures
