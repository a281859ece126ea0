// The learner: it learns on 2x2 mazes, it is deterministic for a seed and thread count, it
// resumes, and it refuses bad configs and checkpoints with one-line errors.
#include <filesystem>
#include <fstream>
#include <set>

#include <catch2/catch.hpp>
#include <torch/torch.h>

#include "haif/agent/factory.hpp"
#include "haif/core/config.hpp"
#include "haif/core/error.hpp"
#include "haif/core/files.hpp"
#include "haif/core/hash.hpp"
#include "haif/core/rng.hpp"
#include "haif/env/environment.hpp"
#include "haif/rl/rl_policy.hpp"
#include "haif/rl/train_rl.hpp"
#include "haif/rl_agent/rl_agent.hpp"
#include "learning_support.hpp"
#include "rl_checkpoint.hpp"
#include "rollout.hpp"
#include "test_support.hpp"
#include "validation.hpp"

using namespace haif;
using namespace haif::rl;
namespace fs = std::filesystem;

namespace {

// 2x2 mazes of 3-tile rooms, a small net and a short unroll: a few hundred updates in seconds.
nlohmann::json tiny_config(int updates) {
  return {{"net", {{"conv_channels", 16}, {"hidden", 32}, {"embedding", 16}}},
          {"learner",
           {{"envs", 8}, {"unroll", 20}, {"updates", updates}, {"learning_rate", 0.002}, {"entropy_cost", 0.01}, {"log_every", 10},
            {"validate_every", 1000}, {"checkpoint_every", 1000}}},
          {"mazes", {{"rows", 2}, {"cols", 2}, {"room_sizes", {3}}, {"mazes_per_size", 20}, {"max_steps", 100}}},
          {"validation", {{"rows", 2}, {"cols", 2}, {"room_size", 3}, {"episodes", 8}, {"max_steps", 100}}}};
}

std::string write_config(const std::string& dir, const nlohmann::json& config) {
  fs::create_directories(dir);
  const std::string path = dir + "/config.json";
  write_file_atomic(path, config.dump());
  return path;
}

training::RunResult train(const std::string& run_dir, Method method, const std::string& config_path, bool resume = false,
                          std::int64_t updates = 0) {
  RlRequest request;
  request.method = method;
  request.config_path = resume ? "" : config_path;
  request.updates = updates;
  request.run.run_dir = run_dir;
  request.run.resume = resume;
  request.run.threads = 1;
  request.run.progress = false;
  return train_rl(request);
}

// The mean return of uniformly random actions over the validation mazes, `repeats` times each.
double random_policy_return(const ValidationConfig& v, int repeats) {
  env::MazeConfig maze;
  maze.rooms_rows = v.rows;
  maze.rooms_cols = v.cols;
  maze.room_tiles = v.room_size;
  maze.max_steps = v.max_steps;
  Rng rng(11);
  double total = 0.0;
  for (int e = 0; e < v.episodes; ++e) {
    env::Environment environment(env::generate_maze(maze, v.first_seed + e), env::RenderMode::SymbolicOnly);
    for (int r = 0; r < repeats; ++r) {
      environment.reset();
      for (;;) {
        const env::Observation& obs = environment.step(static_cast<env::Action>(rng.uniform_int(0, 3)));
        total += obs.reward;
        if (obs.reward > 0.0 || obs.done) break;
      }
    }
  }
  return total / (v.episodes * repeats);
}

bool same_parameters(torch::nn::Module& a, torch::nn::Module& b) {
  const auto pa = a.named_parameters(), pb = b.named_parameters();
  if (pa.size() != pb.size()) return false;
  for (const auto& item : pa) {
    if (!torch::equal(item.value(), pb[item.key()])) return false;
  }
  return true;
}

}  // namespace

