#include "relocation/map_matcher.hpp"

#include <algorithm>
#include <cstdlib>

#include "haif/env/observation.hpp"
#include "haif/env/view.hpp"

namespace haif::active {
namespace {

using baselines::Occupancy;

constexpr std::uint32_t kColourKnown = 1u << 28;
constexpr int kAgentI = 3, kAgentJ = 6;

bool cells_differ(std::uint32_t a, std::uint32_t b) {
  if (a == 0 || b == 0) return false;
  if ((a >> 24 & 0xF) != (b >> 24 & 0xF)) return true;
  if (!(a & kColourKnown) || !(b & kColourKnown)) return false;
  const Colour ca{static_cast<std::uint8_t>(a >> 16), static_cast<std::uint8_t>(a >> 8), static_cast<std::uint8_t>(a)};
  const Colour cb{static_cast<std::uint8_t>(b >> 16), static_cast<std::uint8_t>(b >> 8), static_cast<std::uint8_t>(b)};
  return colours_differ(ca, cb);
}

// What a forward step does under a pose's map: 0 unknown, 1 blocked, 2 moves.
int forward_outcome(const baselines::LocalMap& map, const env::Pose& pose) {
  const env::Vec2 d = env::direction_vector(pose.dir);
  const Occupancy o = map.at(pose.x + d.x, pose.y + d.y);
  return o == Occupancy::Unknown ? 0 : o == Occupancy::Blocked ? 1 : 2;
}

}  // namespace

MapAgreement MapMatcher::compare(const std::array<env::Object, 49>& objects, const ViewColours& colours, const env::Pose& pose) const {
  MapAgreement a;
  for (int i = 0; i < env::kViewTiles; ++i) {
    for (int j = 0; j < env::kViewTiles; ++j) {
      const env::Object o = objects[static_cast<std::size_t>(i * env::kViewTiles + j)];
      if (o == env::Object::Unseen || (i == kAgentI && j == kAgentJ)) continue;
      const env::Vec2 w = env::view_to_world(pose, i, j);
      const Occupancy known = map_.at(w.x, w.y);
      if (known == Occupancy::Unknown) continue;
      ++a.compared;
      bool contradicts = baselines::classify(o) != known;
      if (!contradicts && use_colour_ && o == env::Object::Floor) {
        const auto it = colours_.find({w.x, w.y});
        contradicts = it != colours_.end() && colours_differ(colours[static_cast<std::size_t>(i * env::kViewTiles + j)], it->second);
      }
      if (contradicts) ++a.contradicted;
    }
  }
  return a;
}

std::vector<env::Pose> MapMatcher::consistent_poses(const std::array<env::Object, 49>& objects, const ViewColours& colours,
                                                    const std::vector<env::Vec2>& cells, double slack, int limit) const {
  std::vector<std::pair<double, env::Pose>> scored;
  for (const env::Vec2& c : cells) {
    for (int dir = 0; dir < 4; ++dir) {
      const env::Pose p{c.x, c.y, dir};
      const MapAgreement a = compare(objects, colours, p);
      // A pose whose view the map knows nothing of is no evidence for standing there.
      if (a.compared == 0) continue;
      scored.emplace_back(static_cast<double>(a.contradicted) / a.compared, p);
    }
  }
  if (scored.empty()) return {};
  std::stable_sort(scored.begin(), scored.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  const double bound = scored.front().first + slack;
  std::vector<env::Pose> out;
  for (const auto& [share, p] : scored) {
    if (share > bound || static_cast<int>(out.size()) == limit) break;
    out.push_back(p);
  }
  return out;
}

std::uint32_t MapMatcher::predicted_cell(const env::Vec2& w) const {
  const Occupancy o = map_.at(w.x, w.y);
  if (o == Occupancy::Unknown) return 0;
  std::uint32_t code = static_cast<std::uint32_t>(o) << 24;
  if (use_colour_ && o == Occupancy::Free) {
    const auto it = colours_.find({w.x, w.y});
    if (it != colours_.end()) code |= kColourKnown | std::uint32_t{it->second[0]} << 16 | std::uint32_t{it->second[1]} << 8 | it->second[2];
  }
  return code;
}

PredictedView MapMatcher::predict(const env::Pose& pose) const {
  const std::uint64_t visible = map_.visible_from(pose);
  PredictedView cells{};
  for (int j = 0; j < env::kViewTiles; ++j) {
    for (int i = 0; i < env::kViewTiles; ++i) {
      const int k = env::EgoView::index(i, j);
      if (((visible >> k) & 1u) && !(i == kAgentI && j == kAgentJ)) cells[static_cast<std::size_t>(k)] = predicted_cell(env::view_to_world(pose, i, j));
    }
  }
  return cells;
}

double MapMatcher::separation(const std::vector<env::Pose>& poses, const Policy& policy, const std::vector<KnownStep>& known) const {
  const std::size_t n = poses.size();
  if (n < 2 || policy.empty()) return 0.0;
  // Each pose followed through the policy: per step, the forward outcome and the predicted view.
  std::vector<std::vector<int>> outcomes(n, std::vector<int>(policy.size(), 0));
  std::vector<std::vector<PredictedView>> views(n, std::vector<PredictedView>(policy.size()));
  for (std::size_t h = 0; h < n; ++h) {
    env::Pose p = poses[h];
    for (std::size_t t = 0; t < policy.size(); ++t) {
      const KnownStep k = t < known.size() ? known[t] : KnownStep{};
      if (policy[t] == env::Action::Forward && k.bumps) {
        // Stays put under every pose: the bump tells nothing apart.
      } else if (policy[t] == env::Action::Forward) {
        outcomes[h][t] = forward_outcome(map_, p);
        if (outcomes[h][t] != 1) p = advance(p, env::Action::Forward);
      } else {
        p = advance(p, policy[t]);
      }
      if (!k.seen) views[h][t] = predict(p);  // else all zero: nothing new to see
    }
  }
  double total = 0.0;
  for (std::size_t a = 0; a < n; ++a) {
    for (std::size_t b = a + 1; b < n; ++b) {
      for (std::size_t t = 0; t < policy.size(); ++t) {
        const int oa = outcomes[a][t], ob = outcomes[b][t];
        // One pose stays at a wall its map knows, the other walks into a cell its map does not
        // know: in truth both move alike, so from here on the pair cannot be predicted.
        if ((oa == 1 && ob == 0) || (oa == 0 && ob == 1)) break;
        bool differ = oa != 0 && ob != 0 && oa != ob;
        for (std::size_t k = 0; k < 49 && !differ; ++k) differ = cells_differ(views[a][t][k], views[b][t][k]);
        if (differ) {
          total += 1.0 / static_cast<double>(t + 1);
          break;
        }
      }
    }
  }
  return total / static_cast<double>(n * (n - 1) / 2);
}

}  // namespace haif::active
