#include "haif/cogmap/map_render.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <string>

#include "haif/core/error.hpp"

namespace haif::cogmap {
namespace {

// Colours are written in RGB order: the buffer is ours, OpenCV only draws into it.
const cv::Scalar kBackground(250, 250, 250);
const cv::Scalar kLinkWalked(120, 120, 120);
const cv::Scalar kLinkConfirmed(30, 30, 30);
const cv::Scalar kLinkInferred(200, 200, 200);
const cv::Scalar kPlace(40, 110, 220);
const cv::Scalar kCurrent(220, 40, 40);
const cv::Scalar kDoor(30, 160, 60);
const cv::Scalar kAgent(240, 150, 0);

// Draws the map into `canvas`, a map pose p landing at pixel (frame ∘ p) * ppc: `frame` places
// the map's origin (and heading) in the picture's cell coordinates.
void draw_map(cv::Mat& canvas, const CognitiveMap& map, const Pose2& frame, double ppc, const MapRenderStyle& style) {
  const ExperienceMap& graph = map.experiences();
  auto px = [&](const Pose2& p) {
    const Pose2 q = compose(frame, p);
    return cv::Point(static_cast<int>(std::lround(q.x * ppc)), static_cast<int>(std::lround(q.y * ppc)));
  };
  auto tick = [&](const cv::Point& c, double theta, double length) {
    return c + cv::Point(static_cast<int>(std::lround(std::cos(theta + frame.theta) * length)),
                         static_cast<int>(std::lround(std::sin(theta + frame.theta) * length)));
  };
  const int radius = std::max(3, static_cast<int>(ppc) / 2);
  for (const Link& l : graph.links()) {
    const cv::Scalar colour = l.traversals == 0 ? kLinkInferred : (l.traversals > 1 ? kLinkConfirmed : kLinkWalked);
    cv::line(canvas, px(graph.experience(l.a).pose), px(graph.experience(l.b).pose), colour, l.traversals > 1 ? 3 : 1,
             cv::LINE_AA);
  }
  for (const Experience& e : graph.experiences()) {
    if (style.doors) {
      for (const Pose2& d : e.doors) {
        const cv::Point c = px(compose(e.pose, d));
        cv::rectangle(canvas, c - cv::Point(radius / 2, radius / 2), c + cv::Point(radius / 2, radius / 2), kDoor, cv::FILLED);
      }
    }
    const cv::Point c = px(e.pose);
    const cv::Scalar colour = e.id == map.current() ? kCurrent : kPlace;
    cv::circle(canvas, c, radius, colour, cv::FILLED, cv::LINE_AA);
    // A tick shows the heading of the place's local frame.
    cv::line(canvas, c, tick(c, e.pose.theta, radius * 2), colour, 2, cv::LINE_AA);
    if (style.labels) {
      cv::putText(canvas, std::to_string(e.id), c + cv::Point(radius + 2, -radius - 2), cv::FONT_HERSHEY_SIMPLEX,
                  std::max(0.3, ppc / 40.0), cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
    }
  }
  if (graph.size() > 0) {
    const Pose2 agent = map.global_pose();
    const cv::Point a = px(agent);
    cv::circle(canvas, a, std::max(2, radius / 2), kAgent, cv::FILLED, cv::LINE_AA);
    cv::line(canvas, a, tick(a, agent.theta, radius * 1.5), kAgent, 2, cv::LINE_AA);
  }
}

}  // namespace

ImageRGB render_cognitive_map(const CognitiveMap& map, const MapRenderStyle& style) {
  const ExperienceMap& graph = map.experiences();
  double x0 = 0.0, y0 = 0.0, x1 = 0.0, y1 = 0.0;
  bool first = true;
  auto include = [&](const Pose2& p) {
    if (first) {
      x0 = x1 = p.x;
      y0 = y1 = p.y;
      first = false;
    }
    x0 = std::min(x0, p.x);
    x1 = std::max(x1, p.x);
    y0 = std::min(y0, p.y);
    y1 = std::max(y1, p.y);
  };
  for (const Experience& e : graph.experiences()) {
    include(e.pose);
    for (const Pose2& d : e.doors) include(compose(e.pose, d));
  }
  include(map.global_pose());
  const double ppc = style.pixels_per_cell;
  const int width = static_cast<int>(std::ceil((x1 - x0 + 2 * style.margin_cells) * ppc)) + 1;
  const int height = static_cast<int>(std::ceil((y1 - y0 + 2 * style.margin_cells) * ppc)) + 1;
  constexpr double kMaxPixels = 64.0 * 1024 * 1024;
  if (static_cast<double>(width) * height > kMaxPixels) {
    throw Error("map render: the map spans " + std::to_string(x1 - x0) + " x " + std::to_string(y1 - y0) +
                " cells, too large a picture at " + std::to_string(style.pixels_per_cell) + " pixels per cell");
  }
  ImageRGB image(width, height);
  cv::Mat canvas(height, width, CV_8UC3, image.pixels.data());
  canvas.setTo(kBackground);
  const Pose2 origin{(style.margin_cells - x0), (style.margin_cells - y0), 0.0};
  draw_map(canvas, map, origin, ppc, style);
  return image;
}

void draw_cognitive_map_over(ImageRGB& maze, const CognitiveMap& map, const Pose2& world_of_map, int tile_size, const MapRenderStyle& style) {
  if (maze.width <= 0 || maze.height <= 0 || tile_size <= 0) throw Error("map render: an empty maze picture");
  cv::Mat canvas(maze.height, maze.width, CV_8UC3, maze.pixels.data());
  // Cell (x, y) is drawn with its centre at pixel ((x + 0.5), (y + 0.5)) * tile_size.
  const Pose2 frame = compose(Pose2{0.5, 0.5, 0.0}, world_of_map);
  draw_map(canvas, map, frame, tile_size, style);
}

}  // namespace haif::cogmap