TEST_CASE("A few hundred updates on 2x2 mazes raise the goal return above the random policy's", "[rl][learner]") {
  const auto [method, name] = GENERATE(table<Method, const char*>({{Method::Count, "count"}, {Method::Rnd, "rnd"}, {Method::Icm, "icm"},
                                                                    {Method::Cbet, "cbet"}, {Method::Noveld, "noveld"}, {Method::E3b, "e3b"}}));
  INFO(name);
  const std::string dir = test::scratch_dir(std::string("rl-learns-") + name);
  nlohmann::json config = tiny_config(300);
  // E3B as shipped (training/configs/rl_e3b.json): its bonus is positive on every step, and at
  // the E3B code's coefficient of 1 the policy learns to keep collecting it rather than end the
  // episode on the goal.
  if (method == Method::E3b) config["intrinsic"] = load_json_file(test::source_dir() + "/training/configs/rl_e3b.json").at("intrinsic");
  train(dir + "/run", method, write_config(dir, config));
  RlCheckpoint trained = load_rl_checkpoint(dir + "/run/final.pt");
  // Judged on more validation mazes than the run used, sampling as it was trained.
  ValidationConfig v = trained.config.validation;
  v.episodes = 64;
  v.greedy = false;
  double learned = 0.0;
  for (std::uint64_t s = 0; s < 4; ++s) learned += validate_policy(trained.models.policy, nullptr, v, s)["return"].get<double>() / 4;
  const double random = random_policy_return(v, 4);
  CAPTURE(learned, random);
  CHECK(learned > random + 0.05);
}

TEST_CASE("The same seed and thread count give identical weights after N updates", "[rl][learner]") {
  const Method method = GENERATE(Method::Cbet, Method::Icm, Method::Noveld, Method::E3b);
  const std::string dir = test::scratch_dir(std::string("rl-determinism-") + method_name(method));
  const std::string config = write_config(dir, tiny_config(12));
  train(dir + "/a", method, config);
  train(dir + "/b", method, config);
  RlCheckpoint a = load_rl_checkpoint(dir + "/a/final.pt"), b = load_rl_checkpoint(dir + "/b/final.pt");
  CHECK(same_parameters(*a.models.policy, *b.models.policy));
  if (a.models.bonus) CHECK(same_parameters(*a.models.bonus, *b.models.bonus));
  nlohmann::json other_seed = tiny_config(12);
  other_seed["learner"]["seed"] = 2;
  train(dir + "/c", method, write_config(dir + "/c-config", other_seed));
  RlCheckpoint c = load_rl_checkpoint(dir + "/c/final.pt");
  CHECK_FALSE(same_parameters(*a.models.policy, *c.models.policy));
}

TEST_CASE("A run resumes from its checkpoint with its own config and writes its curves", "[rl][learner]") {
  const std::string dir = test::scratch_dir("rl-resume");
  const std::string config = write_config(dir, tiny_config(10));
  train(dir + "/run", Method::Rnd, config);
  const training::RunResult resumed = train(dir + "/run", Method::Rnd, config, true, 20);
  CHECK(resumed.step == 20);
  const auto records = test::training_records(dir + "/run");
  REQUIRE(records.size() == 2);
  CHECK(records.back()["step"] == 20);
  CHECK(load_rl_checkpoint(dir + "/run/checkpoint.pt").step == 20);
  const nlohmann::json bound = nlohmann::json::parse(read_file(dir + "/run/validation.json"));
  CHECK(bound["checkpoint_step"] == 20);
  CHECK(bound.contains("goal_success"));
  const std::string curves = read_file(dir + "/run/curves.csv");
  CHECK(curves.rfind("step,frames,split,", 0) == 0);
  CHECK(curves.find("\n20,3200,training,") != std::string::npos);
  CHECK(curves.find("\n20,3200,validation,") != std::string::npos);
  // A resume keeps the run's method and config.
  CHECK_THROWS_WITH(train(dir + "/run", Method::Count, "", true, 30), Catch::Contains("the run in the checkpoint trains rnd"));
  CHECK_THROWS_WITH(train(dir + "/run", Method::Rnd, config, false), Catch::Contains("already holds a run"));
}

