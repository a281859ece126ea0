#include "haif/models/place_model.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numeric>
#include <sstream>

#include <torch/torch.h>

#include "haif/core/error.hpp"
#include "haif/core/files.hpp"
#include "haif/env/observation.hpp"
#include "haif/models/checkpoint.hpp"
#include "haif/models/allocentric_model.hpp"

namespace haif::models {

struct PlaceState {
  PlaceBelief belief;   // batch of one
  int views = 0;
  bool has_room = false;  // `room` decoded from the current belief
  RoomFeatures room;
};

Place::Place() = default;
Place::~Place() = default;
Place::Place(const Place& other) : state_(other.state_ ? std::make_unique<PlaceState>(*other.state_) : nullptr) {
  // Tensors are shared handles: a copy must own its belief, or fusing into one would change both.
  if (state_) {
    state_->belief = {state_->belief.mean.clone(), state_->belief.precision.clone()};
  }
}
Place& Place::operator=(const Place& other) {
  if (this != &other) *this = Place(other);
  return *this;
}
Place::Place(Place&&) noexcept = default;
Place& Place::operator=(Place&&) noexcept = default;
int Place::views() const { return state_ ? state_->views : 0; }

namespace {

constexpr const char* kPlaceFormat = "haif-place 1";

torch::Tensor view_tensor(const std::vector<const std::uint8_t*>& rgb) {
  const auto n = static_cast<int64_t>(rgb.size());
  torch::Tensor bytes = torch::empty({n, 56, 56, 3}, torch::kUInt8);
  for (int64_t i = 0; i < n; ++i) std::memcpy(bytes.data_ptr<std::uint8_t>() + i * env::kViewBytes, rgb[static_cast<std::size_t>(i)], env::kViewBytes);
  return bytes.to(torch::kFloat32).div_(255.0f).permute({0, 3, 1, 2}).contiguous();
}

torch::Tensor pose_tensor(const std::vector<env::Pose>& poses) {
  std::vector<int64_t> flat;
  flat.reserve(poses.size() * 3);
  for (const env::Pose& p : poses) flat.insert(flat.end(), {p.x, p.y, p.dir & 3});
  return torch::tensor(flat, torch::kLong).reshape({static_cast<int64_t>(poses.size()), 3});
}

// [N, 3, 56, 56] -> [N][56][56][3] floats.
std::vector<float> to_hwc(const torch::Tensor& images) {
  const torch::Tensor hwc = images.permute({0, 2, 3, 1}).contiguous();
  return std::vector<float>(hwc.data_ptr<float>(), hwc.data_ptr<float>() + hwc.numel());
}

}  // namespace

struct PlaceModel::Impl {
  AllocentricModel model{nullptr};
  std::int64_t checkpoint_step = 0;

  explicit Impl(AllocentricModel m) : model(std::move(m)) {
    // Mostly-black views make denormal activations, which x86 computes slowly.
    at::globalContext().setFlushDenormal(true);
    model->eval();
  }

  PlaceState& state(const Place& place) const {
    if (!place.state_) throw UsageError("allocentric model: the place was moved from");
    return *place.state_;
  }

  const RoomFeatures& room(const Place& place) {
    PlaceState& s = state(place);
    if (!s.has_room) {
      s.room = model->decode_room(s.belief.mean, s.belief);
      s.has_room = true;
    }
    return s.room;
  }

