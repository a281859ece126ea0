// `haif run`: one episode of the haif agent (or any agent) with everything written down:
// DIR/summary.json (the harness's episode record), DIR/steps.jsonl (true and believed pose,
// place, hypotheses, information gain, policy, G, mechanism per step; no wall-clock times, so the
// same seed gives the same bytes), DIR/timing.jsonl (decision ms per step) and a video.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>

#include <opencv2/imgproc.hpp>

#include "../agent_options.hpp"
#include "../seed_check.hpp"
#include "../command_registry.hpp"
#include "../maze_sources.hpp"
#include "../perturb_options.hpp"
#include "haif/active/active_agent.hpp"
#include "haif/core/error.hpp"
#include "haif/core/files.hpp"
#include "haif/core/output_lock.hpp"
#include "haif/core/stop.hpp"
#include "haif/core/progress.hpp"
#include "haif/core/video.hpp"
#include "haif/env/environment.hpp"
#include "haif/env/maze_config.hpp"
#include "haif/env/render.hpp"
#include "haif/eval/episode.hpp"

namespace haif::tools {
namespace cmd_run {

struct RunOptions {
  std::string task = "explore";
  std::string agent = "haif";
  std::string rooms = "4x5";
  std::string map;  // a map file instead of --rooms
  bool rooms_given = false;  // --rooms on the command line (not its default)
  int room_size = 4;
  std::uint64_t seed = 100000;
  std::string out;
  std::string video;  // default DIR/episode.mp4
  bool no_video = false;
  int threads = 1;
  bool quiet = false;
  HaifAgentFlags haif;
  PerturbFlag perturb;
};

eval::Suite suite_of(const std::string& task) {
  if (task == "explore") return eval::Suite::Exploration;
  if (task == "goal") return eval::Suite::Goal;
  if (task == "explore-then-goal") return eval::Suite::ExploreThenGoal;
  if (task == "goal-with-prior") return eval::Suite::GoalWithPrior;
  // The changed mazes (docs/ROBUSTNESS.md): the video shows the maze as it is at each step.
  if (task == "repaint") return eval::Suite::Repaint;
  if (task == "door-closes") return eval::Suite::DoorCloses;
  if (task == "detour") return eval::Suite::Detour;
  throw UsageError("--task: expected explore, goal, explore-then-goal, goal-with-prior, repaint, door-closes or detour, got '" + task + "'");
}

cv::Mat to_mat(const ImageRGB& image) {
  cv::Mat rgb(image.height, image.width, CV_8UC3, const_cast<std::uint8_t*>(image.pixels.data()));
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  return bgr;
}

// Fits `image` into a w x h box of the frame, keeping its aspect, on black.
void paste(cv::Mat& frame, const ImageRGB& image, int x, int y, int w, int h) {
  if (image.empty()) return;
  const cv::Mat source = to_mat(image);
  const double scale = std::min(static_cast<double>(w) / source.cols, static_cast<double>(h) / source.rows);
  const int sw = std::max(1, static_cast<int>(source.cols * scale)), sh = std::max(1, static_cast<int>(source.rows * scale));
  cv::Mat scaled;
  cv::resize(source, scaled, cv::Size(sw, sh), 0, 0, scale >= 1.0 ? cv::INTER_NEAREST : cv::INTER_AREA);
  scaled.copyTo(frame(cv::Rect(x + (w - sw) / 2, y + (h - sh) / 2, sw, sh)));
}

void label(cv::Mat& frame, const std::string& text, int x, int y) {
  cv::putText(frame, text, cv::Point(x, y), cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(230, 230, 230), 1, cv::LINE_AA);
}

// Wraps the agent for the recording: it is registered as privileged so that the *recorder* can
// draw the true maze and trajectory; the wrapped agent never sees the environment.
class RecordingAgent : public agent::Agent {
 public:
  RecordingAgent(std::unique_ptr<agent::Agent> inner, const env::Environment* environment, VideoWriter* video, ProgressBar* progress,
                 std::vector<double>* decision_ms, bool perturbed)
      : inner_(std::move(inner)), environment_(environment), video_(video), progress_(progress), decision_ms_(decision_ms),
        perturbed_(perturbed) {
    active_ = dynamic_cast<active::ActiveAgent*>(inner_.get());
  }
  std::string name() const override { return inner_->name(); }
  void begin_episode(const agent::TaskInfo& task, const env::Observation& first) override {
    task_ = task;
    inner_->begin_episode(task, first);
  }
  void change_task(const agent::TaskInfo& task, const env::Observation& current) override {
    task_ = task;
    inner_->change_task(task, current);
  }
  agent::StepOutput act(const env::Observation& observation) override {
    const auto start = std::chrono::steady_clock::now();
    agent::StepOutput out = inner_->act(observation);
    decision_ms_->push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    if (video_ != nullptr) write_frame(observation, out);
    if (progress_ != nullptr) progress_->advance();
    return out;
  }