// A cluster job cut off and resumed must train the weights the uninterrupted job would have: the
// checkpoint keeps the sampler, the recurrent states, the running episodes and the count tables.
TEST_CASE("A run interrupted and resumed trains the uninterrupted run's weights", "[rl][learner]") {
  const Method method = GENERATE(Method::Count, Method::Cbet, Method::Rnd, Method::Noveld, Method::E3b);
  const std::string dir = test::scratch_dir(std::string("rl-exact-resume-") + method_name(method));
  const std::string config = write_config(dir, tiny_config(14));
  train(dir + "/whole", method, config);
  train(dir + "/cut", method, write_config(dir + "/cut-config", tiny_config(6)));
  train(dir + "/cut", method, "", true, 14);
  RlCheckpoint whole = load_rl_checkpoint(dir + "/whole/final.pt"), resumed = load_rl_checkpoint(dir + "/cut/final.pt");
  CHECK(resumed.step == 14);
  CHECK(same_parameters(*whole.models.policy, *resumed.models.policy));
  if (whole.models.bonus) {
    CHECK(same_parameters(*whole.models.bonus, *resumed.models.bonus));
    // E3B's running episodes live in its covariances, NovelD's normalisation in its moments.
    const auto buffers = resumed.models.bonus->named_buffers();
    for (const auto& item : whole.models.bonus->named_buffers()) {
      INFO(item.key());
      CHECK(torch::equal(item.value(), buffers[item.key()]));
    }
  }
  // The training records after the cut are the uninterrupted run's too.
  const auto last = [](const std::string& run) { return test::training_records(run).back(); };
  CHECK(last(dir + "/whole")["bonus"] == last(dir + "/cut")["bonus"]);
  CHECK(last(dir + "/whole")["episodes"] == last(dir + "/cut")["episodes"]);
  // And so is the actor state the resumed run checkpoints, byte for byte.
  const auto actor_tensor = [](const std::string& checkpoint, const std::string& key) {
    torch::serialize::InputArchive archive, actor;
    archive.load_from(checkpoint);
    archive.read("actor", actor);
    torch::Tensor t;
    actor.read(key, t);
    return t;
  };
  for (const char* key : {"sampler", "episode_seeds", "episode_actions", "lstm_h"}) {
    INFO(key);
    CHECK(torch::equal(actor_tensor(dir + "/whole/checkpoint.pt", key), actor_tensor(dir + "/cut/checkpoint.pt", key)));
  }
  if (method != Method::Rnd && method != Method::E3b) {
    const std::string table = method == Method::Count ? "count_0" : method == Method::Cbet ? "cbet_0" : "episodic_0";
    CHECK(torch::equal(actor_tensor(dir + "/whole/checkpoint.pt", table), actor_tensor(dir + "/cut/checkpoint.pt", table)));
  }
}

// NovelD's episodic count: a view is new (first_visit 1) where no view of its episode so far was
// the same, the episode's first view included; an ended episode starts a new table.
TEST_CASE("NovelD counts the views of each episode, afresh after every episode's end", "[rl][learner]") {
  nlohmann::json json = tiny_config(1);
  json["method"] = "noveld";
  json["mazes"]["max_steps"] = 12;  // several episodes end in one unroll
  json["learner"]["unroll"] = 40;
  const RlConfig config = RlConfig::from_json(json);
  Actor actor(config, 3);
  PolicyNet policy(config.net);
  EpisodeStats stats;
  const Rollout r = actor.collect(policy, nullptr, stats);
  REQUIRE(r.first_visit.defined());
  REQUIRE(stats.episodes > 0);
  const auto bytes = [](const torch::Tensor& view) { return std::string(reinterpret_cast<const char*>(view.contiguous().data_ptr<std::uint8_t>()), kViewBytes); };
  int repeats = 0;
  for (int i = 0; i < actor.envs(); ++i) {
    std::set<std::string> seen{bytes(r.views[0][i])};  // a fresh actor: every env at its episode's start
    for (int t = 0; t < config.learner.unroll; ++t) {
      const std::string next = bytes(r.next_views[t][i]);
      const bool first = seen.insert(next).second;
      repeats += first ? 0 : 1;
      INFO("env " << i << ", step " << t);
      CHECK(r.first_visit[t][i].item<float>() == (first ? 1.0F : 0.0F));
      if (r.ended[t][i].item<float>() > 0.0F) seen = {bytes(r.views[t + 1][i])};
    }
  }
  CHECK(repeats > 0);  // random turning in place repeats views: the test can tell
}

TEST_CASE("An RL checkpoint whose actor state was cut short is a one-line format error", "[rl][checkpoint]") {
  const std::string dir = test::scratch_dir("rl-bad-actor-state");
  train(dir + "/run", Method::Count, write_config(dir, tiny_config(4)));
  RlCheckpoint saved = load_rl_checkpoint(dir + "/run/checkpoint.pt");
  torch::serialize::OutputArchive actor;
  actor.write("sampler", torch::zeros({3}, torch::kInt64));  // 3 words, not 6
  torch::optim::RMSprop optimizer(saved.models.policy->parameters(), torch::optim::RMSpropOptions(1e-4));
  save_rl_checkpoint(dir + "/run/checkpoint.pt", saved.config, saved.models, RlOptimizers{&optimizer, nullptr}, saved.step, saved.run, &actor);
  try {
    train(dir + "/run", Method::Count, "", true, 8);
    FAIL("resumed from a bad actor state");
  } catch (const FormatError& e) {
    const std::string what = e.what();
    CHECK(what.find("checkpoint.pt: actor state sampler of another shape") != std::string::npos);
    CHECK(what.find('\n') == std::string::npos);
  }
}

