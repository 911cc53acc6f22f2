#pragma once
// Finds and loads libtestbed_media_io.so once per process (thread-safe).
#include <filesystem>
#include <vector>

#include "media_io/plugin_api.h"

namespace testbed::media_io {

// The plugin's table. Throws std::runtime_error naming every path tried (and why each failed)
// if no usable plugin is found.
const plugin::Api& plugin_api();

// Where plugin_api() looks, in order: $TESTBED_MEDIA_IO_PLUGIN (a file), next to the executable
// (the build tree's testbed), <executable>/../lib/testbed/ (an installed testbed), and the
// plugin this executable was built with (tests and benchmarks in the build tree's subfolders).
std::vector<std::filesystem::path> plugin_candidates();

// Whether this process has loaded the plugin (for tests of what does not need it).
bool plugin_loaded();

}  // namespace testbed::media_io
