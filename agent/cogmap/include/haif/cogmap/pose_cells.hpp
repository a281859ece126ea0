#pragma once
// The pose-cell network: a continuous attractor over (x, y, theta), wrapping on all three axes
// (REFERENCE.md §5.5, after OpenRatSLAM). Activity lives in one contiguous float array; the
// Gaussian kernels are separable, so excitation and inhibition are three 1-D circular passes each.
#include <cstddef>
#include <vector>

#include "haif/cogmap/config.hpp"

namespace haif::cogmap {

// A position on the network, in cells (fractional), each axis in [0, dim).
struct PoseCellPoint {
  double x = 0.0;
  double y = 0.0;
  double th = 0.0;
};

class PoseCells {
 public:
  explicit PoseCells(const PoseCellConfig& config);

  // A single unit of activity at the cell nearest to `p`.
  void reset(const PoseCellPoint& p);
  // Adds `energy` at the cell nearest to `p` (a view cell recalling where it was seen).
  void inject(const PoseCellPoint& p, double energy);
  // Excitation, inhibition, global inhibition and normalisation to a sum of 1.
  void update_dynamics();
  // Moves the packet by a displacement given in the agent's frame (grid cells, forward and to
  // the right) and a rotation (radians); each theta layer moves along its own heading.
  void path_integrate(double forward, double right, double turn);
  // Decodes the peak: argmax, then a circular population vector per axis over its window.
  PoseCellPoint decode() const;

  // Wrap-aware distance in the (x, y) plane, cells.
  double distance_xy(const PoseCellPoint& a, const PoseCellPoint& b) const;

  int dim_xy() const { return dim_xy_; }
  int dim_th() const { return dim_th_; }
  const std::vector<float>& activity() const { return cells_; }
  std::size_t storage_bytes() const;

 private:
  std::size_t index(int x, int y, int t) const {
    return (static_cast<std::size_t>(t) * dim_xy_ + static_cast<std::size_t>(y)) * dim_xy_ + static_cast<std::size_t>(x);
  }
  int wrap_xy(int v) const { return ((v % dim_xy_) + dim_xy_) % dim_xy_; }
  int wrap_th(int v) const { return ((v % dim_th_) + dim_th_) % dim_th_; }
  // out = circular separable convolution of `in`: `kernel` on x and y, `kernel_th` on theta.
  void convolve(const std::vector<float>& kernel, const std::vector<float>& kernel_th, const std::vector<float>& in,
                std::vector<float>& out);
  // Its three passes: x (in -> scratch_a_, marking live rows), y (scratch_a_ -> scratch_b_,
  // marking live layers), theta (scratch_b_ -> out).
  void convolve_x(const std::vector<float>& kernel, const std::vector<float>& in);
  void convolve_y(const std::vector<float>& kernel);
  void convolve_theta(const std::vector<float>& kernel_th, std::vector<float>& out);
  void shift_layer(int t, double dx, double dy);
  void rotate(double cells);

  PoseCellConfig config_;
  int dim_xy_;
  int dim_th_;
  std::vector<float> cells_;
  std::vector<float> excited_;
  std::vector<float> scratch_a_;
  std::vector<float> scratch_b_;
  std::vector<float> excite_kernel_;
  std::vector<float> inhibit_kernel_;
  std::vector<float> excite_kernel_th_;
  std::vector<float> inhibit_kernel_th_;
  std::vector<double> layer_cos_;
  std::vector<double> layer_sin_;
  // Work buffers, kept to avoid allocations per step.
  std::vector<char> row_live_;
  std::vector<char> layer_live_;
  std::vector<float> padded_;
  std::vector<int> shift_x0_;
  std::vector<int> shift_x1_;
};

}  // namespace haif::cogmap