TEST_CASE("C-BET pre-trains on its bonus alone, then transfers with the explorer frozen", "[rl][learner]") {
  const std::string dir = test::scratch_dir("rl-cbet-transfer");
  nlohmann::json explore = tiny_config(6);
  explore["intrinsic"] = {{"extrinsic", false}};
  train(dir + "/explore", Method::Cbet, write_config(dir + "/explore-config", explore));
  nlohmann::json transfer = tiny_config(6);
  transfer["intrinsic"] = {{"transfer_from", dir + "/explore/final.pt"}};
  train(dir + "/transfer", Method::Cbet, write_config(dir + "/transfer-config", transfer));
  RlCheckpoint explorer = load_rl_checkpoint(dir + "/explore/final.pt");
  RlCheckpoint transferred = load_rl_checkpoint(dir + "/transfer/final.pt");
  REQUIRE(transferred.models.explorer);
  CHECK(same_parameters(*transferred.models.explorer, *explorer.models.policy));
  CHECK_FALSE(same_parameters(*transferred.models.policy, *explorer.models.policy));
  RlPolicy policy(dir + "/transfer/final.pt");
  const std::array<std::uint8_t, 147> view{};
  const int action = policy.act(view.data(), true);
  CHECK((action >= 0 && action < 4));
  // Only a C-BET pre-training run can be transferred from, and it must exist.
  transfer["intrinsic"]["transfer_from"] = dir + "/transfer/final.pt";
  CHECK_THROWS_WITH(train(dir + "/again", Method::Cbet, write_config(dir + "/again-config", transfer)), Catch::Contains("not a C-BET pre-training run"));
  transfer["intrinsic"]["transfer_from"] = dir + "/none.pt";
  CHECK_THROWS_WITH(train(dir + "/again", Method::Cbet, write_config(dir + "/again-config", transfer)), Catch::Contains("intrinsic.transfer_from: no such file"));
}

