#include "perturb_options.hpp"

#include "haif/core/error.hpp"

namespace haif::tools {

perturb::PerturbSpec PerturbFlag::spec() const {
  if (option == nullptr || option->count() == 0) return perturb::PerturbSpec{};
  try {
    return perturb::parse_perturb_spec(text, "--perturb");
  } catch (const ConfigError& e) {
    // A flag's value: a usage error (exit 2), with the parser's message naming key and range.
    throw UsageError(e.what());
  }
}

void add_perturb_flag(CLI::App& app, PerturbFlag& flag) {
  flag.option = app.add_option("--perturb", flag.text,
                               "perturb what the agent sees and its odometry: a level (mild, moderate, severe) and/or KEY=VALUE,... "
                               "(noise, brightness, contrast, hue, blur, patches, patch_size, drop, slip, heading_bias; views=LEVEL, "
                               "drift=LEVEL); docs/ROBUSTNESS.md");
}

}  // namespace haif::tools
