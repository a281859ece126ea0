#include "haif/eval/published.hpp"

namespace haif::eval {

const std::vector<PublishedColumn>& published_exploration() {
  static const std::vector<PublishedColumn> table = {
      {"haif (paper)", {{"3x3", 93}, {"3x4", 94}, {"4x4", 91}, {"4x5", 81}}},
      {"C-BET", {{"3x3", 81}, {"3x4", 87}, {"4x4", 81}, {"4x5", 74}}},
      {"RND", {{"3x3", 16}, {"3x4", 16}, {"4x4", 26}, {"4x5", 7}}},
      {"Curiosity", {{"3x3", 32}, {"3x4", 19}, {"4x4", 16}, {"4x5", 23}}},
      {"Count (RL)", {{"3x3", 13}, {"3x4", 0}, {"4x4", 0}, {"4x5", 3}}},
  };
  return table;
}

const std::vector<PublishedColumn>& published_goal() {
  static const std::vector<PublishedColumn> table = {
      {"Oracle", {{"all", 100}}},    {"haif (paper)", {{"all", 89}}},
      {"C-BET", {{"all", 86}}},      {"RND", {{"all", 81}}},
      {"Curiosity", {{"all", 79}}},  {"haif with prior (paper)", {{"all", 76}}},
      {"DreamerV3", {{"all", 72}}},  {"Count (RL)", {{"all", 31}}},
  };
  return table;
}

}  // namespace haif::eval
