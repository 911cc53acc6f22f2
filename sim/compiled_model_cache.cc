#include "sim/compiled_model_cache.h"

#include <fmt/format.h>
#include <unistd.h>

#include <atomic>
#include <cstdint>
#include <cstdlib>
#include <system_error>

namespace testbed::sim {
namespace {

// FNV-1a, 64 bit: a content key, not a security boundary (std::hash is not stable across
// library versions, and the key names a file that outlives the process).
std::uint64_t fnv1a(const std::string& text) {
  std::uint64_t h = 14695981039346656037ull;
  for (const unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

std::optional<std::filesystem::path> env_path(const char* name) {
  const char* v = std::getenv(name);
  if (!v || !*v) return std::nullopt;
  return std::filesystem::path(v);
}

}  // namespace

CompiledModelCache CompiledModelCache::from_environment() {
  if (const char* v = std::getenv("TESTBED_MODEL_CACHE"); v && *v) {
    if (std::string(v) == "off") return CompiledModelCache(std::nullopt);
    return CompiledModelCache(std::filesystem::path(v));
  }
  if (auto xdg = env_path("XDG_CACHE_HOME")) return CompiledModelCache(*xdg / "testbed/models");
  if (auto home = env_path("HOME")) return CompiledModelCache(*home / ".cache/testbed/models");
  return CompiledModelCache(std::nullopt);
}

std::filesystem::path CompiledModelCache::file_for(const std::string& mjcf_text) const {
  if (!dir_) return {};
  return *dir_ / fmt::format("{:016x}-mujoco{}.mjb", fnv1a(mjcf_text), mj_version());
}

ModelPtr CompiledModelCache::load(const std::string& mjcf_text) const {
  if (!dir_) return nullptr;
  const std::filesystem::path file = file_for(mjcf_text);
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) return nullptr;
  // mj_loadModel checks the file's header, sizes and version, and returns null on a mismatch;
  // an error it raises instead (our handler throws) is a miss too: the caller compiles.
  try {
    return ModelPtr(mj_loadModel(file.c_str(), nullptr));
  } catch (const std::exception&) {
    return nullptr;
  }
}

void CompiledModelCache::store(const std::string& mjcf_text, const mjModel& model) const {
  if (!dir_) return;
  std::error_code ec;
  std::filesystem::create_directories(*dir_, ec);
  if (ec) return;
  static std::atomic<unsigned> counter{0};
  const std::filesystem::path file = file_for(mjcf_text);
  const std::filesystem::path tmp =
      file.string() + fmt::format(".tmp{}-{}", static_cast<long>(getpid()), counter++);
  mj_saveModel(&model, tmp.c_str(), nullptr, 0);
  // mj_saveModel reports no error: an empty file is a failed write (a full disk, no
  // permission); a short one is caught by mj_loadModel's checks when it is read.
  const std::uintmax_t size = std::filesystem::file_size(tmp, ec);
  if (ec || size == 0) {
    std::filesystem::remove(tmp, ec);
    return;
  }
  std::filesystem::rename(tmp, file, ec);
  if (ec) std::filesystem::remove(tmp, ec);
}

}  // namespace testbed::sim
