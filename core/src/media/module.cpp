#include "media/module.hpp"

#include <dlfcn.h>

#include <filesystem>
#include <mutex>
#include <string>
#include <vector>

#include "haif/core/error.hpp"

namespace haif::media {
namespace {

constexpr const char* kModuleName = "libhaif_media.so";

// Beside the executable or shared library this code is linked into (haif, a test binary, the
// Python module), then the folder the module was built in (HAIF_MEDIA_MODULE_DIR), where tests
// and an uninstalled Python package find it.
std::vector<std::string> module_candidates() {
  std::vector<std::string> candidates;
  Dl_info self{};
  if (dladdr(reinterpret_cast<void*>(&module_candidates), &self) != 0 && self.dli_fname != nullptr) {
    std::error_code error;
    const auto object = std::filesystem::canonical(self.dli_fname, error);
    if (!error) candidates.push_back((object.parent_path() / kModuleName).string());
  }
#ifdef HAIF_MEDIA_MODULE_DIR
  candidates.push_back(std::string(HAIF_MEDIA_MODULE_DIR) + "/" + kModuleName);
#endif
  return candidates;
}

const Backend& load() {
  const std::vector<std::string> candidates = module_candidates();
  std::string looked;
  for (const std::string& path : candidates) {
    if (!std::filesystem::exists(path)) {
      looked += (looked.empty() ? "" : ", ") + path;
      continue;
    }
    void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (handle == nullptr) throw Error(std::string("cannot load ") + dlerror());
    using Entry = const Backend* (*)();
    const auto entry = reinterpret_cast<Entry>(dlsym(handle, "haif_media_backend"));
    const Backend* found = entry != nullptr ? entry() : nullptr;
    if (found == nullptr || found->version != kBackendVersion) {
      throw Error(path + " is from another haif build (its media interface differs): rebuild it with this binary");
    }
    return *found;
  }
  throw Error(std::string(kModuleName) + " (PNG and video through OpenCV) is missing: looked at " + looked +
              "; rebuild, or copy it beside the binary");
}

}  // namespace

const Backend& backend() {
  // call_once: two threads writing their first PNG load the module once.
  static std::once_flag once;
  static const Backend* loaded = nullptr;
  std::call_once(once, [] { loaded = &load(); });
  return *loaded;
}

}  // namespace haif::media
