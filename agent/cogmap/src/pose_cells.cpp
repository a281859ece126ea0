#include "haif/cogmap/pose_cells.hpp"

#include <algorithm>
#include <cmath>

#include "haif/cogmap/geometry.hpp"

namespace haif::cogmap {
namespace {

// A 1-D Gaussian of odd width, normalised to 1: the product of three of them is the normalised
// 3-D kernel exp(-(dx^2+dy^2+dz^2) / (2 sigma^2)) of the reference.
std::vector<float> gaussian_kernel(int width, double sigma) {
  std::vector<float> k(static_cast<std::size_t>(width));
  const int half = width / 2;
  double sum = 0.0;
  for (int i = 0; i < width; ++i) sum += std::exp(-static_cast<double>((i - half) * (i - half)) / (2.0 * sigma * sigma));
  for (int i = 0; i < width; ++i) {
    k[static_cast<std::size_t>(i)] =
        static_cast<float>(std::exp(-static_cast<double>((i - half) * (i - half)) / (2.0 * sigma * sigma)) / sum);
  }
  return k;
}

// Circular mean of a histogram over `n` bins, as a fractional bin index in [0, n).
double circular_mean(const std::vector<double>& histogram, int n, int first_bin) {
  double s = 0.0, c = 0.0;
  for (std::size_t k = 0; k < histogram.size(); ++k) {
    const double angle = 2.0 * kPi * static_cast<double>(first_bin + static_cast<int>(k)) / n;
    s += std::sin(angle) * histogram[k];
    c += std::cos(angle) * histogram[k];
  }
  double v = std::atan2(s, c) * n / (2.0 * kPi);
  if (v < 0.0) v += n;
  if (v >= n) v -= n;
  return v;
}

const PoseCellConfig& validated(const PoseCellConfig& config) {
  config.validate("pose_cells");
  return config;
}

}  // namespace

PoseCells::PoseCells(const PoseCellConfig& config)
    : config_(validated(config)),
      dim_xy_(config.dim_xy),
      dim_th_(config.dim_th),
      cells_(static_cast<std::size_t>(config.dim_xy) * config.dim_xy * config.dim_th, 0.0f),
      excited_(cells_.size()),
      scratch_a_(cells_.size()),
      scratch_b_(cells_.size()),
      excite_kernel_(gaussian_kernel(config.excite_width, config.excite_sigma)),
      inhibit_kernel_(gaussian_kernel(config.inhibit_width, config.inhibit_sigma)),
      excite_kernel_th_(gaussian_kernel(config.excite_width, config.excite_sigma_th)),
      inhibit_kernel_th_(gaussian_kernel(config.inhibit_width, config.inhibit_sigma_th)) {
  for (int t = 0; t < dim_th_; ++t) {
    const double heading = 2.0 * kPi * t / dim_th_;
    layer_cos_.push_back(std::cos(heading));
    layer_sin_.push_back(std::sin(heading));
  }
  reset({dim_xy_ / 2.0, dim_xy_ / 2.0, 0.0});
}

void PoseCells::reset(const PoseCellPoint& p) {
  std::fill(cells_.begin(), cells_.end(), 0.0f);
  inject(p, 1.0);
}

void PoseCells::inject(const PoseCellPoint& p, double energy) {
  if (energy <= 0.0) return;
  const int x = wrap_xy(static_cast<int>(std::lround(p.x)));
  const int y = wrap_xy(static_cast<int>(std::lround(p.y)));
  const int t = wrap_th(static_cast<int>(std::lround(p.th)));
  cells_[index(x, y, t)] += static_cast<float>(energy);
}

void PoseCells::convolve(const std::vector<float>& kernel, const std::vector<float>& kernel_th, const std::vector<float>& in,
                         std::vector<float>& out) {
  // The packet is compact and global inhibition zeroes the rest, so whole rows and layers are
  // zero: they are skipped, which is most of the network.
  convolve_x(kernel, in);
  convolve_y(kernel);
  convolve_theta(kernel_th, out);
}

void PoseCells::convolve_x(const std::vector<float>& kernel, const std::vector<float>& in) {
  const int half = static_cast<int>(kernel.size()) / 2;
  const int width = static_cast<int>(kernel.size());
  const std::size_t row = static_cast<std::size_t>(dim_xy_);
  row_live_.assign(static_cast<std::size_t>(dim_xy_) * dim_th_, 0);
  // Through a row copy padded with its wrapped ends.
  padded_.resize(row + 2 * static_cast<std::size_t>(half));
  for (int t = 0; t < dim_th_; ++t) {
    for (int y = 0; y < dim_xy_; ++y) {
      const float* src = &in[index(0, y, t)];
      float* dst = &scratch_a_[index(0, y, t)];
      bool live = false;
      for (std::size_t x = 0; x < row && !live; ++x) live = src[x] != 0.0f;
      if (!live) {
        std::fill(dst, dst + row, 0.0f);
        continue;
      }
      row_live_[static_cast<std::size_t>(t) * row + static_cast<std::size_t>(y)] = 1;
      for (int x = -half; x < dim_xy_ + half; ++x) padded_[static_cast<std::size_t>(x + half)] = src[wrap_xy(x)];
      for (std::size_t x = 0; x < row; ++x) {
        float acc = 0.0f;
        for (int k = 0; k < width; ++k) acc += kernel[static_cast<std::size_t>(k)] * padded_[x + static_cast<std::size_t>(k)];
        dst[x] = acc;
      }
    }
  }
}

void PoseCells::convolve_y(const std::vector<float>& kernel) {
  const int half = static_cast<int>(kernel.size()) / 2;
  const int width = static_cast<int>(kernel.size());
  const std::size_t row = static_cast<std::size_t>(dim_xy_);
  // Each live row scattered into the rows it reaches.
  layer_live_.assign(static_cast<std::size_t>(dim_th_), 0);
  std::fill(scratch_b_.begin(), scratch_b_.end(), 0.0f);
  for (int t = 0; t < dim_th_; ++t) {
    for (int y = 0; y < dim_xy_; ++y) {
      if (!row_live_[static_cast<std::size_t>(t) * row + static_cast<std::size_t>(y)]) continue;
      layer_live_[static_cast<std::size_t>(t)] = 1;
      const float* src = &scratch_a_[index(0, y, t)];
      for (int k = 0; k < width; ++k) {
        const float w = kernel[static_cast<std::size_t>(k)];
        float* dst = &scratch_b_[index(0, wrap_xy(y - k + half), t)];
        for (std::size_t x = 0; x < row; ++x) dst[x] += w * src[x];
      }
    }
  }
}

void PoseCells::convolve_theta(const std::vector<float>& kernel_th, std::vector<float>& out) {
  const std::size_t layer = static_cast<std::size_t>(dim_xy_) * static_cast<std::size_t>(dim_xy_);
  // Each live layer scattered into the layers it reaches.
  std::fill(out.begin(), out.end(), 0.0f);
  const int half_th = static_cast<int>(kernel_th.size()) / 2;
  for (int t = 0; t < dim_th_; ++t) {
    if (!layer_live_[static_cast<std::size_t>(t)]) continue;
    const float* src = &scratch_b_[index(0, 0, t)];
    for (int k = 0; k < static_cast<int>(kernel_th.size()); ++k) {
      const float w = kernel_th[static_cast<std::size_t>(k)];
      float* dst = &out[index(0, 0, wrap_th(t - k + half_th))];
      for (std::size_t i = 0; i < layer; ++i) dst[i] += w * src[i];
    }
  }
}

void PoseCells::update_dynamics() {
  convolve(excite_kernel_, excite_kernel_th_, cells_, excited_);
  // Inhibition acts on the excited array, as in the reference (step 3 of §5.5).
  convolve(inhibit_kernel_, inhibit_kernel_th_, excited_, cells_);
  const float floor = static_cast<float>(config_.global_inhibition);
  double sum = 0.0;
  for (std::size_t i = 0; i < cells_.size(); ++i) {
    float v = excited_[i] - cells_[i];
    v = v < floor ? 0.0f : v - floor;
    cells_[i] = v;
    sum += v;
  }
  if (sum <= 0.0) {
    // Everything was inhibited away (only after a huge injection elsewhere): keep the packet
    // where the excited activity peaked rather than lose the pose.
    const auto peak = std::max_element(excited_.begin(), excited_.end()) - excited_.begin();
    std::fill(cells_.begin(), cells_.end(), 0.0f);
    cells_[static_cast<std::size_t>(peak)] = 1.0f;
    return;
  }
  const float scale = static_cast<float>(1.0 / sum);
  for (float& v : cells_) v *= scale;
}

void PoseCells::shift_layer(int t, double dx, double dy) {
  // Bilinear shift with wrap: the activity at (x, y) moves to (x + dx, y + dy).
  const double fx = std::floor(dx), fy = std::floor(dy);
  const double ax = dx - fx, ay = dy - fy;
  const int ix = static_cast<int>(fx), iy = static_cast<int>(fy);
  const float w00 = static_cast<float>((1 - ax) * (1 - ay)), w10 = static_cast<float>(ax * (1 - ay));
  const float w01 = static_cast<float>((1 - ax) * ay), w11 = static_cast<float>(ax * ay);
  const std::size_t row = static_cast<std::size_t>(dim_xy_);
  float* src = &cells_[index(0, 0, t)];
  bool live = false;
  for (std::size_t i = 0; i < row * row && !live; ++i) live = src[i] != 0.0f;
  if (!live) return;
  std::vector<int>& x0 = shift_x0_;
  std::vector<int>& x1 = shift_x1_;
  x0.resize(row);
  x1.resize(row);
  for (int x = 0; x < dim_xy_; ++x) {
    x0[static_cast<std::size_t>(x)] = wrap_xy(x - ix);
    x1[static_cast<std::size_t>(x)] = wrap_xy(x - ix - 1);
  }
  float* dst = &scratch_a_[index(0, 0, t)];
  for (int y = 0; y < dim_xy_; ++y) {
    const float* r0 = src + static_cast<std::size_t>(wrap_xy(y - iy)) * row;
    const float* r1 = src + static_cast<std::size_t>(wrap_xy(y - iy - 1)) * row;
    float* d = dst + static_cast<std::size_t>(y) * row;
    for (std::size_t x = 0; x < row; ++x) {
      d[x] = w00 * r0[x0[x]] + w10 * r0[x1[x]] + w01 * r1[x0[x]] + w11 * r1[x1[x]];
    }
  }
  std::copy(dst, dst + row * row, src);
}

void PoseCells::rotate(double cells) {
  const double f = std::floor(cells);
  const double a = cells - f;
  const int shift = static_cast<int>(f);
  const std::size_t layer = static_cast<std::size_t>(dim_xy_) * dim_xy_;
  for (int t = 0; t < dim_th_; ++t) {
    const float* s0 = &cells_[index(0, 0, wrap_th(t - shift))];
    const float* s1 = &cells_[index(0, 0, wrap_th(t - shift - 1))];
    float* dst = &scratch_b_[index(0, 0, t)];
    for (std::size_t i = 0; i < layer; ++i) dst[i] = static_cast<float>(1 - a) * s0[i] + static_cast<float>(a) * s1[i];
  }
  cells_.swap(scratch_b_);
}

void PoseCells::path_integrate(double forward, double right, double turn) {
  if (forward != 0.0 || right != 0.0) {
    const double fwd = forward / config_.cell_size, lat = right / config_.cell_size;
    for (int t = 0; t < dim_th_; ++t) {
      const double c = layer_cos_[static_cast<std::size_t>(t)], s = layer_sin_[static_cast<std::size_t>(t)];
      shift_layer(t, c * fwd - s * lat, s * fwd + c * lat);
    }
  }
  if (turn != 0.0) rotate(turn * dim_th_ / (2.0 * kPi));
}

PoseCellPoint PoseCells::decode() const {
  const auto peak = static_cast<std::size_t>(std::max_element(cells_.begin(), cells_.end()) - cells_.begin());
  const int px = static_cast<int>(peak % static_cast<std::size_t>(dim_xy_));
  const int py = static_cast<int>((peak / static_cast<std::size_t>(dim_xy_)) % static_cast<std::size_t>(dim_xy_));
  const int pt = static_cast<int>(peak / (static_cast<std::size_t>(dim_xy_) * dim_xy_));
  const int w = config_.peak_window;
  const std::size_t n = static_cast<std::size_t>(2 * w + 1);
  std::vector<double> hx(n, 0.0), hy(n, 0.0), ht(n, 0.0);
  for (int dt = -w; dt <= w; ++dt) {
    for (int dy = -w; dy <= w; ++dy) {
      for (int dx = -w; dx <= w; ++dx) {
        const double v = cells_[index(wrap_xy(px + dx), wrap_xy(py + dy), wrap_th(pt + dt))];
        hx[static_cast<std::size_t>(dx + w)] += v;
        hy[static_cast<std::size_t>(dy + w)] += v;
        ht[static_cast<std::size_t>(dt + w)] += v;
      }
    }
  }
  return {circular_mean(hx, dim_xy_, px - w), circular_mean(hy, dim_xy_, py - w), circular_mean(ht, dim_th_, pt - w)};
}

double PoseCells::distance_xy(const PoseCellPoint& a, const PoseCellPoint& b) const {
  auto wrapped = [this](double d) {
    d = std::fmod(std::fabs(d), static_cast<double>(dim_xy_));
    return std::min(d, dim_xy_ - d);
  };
  return std::hypot(wrapped(a.x - b.x), wrapped(a.y - b.y));
}

std::size_t PoseCells::storage_bytes() const {
  return sizeof(float) * (cells_.size() + excited_.size() + scratch_a_.size() + scratch_b_.size() + excite_kernel_.size() +
                          inhibit_kernel_.size() + excite_kernel_th_.size() + inhibit_kernel_th_.size()) +
         sizeof(double) * (layer_cos_.size() + layer_sin_.size());
}

}  // namespace haif::cogmap
