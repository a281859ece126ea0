#pragma once
// LibTorch's intra-op thread count, for callers that must not include LibTorch. It is one
// process-wide setting: the evaluation harness sets 1 so that N parallel episodes use N cores.
namespace haif::models {

void set_torch_threads(int threads);
int torch_threads();

}  // namespace haif::models
