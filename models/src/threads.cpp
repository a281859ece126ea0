#include "haif/models/threads.hpp"

#include <torch/torch.h>

namespace haif::models {

void set_torch_threads(int threads) { torch::set_num_threads(threads); }
int torch_threads() { return torch::get_num_threads(); }

}  // namespace haif::models
