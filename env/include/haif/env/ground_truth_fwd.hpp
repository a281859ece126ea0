#pragma once
namespace haif::env {
struct GroundTruth;
}
