// The reference's tile rasteriser (REFERENCE.md §1.8), reproduced operation for operation in
// double precision so that truncations land exactly where numpy's do. It runs only to fill tile
// atlases, never per step.
#include <cmath>
#include <functional>
#include <vector>

#include "haif/core/error.hpp"
#include "haif/env/render.hpp"

namespace haif::env {
namespace {

using Shape = std::function<bool(double, double)>;

struct Canvas {
  int size;
  std::vector<std::uint8_t> rgb;  // size * size * 3
  explicit Canvas(int s) : size(s), rgb(static_cast<std::size_t>(s) * s * 3, 0) {}

  void fill(const Shape& inside, double r, double g, double b) {
    // numpy stores a float colour into uint8 by truncation.
    const std::uint8_t colour[3] = {static_cast<std::uint8_t>(r), static_cast<std::uint8_t>(g), static_cast<std::uint8_t>(b)};
    for (int y = 0; y < size; ++y) {
      for (int x = 0; x < size; ++x) {
        const double yf = (y + 0.5) / size;
        const double xf = (x + 0.5) / size;
        if (!inside(xf, yf)) continue;
        std::uint8_t* p = rgb.data() + (static_cast<std::size_t>(y) * size + x) * 3;
        p[0] = colour[0];
        p[1] = colour[1];
        p[2] = colour[2];
      }
    }
  }
};

Shape rect(double xmin, double xmax, double ymin, double ymax) {
  return [=](double x, double y) { return x >= xmin && x <= xmax && y >= ymin && y <= ymax; };
}

Shape circle(double cx, double cy, double r) {
  return [=](double x, double y) { return (x - cx) * (x - cx) + (y - cy) * (y - cy) <= r * r; };
}

Shape triangle(double ax, double ay, double bx, double by, double cx, double cy) {
  return [=](double x, double y) {
    const double v0x = cx - ax, v0y = cy - ay;
    const double v1x = bx - ax, v1y = by - ay;
    const double v2x = x - ax, v2y = y - ay;
    const double dot00 = v0x * v0x + v0y * v0y;
    const double dot01 = v0x * v1x + v0y * v1y;
    const double dot02 = v0x * v2x + v0y * v2y;
    const double dot11 = v1x * v1x + v1y * v1y;
    const double dot12 = v1x * v2x + v1y * v2y;
    const double inv_denom = 1 / (dot00 * dot11 - dot01 * dot01);
    const double u = (dot11 * dot02 - dot01 * dot12) * inv_denom;
    const double v = (dot00 * dot12 - dot01 * dot02) * inv_denom;
    return u >= 0 && v >= 0 && (u + v) < 1;
  };
}

Shape rotated(Shape inner, double cx, double cy, double theta) {
  return [=](double x, double y) {
    x = x - cx;
    y = y - cy;
    const double x2 = cx + x * std::cos(-theta) - y * std::sin(-theta);
    const double y2 = cy + y * std::cos(-theta) + x * std::sin(-theta);
    return inner(x2, y2);
  };
}

struct Rgb {
  double r, g, b;
};

Rgb palette(Colour colour) {
  switch (colour) {
    case Colour::Red:
      return {255, 0, 0};
    case Colour::Green:
      return {0, 255, 0};
    case Colour::Blue:
      return {0, 0, 255};
    case Colour::Purple:
      return {112, 39, 195};
    case Colour::Yellow:
      return {255, 255, 0};
    case Colour::Grey:
      return {100, 100, 100};
    case Colour::Black:
      return {0, 0, 0};
    case Colour::White:
    case Colour::WhiteFloor:
      return {255, 255, 255};
  }
  return {0, 0, 0};
}

void draw_object(Canvas& canvas, Cell cell) {
  const Rgb c = palette(cell.colour);
  switch (cell.object) {
    case Object::Unseen:
    case Object::Empty:
      return;
    case Object::Wall:
    case Object::Goal:
      canvas.fill(rect(0, 1, 0, 1), c.r, c.g, c.b);
      return;
    case Object::Floor:
      canvas.fill(rect(0.031, 1, 0.031, 1), c.r / 2, c.g / 2, c.b / 2);
      return;
    case Object::Door:
      if (cell.state == kDoorOpen) {
        canvas.fill(rect(0.88, 1.00, 0.00, 1.00), c.r, c.g, c.b);
        canvas.fill(rect(0.92, 0.96, 0.04, 0.96), 0, 0, 0);
        return;
      }
      canvas.fill(rect(0.00, 1.00, 0.00, 1.00), c.r, c.g, c.b);
      canvas.fill(rect(0.04, 0.96, 0.04, 0.96), 0, 0, 0);
      canvas.fill(rect(0.08, 0.92, 0.08, 0.92), c.r, c.g, c.b);
      canvas.fill(rect(0.12, 0.88, 0.12, 0.88), 0, 0, 0);
      canvas.fill(circle(0.75, 0.50, 0.08), c.r, c.g, c.b);
      return;
    default:
      throw Error(std::string("cannot render object '") + object_name(cell.object) + "'");
  }
}

}  // namespace

ImageRGB rasterise_tile(std::optional<Cell> cell, std::optional<int> agent_dir, bool highlight, int tile_size) {
  constexpr int kSubdivisions = 3;
  Canvas canvas(tile_size * kSubdivisions);
  canvas.fill(rect(0, 0.031, 0, 1), 100, 100, 100);
  canvas.fill(rect(0, 1, 0, 0.031), 100, 100, 100);
  if (cell) draw_object(canvas, *cell);
  if (agent_dir) {
    const Shape agent = rotated(triangle(0.12, 0.19, 0.87, 0.50, 0.12, 0.81), 0.5, 0.5, 0.5 * M_PI * *agent_dir);
    canvas.fill(agent, 255, 0, 0);
  }
  if (highlight) {
    for (auto& p : canvas.rgb) {
      double blended = p + 0.30 * (255 - p);
      blended = blended < 0 ? 0 : (blended > 255 ? 255 : blended);
      p = static_cast<std::uint8_t>(blended);
    }
  }
  // numpy: reshape then mean over the sub-columns, then over the sub-rows; the float result is
  // stored into the uint8 image by truncation.
  ImageRGB tile(tile_size, tile_size);
  const int n = canvas.size;
  for (int ty = 0; ty < tile_size; ++ty) {
    for (int tx = 0; tx < tile_size; ++tx) {
      for (int ch = 0; ch < 3; ++ch) {
        double column_means[kSubdivisions];
        for (int sy = 0; sy < kSubdivisions; ++sy) {
          double sum = 0;
          for (int sx = 0; sx < kSubdivisions; ++sx) {
            sum += canvas.rgb[(static_cast<std::size_t>(ty * kSubdivisions + sy) * n + (tx * kSubdivisions + sx)) * 3 + ch];
          }
          column_means[sy] = sum / kSubdivisions;
        }
        double sum = 0;
        for (int sy = 0; sy < kSubdivisions; ++sy) sum += column_means[sy];
        tile.pixel(tx, ty)[ch] = static_cast<std::uint8_t>(sum / kSubdivisions);
      }
    }
  }
  return tile;
}

}  // namespace haif::env
