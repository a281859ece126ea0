#include "haif/training/place_evaluation.hpp"

#include <algorithm>
#include <chrono>
#include <set>
#include <sstream>

#include "haif/core/error.hpp"
#include "haif/core/progress.hpp"
#include "haif/core/rng.hpp"
#include "haif/env/environment.hpp"
#include "haif/env/maze.hpp"
#include "haif/models/place_frame.hpp"
#include "haif/training/behaviour.hpp"
#include "haif/training/collector.hpp"
#include "haif/training/place_data.hpp"

namespace haif::training {
namespace {

using View = std::vector<std::uint8_t>;

struct Walk {
  env::Pose start;
  std::vector<env::Pose> world;
  std::vector<View> views;
};

View copy_view(const env::Observation& obs) { return View(obs.rgb.begin(), obs.rgb.end()); }

// The room walk of a place sequence, from `start`, drawing its turns from `rng`.
Walk walk_room(const env::Maze& maze, const env::Pose& start, int views, double forward_probability, Rng& rng) {
  env::Environment environment(maze);
  environment.reset();
  environment.teleport(start);
  auto behaviour = make_behaviour(BehaviourKind::RoomWalk, forward_probability);
  Walk walk;
  walk.start = start;
  for (int t = 0; t < views; ++t) {
    if (t > 0) environment.step(behaviour->next(environment, rng));
    walk.world.push_back(environment.ground_truth().pose);
    walk.views.push_back(copy_view(environment.observation()));
  }
  return walk;
}

std::vector<env::Pose> room_poses(const env::Room& room) {
  std::vector<env::Pose> poses;
  for (int y = room.y0; y <= room.y1; ++y)
    for (int x = room.x0; x <= room.x1; ++x)
      for (int dir = 0; dir < 4; ++dir) poses.push_back({x, y, dir});
  return poses;
}

std::vector<View> true_views(const env::Maze& maze, const std::vector<env::Pose>& poses) {
  env::Environment environment(maze);
  environment.reset();
  std::vector<View> views;
  views.reserve(poses.size());
  for (const env::Pose& p : poses) {
    environment.teleport(p);
    views.push_back(copy_view(environment.observation()));
  }
  return views;
}

std::vector<env::Pose> to_frame(const env::Pose& origin, const std::vector<env::Pose>& poses) {
  std::vector<env::Pose> out;
  out.reserve(poses.size());
  for (const env::Pose& p : poses) out.push_back(models::to_place_frame(origin, p));
  return out;
}

// Mean error of predicted views [i][56][56][3] against truth[i]; `stride` 0 compares one view
// with every truth.
double mean_error(const float* predicted, const std::vector<View>& truth, std::size_t stride = env::kViewBytes) {
  double sum = 0.0;
  for (std::size_t i = 0; i < truth.size(); ++i) sum += view_error(predicted + i * stride, truth[i].data());
  return truth.empty() ? 0.0 : sum / static_cast<double>(truth.size());
}

models::Place belief_of(models::PlaceModel& model, const Walk& walk) {
  models::Place place = model.new_place();
  std::vector<const std::uint8_t*> rgb;
  for (const View& v : walk.views) rgb.push_back(v.data());
  model.add_views(place, rgb, to_frame(walk.start, walk.world));
  return place;
}

// Mean view of training-maze place sequences: the model-free baseline.
std::vector<float> training_mean_view(const PlaceEvalConfig& config) {
  PlaceStreamConfig places;
  places.rooms_rows = config.rooms_rows;
  places.rooms_cols = config.rooms_cols;
  places.room_widths = config.room_widths;
  places.goal_rooms = config.goal_rooms;
  places.forward_probability = config.forward_probability;
  places.mazes = 90000;
  places.validation_mazes = 10000;
  const PlaceStream stream(places, config.views, /*validation=*/true);
  std::vector<double> sum(env::kViewBytes, 0.0);
  constexpr int kSequences = 200;
  std::uint64_t frames = 0;
  for (int i = 0; i < kSequences; ++i) {
    const Sequence s = stream.sequence(0xba5e, static_cast<std::uint64_t>(i));
    for (int t = 0; t < s.frames(); ++t, ++frames)
      for (int p = 0; p < env::kViewBytes; ++p) sum[static_cast<std::size_t>(p)] += s.images[static_cast<std::size_t>(t) * env::kViewBytes + p] / 255.0;
  }
  std::vector<float> mean(env::kViewBytes);
  for (int p = 0; p < env::kViewBytes; ++p) mean[static_cast<std::size_t>(p)] = static_cast<float>(sum[static_cast<std::size_t>(p)] / static_cast<double>(frames));
  return mean;
}

// Openings of a room's wall ring (corners excluded), with the direction pointing into the room.
std::vector<env::Pose> entry_poses(const env::Maze& maze, const env::Room& r) {
  std::vector<env::Pose> out;
  auto consider = [&](int wx, int wy, int dir) {
    if (maze.grid.at(wx, wy).object == env::Object::Wall) return;
    const env::Vec2 f = env::direction_vector(dir);
    out.push_back({wx + f.x, wy + f.y, dir});
  };
  for (int x = r.x0; x <= r.x1; ++x) {
    consider(x, r.y0 - 1, 1);  // north wall, facing south into the room
    consider(x, r.y1 + 1, 3);
  }
  for (int y = r.y0; y <= r.y1; ++y) {
    consider(r.x0 - 1, y, 0);
    consider(r.x1 + 1, y, 2);
  }
  return out;
}

// Room B of a pair: room `room` of `a` changed in one way; false when that room cannot be.
bool make_variant(const env::Maze& a, int room, const std::string& kind, Rng& rng, env::Maze& b) {
  b = a;
  const env::Room& r = a.rooms[static_cast<std::size_t>(room)];
  if (kind == "colour") {
    std::vector<env::Colour> others;
    for (env::Colour c : a.config.room_colours)
      if (c != r.colour) others.push_back(c);
    if (others.empty()) return false;
    const env::Colour colour = others[static_cast<std::size_t>(rng.uniform_int(0, static_cast<std::int64_t>(others.size()) - 1))];
    for (int y = r.y0; y <= r.y1; ++y)
      for (int x = r.x0; x <= r.x1; ++x)
        if (a.grid.at(x, y).object == env::Object::Floor) b.grid.set(x, y, env::Cell{env::Object::Floor, colour, 0});
    b.rooms[static_cast<std::size_t>(room)].colour = colour;
    return true;
  }
  if (kind == "shape") {
    // Openings of the wall ring (corners excluded): walling one up changes where the doors are.
    std::vector<env::Vec2> openings;
    for (int x = r.x0; x <= r.x1; ++x)
      for (int y : {r.y0 - 1, r.y1 + 1}) openings.push_back({x, y});
    for (int y = r.y0; y <= r.y1; ++y)
      for (int x : {r.x0 - 1, r.x1 + 1}) openings.push_back({x, y});
    openings.erase(std::remove_if(openings.begin(), openings.end(), [&](env::Vec2 p) { return a.grid.at(p.x, p.y).object == env::Object::Wall; }),
                   openings.end());
    if (openings.empty()) return false;
    const env::Vec2 p = openings[static_cast<std::size_t>(rng.uniform_int(0, static_cast<std::int64_t>(openings.size()) - 1))];
    b.grid.set(p.x, p.y, env::kWallCell);
    return true;
  }
  // "white_tile": one more white tile on the room's floor.
  std::vector<env::Vec2> floor;
  for (int y = r.y0; y <= r.y1; ++y)
    for (int x = r.x0; x <= r.x1; ++x)
      if (a.grid.at(x, y).object == env::Object::Floor) floor.push_back({x, y});
  if (floor.empty()) return false;
  const env::Vec2 p = floor[static_cast<std::size_t>(rng.uniform_int(0, static_cast<std::int64_t>(floor.size()) - 1))];
  b.grid.set(p.x, p.y, env::kGoalCell);
  return true;
}

ImageRGB view_image(const std::uint8_t* rgb) {
  ImageRGB image(56, 56);
  std::copy(rgb, rgb + env::kViewBytes, image.pixels.begin());
  return image;
}

ImageRGB view_image(const float* rgb) {
  ImageRGB image(56, 56);
  for (int i = 0; i < env::kViewBytes; ++i) image.pixels[static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(std::clamp(rgb[i], 0.0f, 1.0f) * 255.0f + 0.5f);
  return image;
}

}  // namespace

env::Maze place_eval_maze(const PlaceEvalConfig& config, int room_tiles, std::uint64_t seed) {
  env::MazeConfig mc;
  mc.rooms_rows = config.rooms_rows;
  mc.rooms_cols = config.rooms_cols;
  mc.room_tiles = room_tiles;
  mc.goal_rooms = config.goal_rooms;
  mc.max_steps = 1 << 30;
  return env::generate_maze(mc, seed);
}

double view_error(const float* predicted, const std::uint8_t* truth) {
  double sum = 0.0;
  for (int i = 0; i < env::kViewBytes; ++i) {
    const double d = predicted[i] - truth[i] / 255.0;
    sum += d * d;
  }
  return sum / env::kViewBytes;
}

int views_to_plateau(const std::vector<double>& curve, double tolerance) {
  if (curve.empty()) return 0;
  const double last = curve.back(), fall = curve.front() - last;
  for (std::size_t k = 0; k < curve.size(); ++k) {
    if (curve[k] - last <= tolerance * std::max(fall, 0.0)) return static_cast<int>(k) + 1;
  }
  return static_cast<int>(curve.size());
}

bool belief_confused(const std::vector<float>& predicted, const std::vector<View>& own, const std::vector<View>& other) {
  if (own.size() != other.size() || predicted.size() != own.size() * env::kViewBytes) {
    throw UsageError("belief_confused: one predicted view per pose of both rooms expected");
  }
  return mean_error(predicted.data(), other) <= mean_error(predicted.data(), own);
}

namespace {

using PoseSet = std::set<std::tuple<int, int, int>>;

void check_config(const PlaceEvalConfig& config) {
  if (config.mazes < 1 || config.runs < 1 || config.views < 2 || config.confusion_pairs < 0) {
    throw UsageError("eval place: mazes and runs must be >= 1, views >= 2, confusion pairs >= 0");
  }
  if (config.start != "inside" && config.start != "door") throw UsageError("eval place: --start must be inside or door, got " + config.start);
}

// A pose inside a room, or with start "door" one just through a door of that room.
env::Pose draw_start(const PlaceEvalConfig& config, const env::Maze& maze, Rng& rng) {
  env::Pose start = draw_room_pose(maze, rng);
  if (config.start == "door") {
    const std::vector<env::Pose> entries = entry_poses(maze, maze.rooms[static_cast<std::size_t>(maze.room_at(start.x, start.y))]);
    if (!entries.empty()) start = entries[static_cast<std::size_t>(rng.uniform_int(0, static_cast<std::int64_t>(entries.size()) - 1))];
  }
  return start;
}

// The strip's poses: 8 of those the walk never visits, spread over the room.
std::vector<int> strip_poses(const Walk& walk, const std::vector<env::Pose>& poses) {
  PoseSet walked;
  for (const env::Pose& p : walk.world) walked.insert({p.x, p.y, p.dir});
  std::vector<int> never, shown;
  for (std::size_t i = 0; i < poses.size(); ++i)
    if (!walked.count({poses[i].x, poses[i].y, poses[i].dir})) never.push_back(static_cast<int>(i));
  for (std::size_t j = 0; j < 8 && !never.empty(); ++j) shown.push_back(never[j * never.size() / 8]);
  return shown;
}

// A width's running sums: error on unvisited poses after k views, and the mean-view baseline.
struct CurveSums {
  std::vector<double> sum;
  std::vector<int> count;
  double baseline = 0.0;
};

// Fuses the walk's views one by one and scores the belief on the room's unvisited poses after
// each; with `shown` poses, returns the strip's rows (truth, then after 1, 3 and 15 views).
std::vector<ImageRGB> score_walk(models::PlaceModel& model, const Walk& walk, const std::vector<env::Pose>& poses,
                                 const std::vector<View>& truth, const std::vector<int>& shown, CurveSums& sums) {
  const std::vector<env::Pose> local = to_frame(walk.start, poses);
  std::vector<ImageRGB> rows;
  if (!shown.empty()) {
    std::vector<ImageRGB> row;
    for (int i : shown) row.push_back(view_image(truth[static_cast<std::size_t>(i)].data()));
    rows.push_back(concat_horizontal(row));
  }
  PoseSet visited;
  models::Place place = model.new_place();
  for (std::size_t k = 0; k < sums.sum.size(); ++k) {
    const env::Pose& p = walk.world[k];
    visited.insert({p.x, p.y, p.dir});
    model.add_view(place, walk.views[k].data(), models::to_place_frame(walk.start, p));
    std::vector<env::Pose> query;
    std::vector<View> query_truth;
    for (std::size_t i = 0; i < poses.size(); ++i) {
      if (visited.count({poses[i].x, poses[i].y, poses[i].dir})) continue;
      query.push_back(local[i]);
      query_truth.push_back(truth[i]);
    }
    if (query.empty()) continue;
    sums.sum[k] += mean_error(model.predict(place, query).data(), query_truth);
    ++sums.count[k];
    if (!shown.empty() && (k == 0 || k == 2 || k == 14)) {
      std::vector<env::Pose> strip_local;
      for (int i : shown) strip_local.push_back(local[static_cast<std::size_t>(i)]);
      const std::vector<float> predicted = model.predict(place, strip_local);
      std::vector<ImageRGB> row;
      for (std::size_t j = 0; j < shown.size(); ++j) row.push_back(view_image(predicted.data() + j * env::kViewBytes));
      rows.push_back(concat_horizontal(row));
    }
  }
  return rows;
}

WidthCurve width_curve(models::PlaceModel& model, const PlaceEvalConfig& config, int w, const std::vector<float>& mean_view,
                       ProgressBar& bar, ImageRGB& strip) {
  WidthCurve curve;
  curve.room_tiles = w;
  CurveSums sums{std::vector<double>(static_cast<std::size_t>(config.views), 0.0), std::vector<int>(static_cast<std::size_t>(config.views), 0)};
  for (int m = 0; m < config.mazes; ++m) {
    const env::Maze maze = place_eval_maze(config, w, config.first_maze_seed + static_cast<std::uint64_t>(m));
    for (int run = 0; run < config.runs; ++run) {
      Rng rng(derive_seed(config.seed, static_cast<std::uint64_t>(w) << 40 | static_cast<std::uint64_t>(m) << 16 | static_cast<std::uint64_t>(run)));
      const env::Pose start = draw_start(config, maze, rng);
      const Walk walk = walk_room(maze, start, config.views, config.forward_probability, rng);
      const env::Room& room = maze.rooms[static_cast<std::size_t>(maze.room_at(start.x, start.y))];
      const std::vector<env::Pose> poses = room_poses(room);
      const std::vector<View> truth = true_views(maze, poses);
      sums.baseline += mean_error(mean_view.data(), truth, /*stride=*/0);
      const std::vector<int> shown = m == 0 && run == 0 ? strip_poses(walk, poses) : std::vector<int>();
      const std::vector<ImageRGB> rows = score_walk(model, walk, poses, truth, shown, sums);
      if (rows.size() > 1) {
        const ImageRGB block = stack_vertical(rows);
        strip = strip.empty() ? block : stack_vertical({strip, ImageRGB(block.width, 4, 255), block});
      }
      ++curve.runs;
      bar.advance();
    }
  }
  for (std::size_t k = 0; k < sums.sum.size(); ++k) {
    if (sums.count[k] > 0) curve.mse.push_back(sums.sum[k] / sums.count[k]);
  }
  curve.mean_view_baseline = sums.baseline / std::max(curve.runs, 1);
  curve.views_to_plateau = views_to_plateau(curve.mse, config.plateau_tolerance);
  return curve;
}

// One pair of rooms that differ by `kind`, walked with the same turns: adds its two beliefs to
// `counts`, or nothing when no such variant exists or the rooms look the same from every pose.
void score_confusion_pair(models::PlaceModel& model, const PlaceEvalConfig& config, int w, const std::string& kind, int pair,
                          ConfusionCount& counts) {
  const env::Maze a = place_eval_maze(config, w, config.first_maze_seed + static_cast<std::uint64_t>(config.mazes + pair));
  Rng rng(derive_seed(config.seed ^ 0xc0f, static_cast<std::uint64_t>(w) << 40 | static_cast<std::uint64_t>(pair)));
  const int room = static_cast<int>(rng.uniform_int(0, static_cast<std::int64_t>(a.rooms.size()) - 1));
  env::Maze b;
  if (!make_variant(a, room, kind, rng, b)) return;
  const env::Room& r = a.rooms[static_cast<std::size_t>(room)];
  const env::Pose start{static_cast<int>(rng.uniform_int(r.x0, r.x1)), static_cast<int>(rng.uniform_int(r.y0, r.y1)),
                        static_cast<int>(rng.uniform_int(0, 3))};
  const std::uint64_t walk_seed = rng.next_u64();
  Rng walk_a(walk_seed), walk_b(walk_seed);  // the same turns: the same poses in both rooms
  const Walk wa = walk_room(a, start, config.views, config.forward_probability, walk_a);
  const Walk wb = walk_room(b, start, config.views, config.forward_probability, walk_b);
  const std::vector<env::Pose> poses = room_poses(r);
  const std::vector<View> ta = true_views(a, poses), tb = true_views(b, poses);
  std::vector<env::Pose> differing;
  std::vector<View> da, db;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    if (ta[i] == tb[i]) continue;
    differing.push_back(models::to_place_frame(start, poses[i]));
    da.push_back(ta[i]);
    db.push_back(tb[i]);
  }
  if (differing.empty()) return;
  const models::Place pa = belief_of(model, wa), pb = belief_of(model, wb);
  const std::vector<float> pred_a = model.predict(pa, differing), pred_b = model.predict(pb, differing);
  counts.trials += 2;
  counts.confused += belief_confused(pred_a, da, db);
  counts.confused += belief_confused(pred_b, db, da);
}

}  // namespace

PlaceEvalResult evaluate_places(models::PlaceModel& model, const PlaceEvalConfig& config, bool progress) {
  check_config(config);
  const auto begin = std::chrono::steady_clock::now();
  PlaceEvalResult result;
  const std::vector<float> mean_view = training_mean_view(config);
  const auto widths = static_cast<std::uint64_t>(config.room_widths.size());
  ProgressBar bar("eval place", widths * static_cast<std::uint64_t>(2 * config.mazes * config.runs + 3 * config.confusion_pairs), progress);
  for (int w : config.room_widths) {
    result.curves.push_back(width_curve(model, config, w, mean_view, bar, result.strip));
    for (const std::string kind : {"colour", "shape", "white_tile"}) {
      ConfusionCount& counts = result.confusion[kind];  // listed even when no pair is drawn
      for (int pair = 0; pair < config.confusion_pairs; ++pair) {
        bar.advance();
        score_confusion_pair(model, config, w, kind, pair, counts);
      }
    }
  }
  result.place_walks = evaluate_place_walks(model, config, bar);
  bar.finish();
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  return result;
}

nlohmann::json PlaceEvalResult::to_json() const {
  nlohmann::json after3 = nlohmann::json::object(), after15 = nlohmann::json::object(), plateau = nlohmann::json::object();
  nlohmann::json baseline = nlohmann::json::object(), curves_json = nlohmann::json::object(), runs = nlohmann::json::object();
  auto at = [](const WidthCurve& c, int k) { return static_cast<std::size_t>(k) <= c.mse.size() ? nlohmann::json(c.mse[static_cast<std::size_t>(k - 1)]) : nlohmann::json(); };
  for (const WidthCurve& c : curves) {
    const std::string w = std::to_string(c.room_tiles);
    after3[w] = at(c, 3);
    after15[w] = at(c, 15);
    plateau[w] = c.views_to_plateau;
    baseline[w] = c.mean_view_baseline;
    curves_json[w] = c.mse;
    runs[w] = c.runs;
  }
  nlohmann::json out = {{"mse_unvisited_after_3", after3}, {"mse_unvisited_after_15", after15}, {"views_to_plateau", plateau},
                        {"mse_mean_view_baseline", baseline}, {"runs", runs}, {"mse_unvisited_curve", curves_json},
                        {"place_walks", place_walks.to_json()}, {"seconds", seconds}};
  for (const auto& [kind, counts] : confusion) {
    out["room_confusion_" + kind] = counts.rate();
    out["room_confusion_trials_" + kind] = counts.trials;
  }
  return out;
}

std::string PlaceEvalResult::curve_csv() const {
  std::ostringstream out;
  out << "width,views,mse_unvisited,runs\n";
  for (const WidthCurve& c : curves)
    for (std::size_t k = 0; k < c.mse.size(); ++k) out << c.room_tiles << "," << k + 1 << "," << c.mse[k] << "," << c.runs << "\n";
  return out.str();
}

}  // namespace haif::training
