#pragma once
// View cells: one template per remembered place descriptor (REFERENCE.md §5.4). A descriptor
// matches a template when 1 - |cos| <= match_threshold. Templates share one contiguous array.
#include <cstddef>
#include <optional>
#include <vector>

#include <nlohmann/json.hpp>

#include "haif/cogmap/config.hpp"
#include "haif/cogmap/pose_cells.hpp"

namespace haif::cogmap {

struct ViewCell {
  int id = 0;
  double decay = 0.0;            // recent activity; injection into the pose cells fades with it
  PoseCellPoint pose_cell;       // where the pose-cell packet was when the view was first seen
  std::vector<int> experiences;  // places showing this view (several when places look alike)
};

struct ViewMatch {
  int cell = -1;
  double score = 1.0;  // 1 - |cos|
};

class ViewCells {
 public:
  explicit ViewCells(const ViewCellConfig& config) : config_(config) {}

  // Every cell loses global_decay (floor 0): called once per step.
  void decay_all();
  // The best template for `descriptor` within the threshold (ties: the highest id), or none.
  std::optional<ViewMatch> match(const std::vector<float>& descriptor) const;
  // The score of `descriptor` against cell `id`.
  double score(int id, const std::vector<float>& descriptor) const;
  int create(const std::vector<float>& descriptor, const PoseCellPoint& pose_cell);
  // Marks cell `id` active this step (decay += active_decay) and blends the descriptor in.
  void activate(int id, const std::vector<float>& descriptor);
  void add_experience(int id, int experience);

  // Injection energy of cell `id` for an energy scale `energy`: the reference's
  // energy * (30 - exp(1.2 * decay)) / 30, cut at 0, so only freshly re-seen views inject.
  double injection(int id, double energy) const;

  int size() const { return static_cast<int>(cells_.size()); }
  int dimension() const { return dimension_; }
  const ViewCell& cell(int id) const { return cells_.at(static_cast<std::size_t>(id)); }
  std::vector<float> template_of(int id) const;
  std::size_t storage_bytes() const;

  const std::vector<float>& templates() const { return templates_; }

  // The save format's "view_cells" section (docs/COGNITIVE_MAP.md): {dimension, cells}.
  nlohmann::json to_json() const;
  // Reads that section; each cell's experience ids must be below `experiences`, the number of
  // experiences in the file (that both sides list each other is the map's check).
  static ViewCells from_json(ConfigReader section, int experiences, const ViewCellConfig& config);

  // Throws Error for an empty descriptor, a non-finite value, or a size other than the templates'.
  void check_dimension(const std::vector<float>& descriptor) const;

 private:
  double score_unchecked(int id, const std::vector<float>& descriptor) const;
  void update_norm(int id);

  ViewCellConfig config_;
  int dimension_ = 0;
  std::vector<ViewCell> cells_;
  std::vector<float> templates_;  // cells_.size() * dimension_
  std::vector<float> norms_;      // |template| per cell
};

}  // namespace haif::cogmap
