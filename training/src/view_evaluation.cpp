#include "haif/training/view_evaluation.hpp"

#include <cmath>
#include <cstdlib>

#include "haif/core/rng.hpp"
#include "haif/env/observation.hpp"
#include "haif/models/view_reader_model.hpp"

namespace haif::training {

std::vector<ViewLevelScore> evaluate_view_reader(const models::ViewReader& reader, const ViewTrainConfig& config, const ViewEvalConfig& eval) {
  const int unseen = models::view_reader_class(env::Object::Unseen);
  const int wall = models::view_reader_class(env::Object::Wall);
  const int floor = models::view_reader_class(env::Object::Floor);
  std::vector<ViewLevelScore> scores;
  for (std::size_t level = 0; level < config.perturb.size(); ++level) {
    ViewLevelScore score;
    score.perturb = config.perturb[level];
    const ViewBatch batch = draw_view_batch(config, derive_seed(eval.seed, level), eval.first_maze_seed, eval.mazes, eval.walks, static_cast<int>(level));
    for (int v = 0; v < batch.size(); ++v) {
      const models::ViewReading reading = reader.read(batch.images.data() + static_cast<std::size_t>(v) * env::kViewBytes);
      for (int i = 0; i < env::kViewTiles; ++i) {
        for (int j = 0; j < env::kViewTiles; ++j) {
          const int label = static_cast<int>(batch.labels[static_cast<std::size_t>(v * 49 + j * env::kViewTiles + i)]);
          const auto k = static_cast<std::size_t>(i * env::kViewTiles + j);
          const int read = models::view_reader_class(reading.objects[k]);
          ++score.cells;
          score.right += read == label;
          score.unsure += reading.confidence[k] < 0.9f;
          if (label != unseen) {
            ++score.shown;
            score.shown_right += read == label;
          }
          if (label == wall) {
            ++score.walls;
            score.walls_read_open += read != wall && read != unseen;
          }
          if (label == floor) {
            ++score.floors;
            double error = 0.0;
            for (int c = 0; c < 3; ++c) {
              const float truth = batch.colours[static_cast<std::size_t>(v * 147 + (c * env::kViewTiles + j) * env::kViewTiles + i)] * 255.0f;
              error += std::abs(std::round(truth) - static_cast<float>(reading.colours[k][static_cast<std::size_t>(c)]));
            }
            score.colour_error += error / 3.0;
            score.colours_off += error > 48.0;
          }
        }
      }
    }
    scores.push_back(score);
  }
  return scores;
}

nlohmann::json view_scores_json(const std::vector<ViewLevelScore>& scores) {
  nlohmann::json out = nlohmann::json::object();
  const auto ratio = [](std::int64_t a, std::int64_t b) { return b > 0 ? static_cast<double>(a) / static_cast<double>(b) : 0.0; };
  for (const ViewLevelScore& s : scores) {
    const std::string key = view_level_key(s.perturb);
    out["accuracy_" + key] = ratio(s.right, s.cells);
    out["shown_accuracy_" + key] = ratio(s.shown_right, s.shown);
    out["wall_read_open_" + key] = ratio(s.walls_read_open, s.walls);
    out["colour_error_" + key] = s.floors > 0 ? s.colour_error / static_cast<double>(s.floors) : 0.0;
    out["colour_off_" + key] = ratio(s.colours_off, s.floors);
    out["unsure_" + key] = ratio(s.unsure, s.cells);
  }
  return out;
}

}  // namespace haif::training
