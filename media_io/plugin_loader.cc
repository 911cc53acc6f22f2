#include "media_io/plugin_loader.h"

#include <dlfcn.h>
#include <fmt/format.h>

#include <atomic>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <stdexcept>
#include <string>
#include <system_error>

namespace testbed::media_io {
namespace {

constexpr const char* kPluginFile = "libtestbed_media_io.so";

// Loads one candidate; on failure returns null and says why in `why`.
const plugin::Api* try_load(const std::filesystem::path& file, std::string& why) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) {
    why = "no such file";
    return nullptr;
  }
  // RTLD_LOCAL: OpenCV's dependencies stay out of the global symbol scope. The handle is never
  // closed: the plugin serves the whole process.
  void* handle = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) {
    why = dlerror();
    return nullptr;
  }
  using Entry = const plugin::Api* (*)();
  const auto entry = reinterpret_cast<Entry>(dlsym(handle, "testbed_media_io_api"));
  if (entry == nullptr) {
    why = "no testbed_media_io_api symbol";
    return nullptr;
  }
  const plugin::Api* api = entry();
  if (api == nullptr || api->abi_version != plugin::kAbiVersion ||
      api->api_size != sizeof(plugin::Api) || std::strcmp(api->opencv_version, CV_VERSION) != 0) {
    why = api == nullptr ? "its table is null"
                         : fmt::format(
                               "built for another testbed (table version {}, {} bytes, "
                               "OpenCV {}; this one {}, {} bytes, OpenCV {})",
                               api->abi_version, api->api_size,
                               api->api_size == sizeof(plugin::Api) ? api->opencv_version : "?",
                               plugin::kAbiVersion, sizeof(plugin::Api), CV_VERSION);
    return nullptr;
  }
  return api;
}

}  // namespace

std::vector<std::filesystem::path> plugin_candidates() {
  std::vector<std::filesystem::path> out;
  if (const char* env = std::getenv("TESTBED_MEDIA_IO_PLUGIN"); env != nullptr && *env != '\0') {
    out.emplace_back(env);
  }
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    out.push_back(exe.parent_path() / kPluginFile);
    out.push_back(exe.parent_path().parent_path() / "lib" / "testbed" / kPluginFile);
  }
#ifdef TESTBED_MEDIA_IO_BUILD_PLUGIN
  out.emplace_back(TESTBED_MEDIA_IO_BUILD_PLUGIN);
#endif
  return out;
}

namespace {
std::atomic<bool> g_loaded{false};
}  // namespace

bool plugin_loaded() { return g_loaded.load(); }

const plugin::Api& plugin_api() {
  static std::once_flag once;
  static const plugin::Api* api = nullptr;
  static std::string failures;
  std::call_once(once, [] {
    for (const std::filesystem::path& file : plugin_candidates()) {
      std::string why;
      api = try_load(file, why);
      if (api != nullptr) {
        g_loaded.store(true);
        return;
      }
      failures += fmt::format("\n  {}: {}", file.string(), why);
    }
  });
  if (api == nullptr) {
    throw std::runtime_error(fmt::format(
        "image and video I/O: no usable {} (set TESTBED_MEDIA_IO_PLUGIN to its path); tried:{}",
        kPluginFile, failures));
  }
  return *api;
}

}  // namespace testbed::media_io
