#pragma once
// Everything one RL run is: the intrinsic-reward method, the network, the learner's settings
// (defaults from the C-BET code, docs/RL_BASELINES.md), the training mazes and the validation
// mazes. One JSON object with optional sections "net", "learner", "intrinsic", "mazes" and
// "validation"; unknown keys are errors.
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace haif::rl {

enum class Method { Count, Rnd, Icm, Cbet, Noveld, E3b };

const char* method_name(Method method);  // "count", "rnd", "icm", "cbet", "noveld", "e3b"
// Throws UsageError naming the six methods.
Method parse_method(const std::string& name);

struct NetConfig {
  int conv_channels = 32;  // three 3x3 stride-2 convolutions (7x7 -> 4x4 -> 2x2 -> 1x1), ELU
  int hidden = 256;        // FC hidden -> FC hidden (ReLU) -> one LSTM cell of this width
  int embedding = 128;     // RND / ICM / E3B embedding width (their StateEmbeddingNet's output)
};

struct LearnerConfig {
  int envs = 16;           // environments stepped together (the batch)
  int unroll = 100;        // steps per environment and update
  std::int64_t updates = 2000;
  double minutes = 0.0;    // wall-clock budget over all sessions of the run; 0 = none
  double learning_rate = 1e-4;
  double rmsprop_alpha = 0.99;
  double rmsprop_eps = 1e-5;
  double lr_decay_frames = 1e8;  // lr falls linearly to 0 at this many frames (the C-BET code's max(frames, 1e8))
  double discount = 0.99;
  double entropy_cost = 0.0005;
  double baseline_cost = 0.5;
  double grad_clip = 40.0;
  double reward_clip = 1.0;      // extrinsic + intrinsic reward clipped to [-clip, clip]
  int env_threads = 1;           // threads stepping the environments (the pool counts the caller)
  std::uint64_t seed = 1;
  int log_every = 10, validate_every = 200, checkpoint_every = 200;
};

struct IntrinsicConfig {
  double coefficient = -1.0;  // < 0: the method's default (count/cbet 0.005, rnd/icm 0.1, noveld 0.05, e3b 0.01)
  bool extrinsic = true;      // false: intrinsic-only pre-training (C-BET's explorer)
  double count_reset_probability = 0.001;  // C-BET: each count table is cleared with this chance per step
  double embedding_learning_rate = 1e-4;   // RND predictor / ICM and E3B models (RMSProp)
  double rnd_loss_cost = 0.1;
  double forward_loss_cost = 10.0;         // ICM
  double inverse_loss_cost = 0.1;          // ICM and E3B (the E3B code: 1)
  double noveld_scale = 0.5;               // NovelD's alpha: novelty(s') - alpha novelty(s)
  // E3B: the ridge lambda of the episode's feature covariance C = lambda I + sum phi phi^T (the
  // E3B code's 0.1); the first bonus of a fresh episode is at most |phi|^2 / lambda.
  double ridge = 0.1;
  // NovelD, E3B: the bonus divided by the running standard deviation of every bonus so far (the
  // E3B code's reward_norm "int"), so that the coefficient, not the bonus's raw scale, sets its weight.
  bool normalise = false;
  // C-BET transfer: a finished pre-training run's final.pt. Its frozen policy's logits are added
  // to the new policy's (as the C-BET code does); the bonus is then off.
  std::string transfer_from;
};

// Training mazes: for each room size, `mazes_per_size` seeds from `first_seed` (the paper: 3x3
// rooms, widths 4..7, 100 each); the environments are split evenly over the sizes.
struct MazeSetConfig {
  int rows = 3, cols = 3;
  std::vector<int> room_sizes = {4, 5, 6, 7};
  std::uint64_t first_seed = 0;
  int mazes_per_size = 100;
  int max_steps = 0;  // 0: the environment's default for the room size
};

// Validation: greedy episodes on mazes whose seeds are below the held-out boundary (100000).
struct ValidationConfig {
  int rows = 3, cols = 3, room_size = 4;
  std::uint64_t first_seed = 90000;
  int episodes = 16;
  int max_steps = 0;
  bool greedy = true;  // argmax actions, as the C-BET code evaluates
};

struct RlConfig {
  Method method = Method::Count;
  NetConfig net;
  LearnerConfig learner;
  IntrinsicConfig intrinsic;
  MazeSetConfig mazes;
  ValidationConfig validation;

  double intrinsic_coefficient() const;  // the method's default when unset
  std::int64_t frames_per_update() const { return static_cast<std::int64_t>(learner.envs) * learner.unroll; }
  // Throws ConfigError naming the key.
  void validate() const;
  // `method` fills a file that names none; a file that names another is an error.
  static RlConfig from_json(const nlohmann::json& object, const std::string& where = "config");
  nlohmann::json to_json() const;
};

// Reads a config file (empty path: the defaults) for `method`; FormatError / ConfigError name the file.
RlConfig load_rl_config(const std::string& path, Method method);

}  // namespace haif::rl
