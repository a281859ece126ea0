#include "rollout.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "haif/core/error.hpp"

namespace haif::rl {
namespace {

std::shared_ptr<const vector_env::EnvSpec> training_spec(const MazeSetConfig& mazes, int room_size, bool goal_ends_episode) {
  auto spec = std::make_shared<vector_env::EnvSpec>();
  spec->config.rooms_rows = mazes.rows;
  spec->config.rooms_cols = mazes.cols;
  spec->config.room_tiles = room_size;
  spec->config.max_steps = mazes.max_steps;
  spec->config.validate();
  spec->observation = vector_env::ObservationKind::Symbolic;
  spec->terminate_on_goal = goal_ends_episode;
  spec->seed_first = mazes.first_seed;
  spec->seed_count = static_cast<std::uint64_t>(mazes.mazes_per_size);
  return spec;
}

}  // namespace

Actor::Actor(const RlConfig& config, std::uint64_t sampling_seed)
    : config_(config), envs_(config.learner.envs), sampler_(sampling_seed) {
  const int sizes = static_cast<int>(config.mazes.room_sizes.size());
  per_core_ = envs_ / sizes;
  const std::size_t n = static_cast<std::size_t>(envs_);
  symbolic_.assign(n * kViewBytes, 0);
  final_symbolic_.assign(n * kViewBytes, 0);
  reward_.assign(n, 0.0);
  final_return_.assign(n, 0.0);
  odometry_.assign(n * 3, 0);
  motion_.assign(n * 2, 0);
  step_.assign(n, 0);
  final_length_.assign(n, 0);
  seed_.assign(n, 0);
  for (auto* flags : {&terminated_, &truncated_, &has_final_, &collision_}) flags->reset(new bool[n]());
  for (int k = 0; k < sizes; ++k) {
    // Intrinsic-only pre-training has no terminal state (the C-BET code's `no_task`: only the step
    // budget ends its episodes). An explorer whose episodes ended on the white tile would learn
    // to avoid it, since stepping on it ends the bonus, and its transfer would never meet a reward.
    cores_.push_back(std::make_unique<vector_env::VectorCore>(training_spec(config.mazes, config.mazes.room_sizes[k], config.intrinsic.extrinsic), per_core_,
                                                              config.mazes.first_seed, config.learner.env_threads));
  }
  if (config.method == Method::Count) counts_.resize(n);
  // A C-BET transfer learns from the task alone: it counts nothing.
  const bool counts_cbet = config.method == Method::Cbet && config.intrinsic.transfer_from.empty();
  if (counts_cbet) {
    for (int i = 0; i < envs_; ++i) cbet_.emplace_back(config.intrinsic.count_reset_probability, derive_seed(sampling_seed, 1000 + i));
  }
  episode_actions_.assign(n, {});
  panorama_.assign(n * kPanoramaBytes, 0);
  for (int k = 0; k < sizes; ++k) cores_[k]->reset(config.mazes.first_seed, buffers(k));
  if (config.method == Method::Noveld) {
    episodic_.resize(n);
    for (int i = 0; i < envs_; ++i) episodic_[static_cast<std::size_t>(i)].add(symbolic_.data() + i * kViewBytes, kViewBytes);
  }
  if (counts_cbet) {
    for (int i = 0; i < envs_; ++i) panorama(cores_[i / per_core_]->environment(i % per_core_), panorama_.data() + i * kPanoramaBytes);
  }
}

vector_env::VectorBuffers Actor::buffers(int k) {
  const int o = k * per_core_;
  vector_env::VectorBuffers out;
  out.symbolic = symbolic_.data() + o * kViewBytes;
  out.final_symbolic = final_symbolic_.data() + o * kViewBytes;
  out.reward = reward_.data() + o;
  out.terminated = terminated_.get() + o;
  out.truncated = truncated_.get() + o;
  out.has_final = has_final_.get() + o;
  out.collision = collision_.get() + o;
  out.odometry = odometry_.data() + 3 * o;
  out.motion = motion_.data() + 2 * o;
  out.step = step_.data() + o;
  out.seed = seed_.data() + o;
  out.final_episode_return = final_return_.data() + o;
  out.final_episode_length = final_length_.data() + o;
  return out;
}

void Actor::step_envs(const std::vector<std::int64_t>& actions) {
  for (std::size_t k = 0; k < cores_.size(); ++k) cores_[k]->step(actions.data() + k * per_core_, buffers(static_cast<int>(k)));
}

void Actor::fill_bonus(int t, Rollout& rollout) {
  float* bonus = rollout.bonus[t].data_ptr<float>();
  const std::uint8_t* next = rollout.next_views[t].data_ptr<std::uint8_t>();
  if (config_.method == Method::Count) {
    for (int i = 0; i < envs_; ++i) bonus[i] = static_cast<float>(counts_[i].bonus(next + i * kViewBytes));
  } else if (!cbet_.empty()) {
    std::uint8_t after[kPanoramaBytes];
    for (int i = 0; i < envs_; ++i) {
      // An ended episode is already reset: its panorama is the new episode's, as in the C-BET
      // code, whose environment wrapper resets before the actor looks again.
      panorama(cores_[i / per_core_]->environment(i % per_core_), after);
      std::uint8_t* before = panorama_.data() + i * kPanoramaBytes;
      bonus[i] = static_cast<float>(cbet_[i].bonus(next + i * kViewBytes, before, after));
      std::memcpy(before, after, kPanoramaBytes);
    }
  }
}

Rollout Actor::collect(PolicyNet& policy, PolicyNet* explorer, EpisodeStats& stats) {
  torch::NoGradGuard no_grad;
  const int steps = config_.learner.unroll;
  if (!state_.h.defined()) state_ = policy->initial_state(envs_);
  if (explorer != nullptr && !explorer_state_.h.defined()) explorer_state_ = (*explorer)->initial_state(envs_);
  Rollout r;
  r.views = torch::empty({steps + 1, envs_, kViewBytes}, torch::kUInt8);
  r.next_views = torch::empty({steps, envs_, kViewBytes}, torch::kUInt8);
  r.actions = torch::empty({steps, envs_}, torch::kInt64);
  r.extrinsic = torch::empty({steps, envs_}, torch::kFloat32);
  r.bonus = torch::zeros({steps, envs_}, torch::kFloat32);
  r.ended = torch::empty({steps, envs_}, torch::kFloat32);
  if (explorer != nullptr) r.explorer_logits = torch::empty({steps, envs_, env::kActionCount}, torch::kFloat32);
  if (!episodic_.empty()) r.first_visit = torch::empty({steps, envs_}, torch::kFloat32);
  r.initial = {state_.h.clone(), state_.c.clone()};
  std::vector<std::int64_t> actions(envs_);
  for (int t = 0; t < steps; ++t) {
    std::memcpy(r.views[t].data_ptr<std::uint8_t>(), symbolic_.data(), symbolic_.size());
    PolicyStep out = policy->step(r.views[t], state_);
    torch::Tensor logits = out.logits;
    if (explorer != nullptr) {
      PolicyStep guide = (*explorer)->step(r.views[t], explorer_state_);
      r.explorer_logits[t].copy_(guide.logits);
      logits = logits + guide.logits;
      explorer_state_ = guide.state;
    }
    state_ = out.state;
    const torch::Tensor host = logits.contiguous();
    for (int i = 0; i < envs_; ++i) actions[i] = sample_action(host.data_ptr<float>() + i * env::kActionCount, sampler_);
    std::memcpy(r.actions[t].data_ptr<std::int64_t>(), actions.data(), actions.size() * sizeof(std::int64_t));
    step_envs(actions);
    std::uint8_t* next = r.next_views[t].data_ptr<std::uint8_t>();
    float* extrinsic = r.extrinsic[t].data_ptr<float>();
    float* ended = r.ended[t].data_ptr<float>();
    float* first_visit = episodic_.empty() ? nullptr : r.first_visit[t].data_ptr<float>();
    for (int i = 0; i < envs_; ++i) {
      const bool done = has_final_[i];
      std::memcpy(next + i * kViewBytes, (done ? final_symbolic_ : symbolic_).data() + i * kViewBytes, kViewBytes);
      extrinsic[i] = static_cast<float>(reward_[i]);
      ended[i] = done ? 1.0f : 0.0f;
      if (!episodic_.empty()) {
        // The last view of an ended episode is counted in that episode; the next one starts its
        // table with its first view, which no step of it led to.
        VisitCounts& seen = episodic_[static_cast<std::size_t>(i)];
        first_visit[i] = seen.add(next + i * kViewBytes, kViewBytes) == 1 ? 1.0f : 0.0f;
        if (done) {
          seen.clear();
          seen.add(symbolic_.data() + i * kViewBytes, kViewBytes);
        }
      }
      if (done) {
        episode_actions_[i].clear();
      } else {
        episode_actions_[i].push_back(actions[i]);
      }
      if (done) {
        ++stats.episodes;
        stats.goals += terminated_[i] ? 1 : 0;
        stats.return_sum += final_return_[i];
        stats.length_sum += final_length_[i];
      }
    }
    fill_bonus(t, r);
    const torch::Tensor keep = (1.0 - r.ended[t]).unsqueeze(1);
    state_ = {state_.h * keep, state_.c * keep};
    if (explorer != nullptr) explorer_state_ = {explorer_state_.h * keep, explorer_state_.c * keep};
  }
  std::memcpy(r.views[steps].data_ptr<std::uint8_t>(), symbolic_.data(), symbolic_.size());
  return r;
}

namespace {

torch::Tensor words_tensor(const std::vector<std::uint64_t>& words) {
  torch::Tensor t = torch::empty({static_cast<std::int64_t>(words.size())}, torch::kInt64);
  std::memcpy(t.data_ptr<std::int64_t>(), words.data(), words.size() * sizeof(std::uint64_t));
  return t;
}

torch::Tensor bytes_tensor(const std::string& bytes) {
  torch::Tensor t = torch::empty({static_cast<std::int64_t>(bytes.size())}, torch::kUInt8);
  if (!bytes.empty()) std::memcpy(t.data_ptr<std::uint8_t>(), bytes.data(), bytes.size());
  return t;
}

// A tensor of the archive, checked for its dtype and element count (-1: any).
torch::Tensor read_tensor(torch::serialize::InputArchive& archive, const std::string& key, torch::ScalarType type, std::int64_t count,
                          const std::string& path) {
  torch::Tensor t;
  if (!archive.try_read(key, t)) throw FormatError(path + ": actor state without " + key);
  if (t.scalar_type() != type || t.dim() != 1 || (count >= 0 && t.numel() != count)) {
    throw FormatError(path + ": actor state " + key + " of another shape (" + c10::str(t.sizes()) + ")");
  }
  return t.contiguous();
}

std::string tensor_bytes(const torch::Tensor& t) { return std::string(reinterpret_cast<const char*>(t.data_ptr<std::uint8_t>()), static_cast<std::size_t>(t.numel())); }

}  // namespace

void Actor::save(torch::serialize::OutputArchive& archive) const {
  archive.write("sampler", words_tensor(sampler_.state()));
  archive.write("episode_seeds", words_tensor(seed_));
  std::vector<std::uint64_t> lengths, actions;
  for (const auto& episode : episode_actions_) {
    lengths.push_back(episode.size());
    for (std::int64_t a : episode) actions.push_back(static_cast<std::uint64_t>(a));
  }
  archive.write("episode_lengths", words_tensor(lengths));
  archive.write("episode_actions", words_tensor(actions));
  archive.write("has_lstm_state", c10::IValue(state_.h.defined()));
  if (state_.h.defined()) {
    archive.write("lstm_h", state_.h);
    archive.write("lstm_c", state_.c);
  }
  if (explorer_state_.h.defined()) {
    archive.write("explorer_h", explorer_state_.h);
    archive.write("explorer_c", explorer_state_.c);
  }
  for (std::size_t i = 0; i < counts_.size(); ++i) archive.write("count_" + std::to_string(i), bytes_tensor(counts_[i].state()));
  for (std::size_t i = 0; i < cbet_.size(); ++i) archive.write("cbet_" + std::to_string(i), bytes_tensor(cbet_[i].state()));
  for (std::size_t i = 0; i < episodic_.size(); ++i) archive.write("episodic_" + std::to_string(i), bytes_tensor(episodic_[i].state()));
}

void Actor::restore(torch::serialize::InputArchive& archive, const std::string& path) {
  const auto words = [&](const std::string& key, std::int64_t count) {
    const torch::Tensor t = read_tensor(archive, key, torch::kInt64, count, path);
    std::vector<std::uint64_t> out(static_cast<std::size_t>(t.numel()));
    if (!out.empty()) std::memcpy(out.data(), t.data_ptr<std::int64_t>(), out.size() * sizeof(std::uint64_t));
    return out;
  };
  try {
    sampler_.restore(words("sampler", 6));
    const std::vector<std::uint64_t> seeds = words("episode_seeds", envs_);
    const std::vector<std::uint64_t> lengths = words("episode_lengths", envs_);
    const std::vector<std::uint64_t> actions = words("episode_actions", -1);
    std::size_t at = 0;
    for (int i = 0; i < envs_; ++i) {
      if (lengths[i] > actions.size() - at) throw FormatError(path + ": actor state: episode_actions shorter than episode_lengths");
      episode_actions_[i].assign(actions.begin() + static_cast<std::ptrdiff_t>(at), actions.begin() + static_cast<std::ptrdiff_t>(at + lengths[i]));
      at += lengths[i];
      const int k = i / per_core_;
      cores_[k]->replay(i % per_core_, seeds[i], episode_actions_[i], buffers(k));
    }
    if (at != actions.size()) throw FormatError(path + ": actor state: episode_actions longer than episode_lengths");
    c10::IValue has_state;
    if (!archive.try_read("has_lstm_state", has_state) || !has_state.isBool()) throw FormatError(path + ": actor state without has_lstm_state");
    if (has_state.toBool()) {
      torch::Tensor h, c;
      if (!archive.try_read("lstm_h", h) || !archive.try_read("lstm_c", c)) throw FormatError(path + ": actor state without lstm_h / lstm_c");
      if (h.dim() != 2 || h.size(0) != envs_ || !h.sizes().equals(c.sizes())) throw FormatError(path + ": actor state lstm_h of another shape");
      state_ = {h, c};
      torch::Tensor eh, ec;
      if (archive.try_read("explorer_h", eh) && archive.try_read("explorer_c", ec)) explorer_state_ = {eh, ec};
    }
    for (std::size_t i = 0; i < counts_.size(); ++i) counts_[i].restore(tensor_bytes(read_tensor(archive, "count_" + std::to_string(i), torch::kUInt8, -1, path)));
    for (std::size_t i = 0; i < cbet_.size(); ++i) {
      cbet_[i].restore(tensor_bytes(read_tensor(archive, "cbet_" + std::to_string(i), torch::kUInt8, -1, path)));
      panorama(cores_[i / per_core_]->environment(static_cast<int>(i) % per_core_), panorama_.data() + i * kPanoramaBytes);
    }
    for (std::size_t i = 0; i < episodic_.size(); ++i) {
      episodic_[i].restore(tensor_bytes(read_tensor(archive, "episodic_" + std::to_string(i), torch::kUInt8, -1, path)));
    }
  } catch (const FormatError& e) {
    const std::string what = e.what();
    throw FormatError(what.rfind(path, 0) == 0 ? what : path + ": actor state: " + what);
  }
}

}  // namespace haif::rl
