#pragma once
// Logging goes through spdlog to stderr, so stdout stays clean for JSON and tables.
#include <string>

namespace haif {

// Level names: trace, debug, info, warn, error, off. Throws UsageError for another name.
void init_logging(const std::string& level);

}  // namespace haif
