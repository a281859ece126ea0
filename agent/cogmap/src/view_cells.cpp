#include "haif/cogmap/view_cells.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "haif/core/error.hpp"

namespace haif::cogmap {
namespace {

double norm(const float* v, int n) {
  double s = 0.0;
  for (int i = 0; i < n; ++i) s += static_cast<double>(v[i]) * v[i];
  return std::sqrt(s);
}

}  // namespace

void ViewCells::check_dimension(const std::vector<float>& descriptor) const {
  if (descriptor.empty()) throw Error("view cells: empty place descriptor");
  for (float v : descriptor) {
    if (!std::isfinite(v)) throw Error("view cells: place descriptor holds a value that is not finite");
  }
  if (dimension_ != 0 && static_cast<int>(descriptor.size()) != dimension_) {
    throw Error("view cells: place descriptor has " + std::to_string(descriptor.size()) + " values, the map's have " +
                std::to_string(dimension_));
  }
}

void ViewCells::decay_all() {
  for (ViewCell& c : cells_) c.decay = std::max(0.0, c.decay - config_.global_decay);
}

double ViewCells::score_unchecked(int id, const std::vector<float>& descriptor) const {
  const float* t = &templates_[static_cast<std::size_t>(id) * static_cast<std::size_t>(dimension_)];
  const double dn = norm(descriptor.data(), dimension_);
  const double tn = norms_[static_cast<std::size_t>(id)];
  if (dn == 0.0 || tn == 0.0) return 1.0;
  double dot = 0.0;
  for (int i = 0; i < dimension_; ++i) dot += static_cast<double>(t[i]) * descriptor[static_cast<std::size_t>(i)];
  return 1.0 - std::fabs(dot) / (dn * tn);
}

double ViewCells::score(int id, const std::vector<float>& descriptor) const {
  if (id < 0 || id >= size()) throw Error("view cells: no cell " + std::to_string(id) + " (" + std::to_string(size()) + " cells)");
  check_dimension(descriptor);
  return score_unchecked(id, descriptor);
}

std::optional<ViewMatch> ViewCells::match(const std::vector<float>& descriptor) const {
  check_dimension(descriptor);
  if (cells_.empty()) return std::nullopt;
  std::vector<double> scores(cells_.size());
  double best = 2.0;
  for (int id = 0; id < size(); ++id) {
    scores[static_cast<std::size_t>(id)] = score_unchecked(id, descriptor);
    best = std::min(best, scores[static_cast<std::size_t>(id)]);
  }
  if (best > config_.match_threshold) return std::nullopt;
  // Ties within 0.001 go to the newest cell, as in the reference.
  for (int id = size() - 1; id >= 0; --id) {
    if (scores[static_cast<std::size_t>(id)] <= best + 1e-3) return ViewMatch{id, scores[static_cast<std::size_t>(id)]};
  }
  return std::nullopt;
}

int ViewCells::create(const std::vector<float>& descriptor, const PoseCellPoint& pose_cell) {
  check_dimension(descriptor);
  dimension_ = static_cast<int>(descriptor.size());
  ViewCell c;
  c.id = size();
  c.decay = config_.active_decay;
  c.pose_cell = pose_cell;
  cells_.push_back(c);
  templates_.insert(templates_.end(), descriptor.begin(), descriptor.end());
  norms_.push_back(static_cast<float>(norm(descriptor.data(), dimension_)));
  return c.id;
}

void ViewCells::activate(int id, const std::vector<float>& descriptor) {
  check_dimension(descriptor);
  ViewCell& c = cells_.at(static_cast<std::size_t>(id));
  c.decay += config_.active_decay;
  float* t = &templates_[static_cast<std::size_t>(id) * static_cast<std::size_t>(dimension_)];
  const float rate = static_cast<float>(config_.template_rate);
  for (int i = 0; i < dimension_; ++i) t[i] = (1.0f - rate) * t[i] + rate * descriptor[static_cast<std::size_t>(i)];
  update_norm(id);
}

void ViewCells::add_experience(int id, int experience) {
  auto& list = cells_.at(static_cast<std::size_t>(id)).experiences;
  if (std::find(list.begin(), list.end(), experience) == list.end()) list.push_back(experience);
}

double ViewCells::injection(int id, double energy) const {
  const double decay = std::min(cells_.at(static_cast<std::size_t>(id)).decay, 100.0);
  return std::max(0.0, energy * (30.0 - std::exp(1.2 * decay)) / 30.0);
}

std::vector<float> ViewCells::template_of(int id) const {
  const auto begin = templates_.begin() + static_cast<std::ptrdiff_t>(id) * dimension_;
  return {begin, begin + dimension_};
}

std::size_t ViewCells::storage_bytes() const {
  std::size_t bytes = sizeof(ViewCell) * cells_.capacity() + sizeof(float) * (templates_.capacity() + norms_.capacity());
  for (const ViewCell& c : cells_) bytes += sizeof(int) * c.experiences.capacity();
  return bytes;
}

void ViewCells::update_norm(int id) {
  const float* t = &templates_[static_cast<std::size_t>(id) * static_cast<std::size_t>(dimension_)];
  norms_[static_cast<std::size_t>(id)] = static_cast<float>(norm(t, dimension_));
}

}  // namespace haif::cogmap
