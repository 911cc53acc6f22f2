#pragma once
// Compiled MuJoCo models kept on disk (MuJoCo's own binary format, MJB), so a process does not
// compile the same MJCF again: compiling one of our cells costs ~20 ms, a third of a short
// headless run's set-up, and every `testbed` process compiles its cell once. mj_saveModel writes
// the compiled model's buffer and mj_loadModel reads it back, so a cached model is the compiled
// one bit for bit (tests/sim checks the buffers).
//
// The key is a hash of the MJCF text and MuJoCo's version; sim::load_model does not cache a file
// with <include> or file="..." assets (its model depends on more than its text). The folder is
// $TESTBED_MODEL_CACHE, else $XDG_CACHE_HOME/testbed/models, else ~/.cache/testbed/models;
// TESTBED_MODEL_CACHE=off turns it off. Writes go to a temporary file renamed into place, so
// parallel processes never read a partial file; a folder that cannot be written just means no
// cache.
#include <filesystem>
#include <optional>
#include <string>

#include "sim/world.h"

namespace testbed::sim {

class CompiledModelCache {
 public:
  // From the environment, as above; disabled if no folder can be named.
  static CompiledModelCache from_environment();
  explicit CompiledModelCache(std::optional<std::filesystem::path> dir) : dir_(std::move(dir)) {}

  bool enabled() const { return dir_.has_value(); }
  // The cached model for this MJCF text, or null (not cached, unreadable, or disabled).
  ModelPtr load(const std::string& mjcf_text) const;
  // Stores a model compiled from this text; failures are silent (the cache is an optimisation).
  void store(const std::string& mjcf_text, const mjModel& model) const;
  // Where load/store look for this text's model (for tests); empty when disabled.
  std::filesystem::path file_for(const std::string& mjcf_text) const;

 private:
  std::optional<std::filesystem::path> dir_;
};

}  // namespace testbed::sim
