#pragma once
// Precompiled header of the LibTorch layers.
#include <torch/torch.h>
