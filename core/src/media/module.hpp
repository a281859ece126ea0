#pragma once
// Loads libhaif_media.so (media/backend.hpp) on first use.
#include "media/backend.hpp"

namespace haif::media {

// The module's functions, loaded once per process from beside the binary (or library) that holds
// haif_core, else from the build folder it was built in. Throws Error, in one line, when the
// module is missing or of another version.
const Backend& backend();

}  // namespace haif::media
