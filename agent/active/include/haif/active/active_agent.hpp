#pragma once
// The hierarchical active-inference agent. Each step it
//   1. folds the view into its world (src/world/world.hpp, picked once from the config: the cells
//      decoded from the view's tiles in an occupancy map, or, under the paper preset, the floor
//      its egocentric model predicts), in the frame of its odometry, and digests the view with
//      the egocentric model;
//   2. updates its place (allocentric belief) and the cognitive map;
//   3. scores L-shaped policies, truncated at the first collision the egocentric model predicts,
//      by expected free energy (allocentric and egocentric information gain, preference), and
//      when nothing nearby is left to learn adds routes to the map's unexplored edges;
//   4. executes the first action of a policy drawn from softmax(-gamma G).
// A goal it has seen is reached by the shortest known route; after an unannounced move it is lost
// and acts by G_doubt until one (place, pose) hypothesis explains its views.
#include <memory>
#include <string>

#include <vector>

#include "haif/active/agent_config.hpp"
#include "haif/agent/agent.hpp"
#include "haif/core/image.hpp"

namespace haif::active {

class ActiveAgent : public agent::Agent {
 public:
  // `view_checkpoint` is read only under cell_reader "learned" (empty: the shipped weights/view.pt).
  ActiveAgent(const AgentConfig& config, const std::string& ego_checkpoint, const std::string& allo_checkpoint,
              const std::string& view_checkpoint = "");
  ~ActiveAgent() override;
  std::string name() const override { return "haif"; }
  void begin_episode(const agent::TaskInfo& task, const env::Observation& first) override;
  void change_task(const agent::TaskInfo& task, const env::Observation& current) override;
  agent::StepOutput act(const env::Observation& observation) override;

  // For pictures of the last decision (haif run --video): the allocentric model's predicted views
  // along the chosen policy (at most `count`, the place's belief, 56x56), and the cognitive map.
  std::vector<ImageRGB> imagined_views(int count) const;
  ImageRGB cognitive_map_picture(int pixels_per_cell) const;
  // Draws the cognitive map over a picture of the maze (tile_size pixels per cell), placed by the
  // agent's true pose now: where the map's places sit off their rooms, the map has drifted.
  void draw_map_over(ImageRGB& maze, const env::Pose& true_pose, int tile_size) const;

  struct State;

 private:
  std::unique_ptr<State> s_;
};

}  // namespace haif::active
