#pragma once
// What the agent and the evaluators ask of the allocentric model, without LibTorch in sight.
// A Place is one belief (one room); poses are in the place's own frame (place_frame.hpp). Every
// call runs under torch::InferenceMode and predicts from the belief mean, so it is deterministic.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "haif/env/types.hpp"

namespace haif::models {

class AllocentricModelImpl;
struct PlaceState;

class Place {
 public:
  Place();
  ~Place();
  Place(const Place& other);
  Place& operator=(const Place& other);
  Place(Place&&) noexcept;
  Place& operator=(Place&&) noexcept;
  int views() const;  // views fused so far

 private:
  friend class PlaceModel;
  std::unique_ptr<PlaceState> state_;
};

struct PoseMatch {
  env::Pose pose;
  float error = 0.0f;  // mean squared pixel error in [0, 1]
};

struct PlaceEvaluation {
  std::vector<float> views;      // [pose][56][56][3] in [0, 1], predicted from the belief
  std::vector<float> info_gain;  // per pose: KL(belief after fusing its predicted view || belief now)
  std::vector<float> precision_gain;  // per pose: the same view's expected gain by precision alone
};

class PlaceModel {
 public:
  // Loads a checkpoint (run checkpoint or shipped weights); FormatError when it is not one.
  explicit PlaceModel(const std::string& checkpoint_path);
  explicit PlaceModel(std::shared_ptr<AllocentricModelImpl> model);
  ~PlaceModel();
  PlaceModel(PlaceModel&&) noexcept;
  PlaceModel& operator=(PlaceModel&&) noexcept;

  Place new_place() const;  // the prior: nothing seen yet
  // Fuses a view (56x56x3 uint8, the environment's layout) seen at `pose`.
  void add_view(Place& place, const std::uint8_t* rgb, const env::Pose& pose);
  void add_views(Place& place, const std::vector<const std::uint8_t*>& rgb, const std::vector<env::Pose>& poses);

  // Predicted views at every pose, in one batch: [pose][56][56][3] floats in [0, 1].
  std::vector<float> predict(const Place& place, const std::vector<env::Pose>& poses);
  // Predicted views and the expected information gain of visiting each pose, in one batch.
  PlaceEvaluation evaluate(const Place& place, const std::vector<env::Pose>& poses);
  // Mean squared error between the predicted and the given view at `pose`.
  float prediction_error(const Place& place, const std::uint8_t* rgb, const env::Pose& pose);
  // The `count` candidate poses whose predicted view best matches `rgb`, best first.
  std::vector<PoseMatch> best_matching_poses(const Place& place, const std::uint8_t* rgb, const std::vector<env::Pose>& candidates,
                                             int count);
  // A fixed-size summary of the belief for the cognitive map's view cells.
  std::vector<float> descriptor(const Place& place);
  // Belief entropy summed over the grid (nats); it stops falling once every seen cell is floored.
  double entropy(const Place& place) const;

  // Writes atomically; load throws FormatError for a file of another model shape or a damaged one.
  void save_place(const Place& place, const std::string& path) const;
  Place load_place(const std::string& path) const;

  int grid() const;
  // The training step of the checkpoint it was loaded from (0 when built from a module).
  std::int64_t checkpoint_step() const;
  int descriptor_size() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Every pose whose position lies in [x0, x1] x [y0, y1] of the place frame, 4 directions each.
std::vector<env::Pose> pose_box(int x0, int x1, int y0, int y1);
// Every pose from which a room of `room_tiles` tiles may be seen by a place begun inside it:
// positions within room_tiles - 1 of the origin.
std::vector<env::Pose> room_pose_range(int room_tiles);

}  // namespace haif::models