  static constexpr int kWidth = 960, kHeight = 500;

 private:
  void write_frame(const env::Observation& observation, const agent::StepOutput& out) {
    const env::Pose pose = environment_->ground_truth().pose;
    trajectory_.push_back(pose);
    cv::Mat frame(kHeight, kWidth, CV_8UC3, cv::Scalar(24, 24, 24));
    env::MapRenderOptions render;
    render.tile_size = 16;
    render.trajectory = &trajectory_;
    ImageRGB maze = env::render_map(environment_->current_grid(), pose, render);
    if (active_ != nullptr) active_->draw_map_over(maze, pose, render.tile_size);
    paste(frame, maze, 0, 20, 480, 460);
    ImageRGB view(env::kViewPixels, env::kViewPixels);
    std::copy(observation.rgb.begin(), observation.rgb.end(), view.pixels.begin());
    paste(frame, view, 490, 20, 224, 224);
    label(frame, active_ != nullptr ? "maze (true trajectory), the agent's map over it" : "maze (true trajectory)", 8, 14);
    label(frame, perturbed_ ? "view, perturbed as the agent saw it" : "view", 490, 14);
    if (active_ != nullptr) {
      const std::vector<ImageRGB> imagined = active_->imagined_views(4);
      for (std::size_t k = 0; k < imagined.size(); ++k) paste(frame, imagined[k], 490 + static_cast<int>(k % 2) * 112, 266 + static_cast<int>(k / 2) * 112, 110, 110);
      label(frame, "imagined along the policy", 490, 260);
      paste(frame, active_->cognitive_map_picture(8), 724, 20, 230, 300);
      label(frame, "cognitive map", 724, 14);
    }
    std::string status = std::string(agent::task_name(task_.task)) + "  step " + std::to_string(observation.step);
    if (out.diagnostics.is_object()) {
      if (out.diagnostics.contains("mechanism")) status += "  " + out.diagnostics["mechanism"].get<std::string>();
      if (out.diagnostics.contains("place")) status += "  place " + out.diagnostics["place"].dump();
      if (out.diagnostics.contains("info_gain")) status += "  gain " + out.diagnostics["info_gain"].dump();
    }
    label(frame, status, 724, 350);
    video_->write_bgr(frame.data);  // a cv::Mat made here is continuous
  }

  std::unique_ptr<agent::Agent> inner_;
  active::ActiveAgent* active_ = nullptr;
  const env::Environment* environment_;
  VideoWriter* video_;
  ProgressBar* progress_;
  std::vector<double>* decision_ms_;
  bool perturbed_;
  agent::TaskInfo task_;
  std::vector<env::Pose> trajectory_;
};

// What a failed or stopped run removes, so that it leaves nothing behind: its video (the video
// writer removes its own partial file), the outputs it may have written so far (a mixed set of two runs is worse than none), and the folder
// when the run made it. The rerun writes them all again.
class RunOutputs {
 public:
  RunOutputs(std::string dir, bool made_dir) : dir_(std::move(dir)), made_dir_(made_dir) {}
  ~RunOutputs() {
    if (kept_) return;
    std::error_code ignored;
    for (const auto& path : paths_) std::filesystem::remove(path, ignored);
    if (made_dir_) {
      std::filesystem::remove(dir_ + "/" + OutputLock::file_name(), ignored);
      std::filesystem::remove(dir_, ignored);  // only if nothing else is there
    }
  }
  RunOutputs(const RunOutputs&) = delete;
  RunOutputs& operator=(const RunOutputs&) = delete;
  void add(const std::string& path) { paths_.push_back(path); }
  void keep() { kept_ = true; }

