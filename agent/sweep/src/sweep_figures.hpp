#pragma once
// The sweep section's figures (private to sweep_report.cpp): one metric against the values of
// one swept key, a series per configuration of the other keys that vary.
#include <string>
#include <vector>

#include "haif/eval/gnuplot.hpp"

namespace haif::sweep::figures {

struct Point {
  std::string series;  // "" when no other key varies
  std::string x;       // the swept key's value
  double y = 0.0;
};

struct MetricFigure {
  std::string title, key, metric;
  bool rate = false;                  // drawn on [0, 1]
  bool reversed_x = false;            // numbers drawn falling to the right (an error: better to the right)
  std::vector<std::string> x_values;  // in table order
  std::vector<std::string> series;    // in table order
  std::vector<Point> points;
};

// `v` to 3 significant digits, as the figures label their points.
std::string short_number(double v);

// PNG bytes: grouped bars (with their values written on them) when the key's values are
// categories, lines with markers when they are all numbers. The legend goes below the plot,
// which keeps its size whatever the number of series.
std::string metric_against_key(eval::Gnuplot& gp, const MetricFigure& figure, int figure_index);

}  // namespace haif::sweep::figures
