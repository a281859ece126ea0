#include "curves.hpp"

#include <filesystem>
#include <sstream>

#include <nlohmann/json.hpp>

#include "haif/core/files.hpp"

namespace haif::rl {
namespace {

// A column: its header and how a record fills it (empty: the record has no such value).
std::string number(const nlohmann::json& record, const char* key) {
  if (!record.contains(key) || !record[key].is_number()) return "";
  std::ostringstream out;
  out.precision(6);
  out << record[key].get<double>();
  return out.str();
}

std::string ratio(const nlohmann::json& record, const char* top, const char* bottom) {
  if (!record.contains(top) || !record.contains(bottom) || record[bottom].get<double>() <= 0.0) return "";
  std::ostringstream out;
  out.precision(6);
  out << record[top].get<double>() / record[bottom].get<double>();
  return out.str();
}

}  // namespace

void write_curves(const std::string& metrics_path, const std::string& csv_path, std::int64_t frames_per_update) {
  std::string csv =
      "step,frames,split,seconds,frames_per_s,episode_goal_rate,episode_return,episode_length,bonus,extrinsic_reward,loss,"
      "validation_goal_success,validation_return,validation_steps,validation_coverage,validation_explored_90\n";
  if (std::filesystem::exists(metrics_path)) {
    std::istringstream lines(read_file(metrics_path));
    std::string line;
    while (std::getline(lines, line)) {
      const nlohmann::json r = nlohmann::json::parse(line, nullptr, false);
      if (!r.is_object() || !r.contains("step") || !r["step"].is_number_integer()) continue;
      const bool validation = r.value("split", "") == "validation";
      const std::int64_t step = r["step"].get<std::int64_t>();
      csv += std::to_string(step) + "," + std::to_string(step * frames_per_update) + "," + (validation ? "validation" : "training") + ",";
      if (validation) {
        csv += ",,,,,,,," + number(r, "goal_success") + "," + number(r, "return") + "," + number(r, "steps") + "," + number(r, "coverage") +
               "," + number(r, "explored_90") + "\n";
      } else {
        csv += number(r, "seconds") + "," + number(r, "frames_per_s") + "," + ratio(r, "goals", "episodes") + "," +
               ratio(r, "return_sum", "episodes") + "," + ratio(r, "length_sum", "episodes") + "," + number(r, "bonus") + "," +
               number(r, "extrinsic_reward") + "," + number(r, "loss") + ",,,,,\n";
      }
    }
  }
  write_file_atomic(csv_path, csv);
}

}  // namespace haif::rl