TEST_CASE("Bad RL configs are one-line errors naming the key", "[rl][config]") {
  const std::string dir = test::scratch_dir("rl-bad-config");
  auto error_of = [&](const nlohmann::json& config, Method method = Method::Count) {
    try {
      load_rl_config(write_config(dir, config), method);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  CHECK_THAT(error_of({{"learner", {{"env", 8}}}}), Catch::Contains("learner.env"));
  CHECK_THAT(error_of({{"learner", {{"envs", 0}}}}), Catch::Contains("learner.envs"));
  CHECK_THAT(error_of({{"learner", {{"envs", 6}}}}), Catch::Contains("multiple of the number of mazes.room_sizes"));
  CHECK_THAT(error_of({{"mazes", {{"first_seed", 99950}}}}), Catch::Contains("held out"));
  CHECK_THAT(error_of({{"validation", {{"first_seed", 100000}}}}), Catch::Contains("held out"));
  CHECK_THAT(error_of({{"method", "rnd"}}), Catch::Contains("--method says 'count'"));
  CHECK_THAT(error_of({{"intrinsic", {{"transfer_from", "x.pt"}}}}, Method::Rnd), Catch::Contains("only C-BET"));
  CHECK_THAT(error_of({{"intrinsic", {{"normalise", true}}}}, Method::Rnd), Catch::Contains("only NovelD and E3B normalise"));
  CHECK_THAT(error_of({{"intrinsic", {{"noveld_scale", 1.5}}}}, Method::Noveld), Catch::Contains("intrinsic.noveld_scale"));
  CHECK_THAT(error_of({{"intrinsic", {{"ridge", 0.0}}}}, Method::E3b), Catch::Contains("intrinsic.ridge: must be > 0"));
  for (const std::string& message : {error_of({{"learner", {{"env", 8}}}}), error_of({{"mazes", {{"room_sizes", {2}}}}})}) {
    CHECK(message.find('\n') == std::string::npos);
  }
  CHECK_THROWS_AS(parse_method("dreamer"), UsageError);
}

TEST_CASE("Bad RL checkpoints are one-line format errors naming the file", "[rl][checkpoint]") {
  const std::string dir = test::scratch_dir("rl-bad-checkpoint");
  const std::string text = dir + "/text.pt";
  write_file_atomic(text, "not an archive");
  CHECK_THROWS_WITH(RlPolicy(text), Catch::Contains(text) && Catch::Contains("not a readable checkpoint"));
  CHECK_THROWS_WITH(RlPolicy(test::source_dir() + "/weights/ego.pt"), Catch::Contains("not an RL checkpoint"));
  CHECK_THROWS_WITH(RlPolicy(dir + "/missing.pt"), Catch::Contains("missing.pt"));
  train(dir + "/run", Method::Count, write_config(dir, tiny_config(2)));
  const std::string bytes = read_file(dir + "/run/final.pt");
  write_file_atomic(dir + "/cut.pt", bytes.substr(0, bytes.size() / 2));
  CHECK_THROWS_AS(RlPolicy(dir + "/cut.pt"), FormatError);
  // Shipped weights hold no optimizer: they cannot be resumed.
  fs::create_directories(dir + "/shipped");
  fs::copy_file(dir + "/run/final.pt", dir + "/shipped/checkpoint.pt");
  CHECK_THROWS_WITH(train(dir + "/shipped", Method::Count, "", true, 4), Catch::Contains("holds no optimizer state"));
}

TEST_CASE("The rl:* agents play a trained policy and refuse another method's weights", "[rl][agent]") {
  const std::string dir = test::scratch_dir("rl-agent");
  train(dir + "/run", Method::Icm, write_config(dir, tiny_config(2)));
  agent::AgentFactory factory;
  rl_agent::add_rl_agents(factory);
  for (const char* name : {"rl:count", "rl:rnd", "rl:icm", "rl:cbet"}) CHECK(factory.has(name));
  agent::AgentContext context;
  context.options = {{"weights", dir + "/run/final.pt"}};
  auto agent = factory.create("rl:icm", context);
  env::MazeConfig maze;
  maze.rooms_rows = 2;
  maze.rooms_cols = 2;
  maze.room_tiles = 3;
  env::Environment environment(env::generate_maze(maze, 5), env::RenderMode::SymbolicOnly);
  agent::TaskInfo task;
  task.task = agent::Task::ReachGoal;
  agent->begin_episode(task, environment.reset());
  std::vector<int> first, second;
  for (int t = 0; t < 20; ++t) first.push_back(static_cast<int>(agent->act(environment.step(env::Action::NoOp)).action));
  agent->begin_episode(task, environment.reset());
  for (int t = 0; t < 20; ++t) second.push_back(static_cast<int>(agent->act(environment.step(env::Action::NoOp)).action));
  CHECK(first == second);  // greedy, and the recurrent state starts afresh each episode
  CHECK_THROWS_WITH(factory.create("rl:count", context), Catch::Contains("a policy trained with icm, not count"));
  CHECK_THROWS_WITH(factory.check_options("rl:icm", {{"weight", "x"}}), Catch::Contains("weight"));
  CHECK_THROWS_WITH(factory.check_options("rl:icm", {{"weights", dir + "/none.pt"}}), Catch::Contains("no such RL policy file"));
  // A hash in the options pins the file: the policy at that path cannot change under its episode keys.
  CHECK_NOTHROW(factory.check_options("rl:icm", {{"weights", dir + "/run/final.pt"}, {"sha256", sha256_file_hex(dir + "/run/final.pt")}}));
  CHECK_THROWS_WITH(factory.check_options("rl:icm", {{"weights", dir + "/run/final.pt"}, {"sha256", std::string(64, 'a')}}),
                    Catch::Contains("the file changed"));
}

TEST_CASE("C-BET's intrinsic-only pre-training has no terminal state: only the step budget ends its episodes", "[rl][learner]") {
  // The C-BET code's pre-training (`no_task`) never ends on the white tile; an explorer whose
  // episodes did would learn to avoid it, and its transfer would never see a reward.
  auto episodes_of = [](bool extrinsic) {
    RlConfig config = RlConfig::from_json(tiny_config(1));
    config.method = Method::Cbet;
    config.intrinsic.extrinsic = extrinsic;
    config.mazes.max_steps = 40;
    torch::manual_seed(3);
    RlModels models = make_models(config);
    Actor actor(config, 5);
    EpisodeStats stats;
    for (int i = 0; i < 12; ++i) actor.collect(models.policy, nullptr, stats);
    return stats;
  };
  const EpisodeStats task = episodes_of(true);
  const EpisodeStats pretraining = episodes_of(false);
  CHECK(task.goals > 0);  // the same walks do reach the white tile
  CHECK(pretraining.goals == 0);
  REQUIRE(pretraining.episodes > 0);
  CHECK(pretraining.length_sum == Approx(40.0 * pretraining.episodes));
}