  torch::Tensor render(const Place& place, const torch::Tensor& poses) {
    return model->render(room(place), poses.unsqueeze(0)).squeeze(0);  // [N, 3, 56, 56]
  }
};

PlaceModel::PlaceModel(const std::string& checkpoint_path) {
  AlloCheckpoint checkpoint = load_checkpoint<models::AllocentricModel>(checkpoint_path);
  impl_ = std::make_unique<Impl>(checkpoint.model);
  impl_->checkpoint_step = checkpoint.step;
}

PlaceModel::PlaceModel(std::shared_ptr<AllocentricModelImpl> model) : impl_(std::make_unique<Impl>(AllocentricModel(std::move(model)))) {}
PlaceModel::~PlaceModel() = default;
PlaceModel::PlaceModel(PlaceModel&&) noexcept = default;
PlaceModel& PlaceModel::operator=(PlaceModel&&) noexcept = default;

Place PlaceModel::new_place() const {
  torch::InferenceMode guard;
  Place place;
  place.state_ = std::make_unique<PlaceState>();
  place.state_->belief = impl_->model->prior(1);
  return place;
}

void PlaceModel::add_view(Place& place, const std::uint8_t* rgb, const env::Pose& pose) { add_views(place, {rgb}, {pose}); }

void PlaceModel::add_views(Place& place, const std::vector<const std::uint8_t*>& rgb, const std::vector<env::Pose>& poses) {
  if (rgb.size() != poses.size()) throw UsageError("allocentric model: " + std::to_string(rgb.size()) + " views but " + std::to_string(poses.size()) + " poses");
  if (rgb.empty()) return;
  torch::InferenceMode guard;
  PlaceState& s = impl_->state(place);
  const ViewEvidence all = impl_->model->encode(view_tensor(rgb), pose_tensor(poses));
  for (int64_t k = 0; k < all.cells.size(0); ++k) {
    s.belief = impl_->model->fuse(s.belief, {all.cells.narrow(0, k, 1), all.mean.narrow(0, k, 1), all.precision.narrow(0, k, 1)});
  }
  s.views += static_cast<int>(rgb.size());
  s.has_room = false;
}

std::vector<float> PlaceModel::predict(const Place& place, const std::vector<env::Pose>& poses) {
  if (poses.empty()) return {};
  torch::InferenceMode guard;
  return to_hwc(impl_->render(place, pose_tensor(poses)));
}

PlaceEvaluation PlaceModel::evaluate(const Place& place, const std::vector<env::Pose>& poses) {
  PlaceEvaluation out;
  if (poses.empty()) return out;
  torch::InferenceMode guard;
  const torch::Tensor p = pose_tensor(poses);
  const torch::Tensor views = impl_->render(place, p);
  // Re-encoding its own prediction tells how much the belief would still move at that pose.
  const ViewEvidence evidence = impl_->model->encode(views, p);
  const torch::Tensor gain = impl_->model->fusion_gain(impl_->state(place).belief, evidence);
  const torch::Tensor precision_gain = impl_->model->precision_gain(impl_->state(place).belief, evidence);
  out.views = to_hwc(views);
  out.info_gain.assign(gain.data_ptr<float>(), gain.data_ptr<float>() + gain.numel());
  out.precision_gain.assign(precision_gain.data_ptr<float>(), precision_gain.data_ptr<float>() + precision_gain.numel());
  return out;
}

float PlaceModel::prediction_error(const Place& place, const std::uint8_t* rgb, const env::Pose& pose) {
  torch::InferenceMode guard;
  const torch::Tensor predicted = impl_->render(place, pose_tensor({pose}));
  return (predicted - view_tensor({rgb})).pow(2).mean().item<float>();
}

std::vector<PoseMatch> PlaceModel::best_matching_poses(const Place& place, const std::uint8_t* rgb, const std::vector<env::Pose>& candidates,
                                                       int count) {
  if (candidates.empty() || count <= 0) return {};
  torch::InferenceMode guard;
  const torch::Tensor predicted = impl_->render(place, pose_tensor(candidates));
  const torch::Tensor errors = (predicted - view_tensor({rgb})).pow(2).mean({1, 2, 3}).contiguous();
  const float* e = errors.data_ptr<float>();
  std::vector<int> order(candidates.size());
  std::iota(order.begin(), order.end(), 0);
  const auto keep = std::min<std::size_t>(static_cast<std::size_t>(count), order.size());
  // Ties keep candidate order, so the answer does not depend on the sort implementation.
  std::partial_sort(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(keep), order.end(),
                    [&](int a, int b) { return e[a] < e[b] || (e[a] == e[b] && a < b); });
  std::vector<PoseMatch> out;
  for (std::size_t i = 0; i < keep; ++i) out.push_back({candidates[static_cast<std::size_t>(order[i])], e[order[i]]});
  return out;
}

std::vector<float> PlaceModel::descriptor(const Place& place) {
  torch::InferenceMode guard;
  const torch::Tensor d = impl_->room(place).descriptor.contiguous();
  return std::vector<float>(d.data_ptr<float>(), d.data_ptr<float>() + d.numel());
}

double PlaceModel::entropy(const Place& place) const {
  torch::InferenceMode guard;
  const PlaceBelief& b = impl_->state(place).belief;
  const torch::Tensor p = b.precision.narrow(1, 0, impl_->model->config().cells());
  return (0.5 * std::log(2.0 * M_PI * M_E) - 0.5 * p.log()).sum().item<double>();
}

void PlaceModel::save_place(const Place& place, const std::string& path) const {
  const PlaceState& s = impl_->state(place);
  const torch::Tensor mean = s.belief.mean.contiguous(), precision = s.belief.precision.contiguous();
  std::ostringstream out;
  out << kPlaceFormat << " grid " << impl_->model->config().grid << " latent " << impl_->model->config().cell_latent << " views " << s.views
      << "\n";
  out.write(reinterpret_cast<const char*>(mean.data_ptr<float>()), static_cast<std::streamsize>(mean.numel() * sizeof(float)));
  out.write(reinterpret_cast<const char*>(precision.data_ptr<float>()), static_cast<std::streamsize>(precision.numel() * sizeof(float)));
  write_file_atomic(path, out.str());
}

Place PlaceModel::load_place(const std::string& path) const {
  const std::string bytes = read_file(path);
  const std::size_t newline = bytes.find('\n');
  std::istringstream header(bytes.substr(0, newline == std::string::npos ? 0 : newline));
  std::string magic, version, grid_key, latent_key, views_key;
  int grid = 0, latent = 0, views = 0;
  header >> magic >> version >> grid_key >> grid >> latent_key >> latent >> views_key >> views;
  if (newline == std::string::npos || magic + " " + version != kPlaceFormat || grid_key != "grid" || latent_key != "latent" || views_key != "views") {
    throw FormatError(path + ": not a haif place belief (expected a '" + std::string(kPlaceFormat) + "' header)");
  }
  const AlloModelConfig& config = impl_->model->config();
  if (grid != config.grid || latent != config.cell_latent) {
    throw FormatError(path + ": a belief of grid " + std::to_string(grid) + " x latent " + std::to_string(latent) + ", but the model has grid " +
                      std::to_string(config.grid) + " x latent " + std::to_string(config.cell_latent));
  }
  const int64_t count = static_cast<int64_t>(config.cells() + 1) * config.cell_latent;
  const std::size_t expected = newline + 1 + 2 * static_cast<std::size_t>(count) * sizeof(float);
  if (bytes.size() != expected || views < 0) throw FormatError(path + ": truncated or damaged place belief");
  Place place = new_place();
  PlaceState& s = *place.state_;
  std::memcpy(s.belief.mean.data_ptr<float>(), bytes.data() + newline + 1, static_cast<std::size_t>(count) * sizeof(float));
  std::memcpy(s.belief.precision.data_ptr<float>(), bytes.data() + newline + 1 + static_cast<std::size_t>(count) * sizeof(float),
              static_cast<std::size_t>(count) * sizeof(float));
  if (!torch::isfinite(s.belief.mean).all().item<bool>() || !(s.belief.precision > 0).all().item<bool>()) {
    throw FormatError(path + ": damaged place belief (non-finite mean or non-positive precision)");
  }
  s.views = views;
  return place;
}

int PlaceModel::grid() const { return impl_->model->config().grid; }
std::int64_t PlaceModel::checkpoint_step() const { return impl_->checkpoint_step; }
int PlaceModel::descriptor_size() const { return impl_->model->config().descriptor; }

std::vector<env::Pose> pose_box(int x0, int x1, int y0, int y1) {
  std::vector<env::Pose> poses;
  for (int x = x0; x <= x1; ++x)
    for (int y = y0; y <= y1; ++y)
      for (int dir = 0; dir < 4; ++dir) poses.push_back({x, y, dir});
  return poses;
}

std::vector<env::Pose> room_pose_range(int room_tiles) {
  const int r = std::max(room_tiles - 1, 0);
  return pose_box(-r, r, -r, r);
}

}  // namespace haif::models
