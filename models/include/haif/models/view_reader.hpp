#pragma once
// What the agent asks of the view reader, without LibTorch in sight: the 7x7 cells of one view
// (index i * 7 + j, i = view column, j = view row, as Observation::symbolic orders them), each
// with its floor colour and how sure the reader is. Runs under torch::InferenceMode.
#include <array>
#include <cstdint>
#include <memory>
#include <string>

#include "haif/env/types.hpp"

namespace haif::models {

class ViewReaderModelImpl;

struct ViewReading {
  std::array<env::Object, 49> objects{};
  std::array<std::array<std::uint8_t, 3>, 49> colours{};  // floor colour, 0..255
  std::array<float, 49> confidence{};                     // probability of the object named
};

class ViewReader {
 public:
  // Loads a checkpoint (run checkpoint or shipped weights); FormatError when it is not one.
  explicit ViewReader(const std::string& checkpoint_path);
  // Wraps a model in memory (tests); the reader shares, never copies, its weights.
  explicit ViewReader(std::shared_ptr<ViewReaderModelImpl> model);
  ~ViewReader();
  ViewReader(ViewReader&&) noexcept;
  ViewReader& operator=(ViewReader&&) noexcept;

  // One 56x56x3 view in the environment's layout.
  ViewReading read(const std::uint8_t* rgb) const;

 private:
  std::shared_ptr<ViewReaderModelImpl> model_;
};

}  // namespace haif::models
