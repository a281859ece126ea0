#include "haif/core/logging.hpp"

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include "haif/core/error.hpp"

namespace haif {

void init_logging(const std::string& level) {
  const auto parsed = spdlog::level::from_str(level);
  if (parsed == spdlog::level::off && level != "off") {
    throw UsageError("--log-level: unknown level '" + level + "' (trace, debug, info, warn, error, off)");
  }
  auto logger = spdlog::get("haif");
  if (!logger) {
    logger = spdlog::stderr_color_mt("haif");
    logger->set_pattern("[%H:%M:%S %^%l%$] %v");
  }
  logger->set_level(parsed);
  spdlog::set_default_logger(logger);
}

}  // namespace haif