 private:
  std::string dir_;
  bool made_dir_;
  bool kept_ = false;
  std::vector<std::string> paths_;
};

// A video that ran out of space is cut short or has no index; the encoder does not say so.
void check_video(const std::string& path, std::size_t frames) {
  if (video_frames_of_file(path) != static_cast<std::int64_t>(frames)) {
    throw Error(path + ": the video could not be written completely (is the disk full?)");
  }
}

void print_outcome(const RunOptions& o, const std::string& maze, const nlohmann::json& summary, const std::vector<double>& decision_ms,
                   const std::string& video_path) {
  std::vector<double> ms = decision_ms;
  std::sort(ms.begin(), ms.end());
  std::printf("%s on %s seed %llu: %s", o.agent.c_str(), maze.c_str(), static_cast<unsigned long long>(o.seed),
              summary.value("success", false) ? "success" : ("failed (" + summary["failure"].dump() + ")").c_str());
  std::printf(" in %d steps", summary.value("steps", 0));
  if (summary.contains("oracle_steps") && !summary["oracle_steps"].is_null()) std::printf(" (oracle %d)", summary["oracle_steps"].get<int>());
  if (summary.contains("coverage")) std::printf(", coverage %.3f", summary["coverage"].get<double>());
  std::printf("\n");
  if (!ms.empty()) std::printf("decision:  median %.1f ms, p95 %.1f ms over %zu decisions\n", ms[ms.size() / 2], ms[static_cast<std::size_t>(0.95 * (ms.size() - 1))], ms.size());
  std::printf("written:   %s/summary.json, %s/steps.jsonl, %s/timing.jsonl%s%s\n", o.out.c_str(), o.out.c_str(), o.out.c_str(),
              video_path.empty() ? "" : ", ", video_path.c_str());
}

// The agent's options; an unknown or privileged agent, or haif flags for another agent, fail here.
nlohmann::json agent_options(const RunOptions& o, const agent::AgentFactory& agents) {
  agents.description(o.agent);
  if (agents.privileged(o.agent)) throw UsageError("--agent: '" + o.agent + "' is privileged; haif run records agents that see only their views");
  if (o.agent == "haif") return o.haif.resolve();
  if (o.haif.any()) throw UsageError("--checkpoint-ego/--checkpoint-allo/--agent-config/--set configure the haif agent only");
  return nlohmann::json::object();
}

// A map file (--map, or the detour suite's Tolman maze with block B), else the generated layout.
eval::MazeSource maze_source(const RunOptions& o, eval::Suite suite) {
  if (!o.map.empty() && o.rooms_given) throw UsageError("--map and --rooms: give one or the other");
  if (suite == eval::Suite::Detour && o.rooms_given) throw UsageError("--rooms: the detour task runs on a map file with a block (--map)");
  if (!o.map.empty()) return map_source(o.map);
  if (suite == eval::Suite::Detour) return map_source(eval::default_detour_maps().back());
  return layout_source(o.rooms, o.room_size);
}

void run(const RunOptions& o) {
  if (o.out.empty()) throw UsageError("--out DIR is required");
  const eval::Suite suite = suite_of(o.task);
  const eval::MazeSource source = maze_source(o, suite);
  const perturb::PerturbSpec perturbation = o.perturb.spec();

  const agent::AgentFactory agents = make_agent_factory();
  const nlohmann::json options = agent_options(o, agents);
  set_model_threads(o.threads);
  const bool made_dir = !std::filesystem::exists(o.out);
  const OutputLock lock(o.out);
  RunOutputs outputs(o.out, made_dir);
  for (const char* name : {"/steps.jsonl", "/timing.jsonl", "/summary.json"}) outputs.add(o.out + name);
  remove_stale_temporaries(o.out, false);
  install_stop_handlers();

  // H.264 MP4 (WebM where there is no H.264): what browsers and notebooks play.
  std::unique_ptr<VideoWriter> video;
  if (!o.no_video) {
    video = std::make_unique<VideoWriter>(o.video.empty() ? o.out + "/episode.mp4" : o.video, 10.0, RecordingAgent::kWidth,
                                          RecordingAgent::kHeight);
    outputs.add(video->path());  // a failed run removes it; the writer removes its own partial file
  }
  const int budget = eval::step_budget(eval::build_maze(source, o.seed, suite));
  const int phases = (eval::has_exploration_phase(suite) ? 1 : 0) + eval::goal_walks(suite);
  ProgressBar progress("run " + o.task, static_cast<std::uint64_t>(budget) * phases, !o.quiet);
  std::vector<double> decision_ms;

  agent::AgentFactory recording;
  recording.add(o.agent, "recorded", true, [&](const agent::AgentContext& context) {
    agent::AgentContext inner_context;
    inner_context.options = context.options;
    return std::make_unique<RecordingAgent>(agents.create(o.agent, inner_context), context.privileged_environment,
                                            video.get(), &progress, &decision_ms, perturbation.active());
  });
  eval::EpisodeSpec spec;
  spec.agent = o.agent;
  spec.suite = suite;
  spec.maze = source;
  spec.seed = o.seed;
  spec.record_steps = true;
  spec.agent_options = options;
  spec.variant = eval::options_variant(options);
  spec.perturb = perturbation;
  const eval::EpisodeOutcome outcome = [&] {
    try {
      return eval::run_episode(spec, recording);
    } catch (const Stopped& e) {
      throw Stopped(e.signal_number(), "nothing written to " + o.out + "; rerun the same command (the episode is played from the start)");
    }
  }();
  progress.finish();

  std::string steps, timing;
  for (const auto& s : outcome.steps) steps += s.dump() + "\n";
  for (std::size_t k = 0; k < decision_ms.size(); ++k) timing += nlohmann::json{{"decision", k}, {"ms", std::round(decision_ms[k] * 1000.0) / 1000.0}}.dump() + "\n";
  write_file_atomic(o.out + "/steps.jsonl", steps);
  write_file_atomic(o.out + "/timing.jsonl", timing);
  nlohmann::json summary = outcome.result;
  summary.erase("decision_ms_median");  // timings live in timing.jsonl: summary.json stays reproducible
  summary.erase("decision_ms_p95");
  std::string video_path;
  if (video) {
    video->finish();
    video_path = video->path();
    check_video(video_path, decision_ms.size());
    summary["video"] = video_path;
  }
  write_file_atomic(o.out + "/summary.json", summary.dump(2) + "\n");

  outputs.keep();
  print_outcome(o, eval::config_label(source, perturbation), summary, decision_ms, video_path);
}

void setup(CLI::App& app) {
  auto o = std::make_shared<RunOptions>();
  app.add_option("--task", o->task, "explore, goal, explore-then-goal, goal-with-prior, repaint, door-closes or detour")->capture_default_str();
  app.add_option("--agent", o->agent, "agent to run (haif, frontier, ...)")->capture_default_str();
  CLI::Option* rooms = app.add_option("--rooms", o->rooms, "room layout ROWSxCOLS")->capture_default_str();
  app.add_option("--map", o->map, "a map file instead of --rooms (docs/MAP_FORMAT.md; --task detour: env/maps/tolman_detour_b.map)");
  app.add_option("--room-size", o->room_size, "walkable tiles per room side")->capture_default_str()->check(CLI::Range(3, 12));
  app.add_option("--seed", o->seed, "maze seed (>= 100000 are held out)")->capture_default_str()->check(kSeedNumber);
  app.add_option("--out,-o", o->out, "folder for summary.json, steps.jsonl, timing.jsonl and the video");
  app.add_option("--video", o->video, "video file, .mp4 (H.264) or .webm (VP9) (default DIR/episode.mp4)");
  app.add_flag("--no-video", o->no_video, "write no video");
  app.add_option("--threads", o->threads, "LibTorch threads")->capture_default_str()->check(CLI::Range(1, 256));
  app.add_flag("--quiet,-q", o->quiet, "no progress bar");
  add_haif_agent_flags(app, o->haif);
  add_perturb_flag(app, o->perturb);
  app.callback([o, rooms] {
    o->rooms_given = rooms->count() > 0;
    run(*o);
  });
}

HAIF_REGISTER_COMMAND({{"run"}, "Run one episode of the haif agent: summary, per-step record and a video", setup});

}  // namespace cmd_run
}  // namespace haif::tools
