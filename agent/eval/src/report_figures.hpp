#pragma once
// The report's figures (private to the report): each returns PNG bytes drawn by gnuplot, or by
// the environment's map renderer for trajectories.
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "haif/env/maze.hpp"
#include "haif/eval/gnuplot.hpp"

namespace haif::eval::figures {

// One line colour per agent, stable across figures.
std::string colour_of(int agent_index);

// Mean coverage (line) and mean +- std (band) against steps, one agent per curve;
// `curves` pairs (agent index, name) with summary.json's coverage_curve objects.
std::string coverage_vs_steps(Gnuplot& gp, const std::string& title,
                              const std::vector<std::pair<std::pair<int, std::string>, nlohmann::json>>& curves);

// Box plot (with the points) of steps relative to the oracle, one box per agent.
std::string ratio_boxes(Gnuplot& gp, const std::string& title,
                        const std::vector<std::pair<std::pair<int, std::string>, std::vector<double>>>& ratios);

// Per step of a haif episode: information gain, coloured by the place the agent believes in.
std::string information_gain(Gnuplot& gp, const std::string& title, const std::vector<nlohmann::json>& steps);
// Per step: probability of each place hypothesis.
std::string place_probabilities(Gnuplot& gp, const std::string& title, const std::vector<nlohmann::json>& steps);

// The maze with the episode's true trajectory drawn on it.
std::string trajectory(Gnuplot& gp, const env::Maze& maze, const std::vector<nlohmann::json>& steps);

}  // namespace haif::eval::figures
