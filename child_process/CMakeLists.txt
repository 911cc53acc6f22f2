# testbed_child_process: starting a child process that dies with its parent (PR_SET_PDEATHSIG,
# its own process group), for the console's run and the sweep's runs. A leaf: POSIX only, so
# console/ and sweep/ (which must not depend on each other) may both link it.
add_library(testbed_child_process STATIC tied_child.cc)
target_include_directories(testbed_child_process PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(testbed_child_process PRIVATE testbed_warnings)
