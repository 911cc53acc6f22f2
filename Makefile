# The quick-start commands (README). Each installs what it is missing (Debian packages) and
# builds into build/:
#   make demo   the testbed binary only (tools/debian-packages.txt), then the default scenario
#   make test   everything (+ tools/debian-packages-test.txt), ctest, the format check: the
#               command to run after a change
#   make check  what CI adds: the tests again under ASan+UBSan, the fuzzers, the benchmarks' build
# .ci/run is `make test` then `make check`.
BUILD ?= build
ASAN_BUILD ?= build-asan
JOBS ?= $(shell nproc)
# -g1: line tables (what a debugger's backtrace and a sanitizer report need) without full debug
# info, which makes the Eigen- and gtest-heavy files compile 25-45 % faster.
CMAKE_FLAGS ?= -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -g1 -DNDEBUG"
# Seconds per fuzz target in `make check` (CI); run longer locally with `make fuzz FUZZ_SECONDS=600`.
FUZZ_SECONDS ?= 30
# Seconds of the ABB EGM loop benchmark in `make bench` (60 for the issue's full minute).
ABB_BENCH_SECONDS ?= 20
export FUZZ_SECONDS

.PHONY: all deps deps-test configure configure-test build demo force-study test test-unit check \
	check-standalone \
	test-asan fuzz format format-check tidy bench bench-build results clean

all: build

deps:
	@bash tools/install-deps.sh

deps-test:
	@bash tools/install-deps.sh --test

$(BUILD)/build.ninja: | deps
	cmake -S . -B $(BUILD) -G Ninja $(CMAKE_FLAGS)

configure: deps $(BUILD)/build.ninja

# Configures again once the test packages are there (CMake then finds GoogleTest, Benchmark).
configure-test: deps-test $(BUILD)/build.ninja
	cmake -S . -B $(BUILD) > /dev/null

build: configure-test
	cmake --build $(BUILD) -j $(JOBS)

# The demo needs the testbed binary only: no tests, no benchmarks.
demo: configure
	cmake --build $(BUILD) -j $(JOBS) --target testbed
	./$(BUILD)/testbed run scenarios/demo.yaml --out renders/demo

# Seed 2 in one command: identification, the four force controllers, Table 3.1, report.html.
force-study: configure
	cmake --build $(BUILD) -j $(JOBS) --target testbed
	./$(BUILD)/testbed force-study --out renders/force_study

# The deterministic result tables in README.md and docs/ (each between <!-- results:NAME:begin -->
# and <!-- results:NAME:end -->): the fingerprint programs, the UR5 lines and the force study run
# headless into $(BUILD)/results/ (about 15 s), then every block is rewritten from them
# (tools/results_tables.py; the ResultsDrift test fails when a committed figure drifts).
results: configure
	cmake --build $(BUILD) -j $(JOBS) --target testbed
	rm -rf $(BUILD)/results
	python3 tools/results_tables.py --run ./$(BUILD)/testbed $(BUILD)/results

# After a change: the unit and end-to-end tests, and formatting.
test: test-unit format-check

# The tests' compiled models (sim/compiled_model_cache.h) go to the build tree, not ~/.cache.
test-unit: build
	TESTBED_MODEL_CACHE=$(CURDIR)/$(BUILD)/model_cache \
	  ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS)

# What CI adds: the same tests under AddressSanitizer + UndefinedBehaviorSanitizer, and a
# bounded run of every fuzz target.
check: test-asan check-standalone fuzz bench-build

# The tests labelled `realtime` (end-to-end runs paced by the wall clock against virtual peers,
# tests/CMakeLists.txt) run once, in `make test`, not again here.
# A second build with the sanitizers: tests only (no benchmarks), -O1 to keep it quick, -g1
# (function names and line tables: what a sanitizer report's stack trace needs), in unity
# batches as the main build (a file-by-file sanitizer build was 18 of a CI run's 32 minutes);
# that every file compiles on its own is check-standalone's job.
$(ASAN_BUILD)/build.ninja: | deps-test
	cmake -S . -B $(ASAN_BUILD) -G Ninja -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS=-O1 \
	  -DCMAKE_CXX_FLAGS_DEBUG=-g1 -DTESTBED_SANITIZE=ON -DTESTBED_BUILD_BENCH=OFF \
	  -DTESTBED_UNITY_BUILD=ON

test-asan: deps-test $(ASAN_BUILD)/build.ninja
	cmake --build $(ASAN_BUILD) -j $(JOBS)
	LSAN_OPTIONS=suppressions=$(CURDIR)/tools/lsan.supp UBSAN_OPTIONS=print_stacktrace=1 \
	  TESTBED_MODEL_CACHE=$(CURDIR)/$(ASAN_BUILD)/model_cache \
	  ctest --test-dir $(ASAN_BUILD) --output-on-failure -j $(JOBS) -LE realtime

# Every file compiles on its own (g++ -fsyntax-only with its own command, from build-files/, a
# tree configured file by file): the files changed within 6 h of the newest commit and those that
# include them (STANDALONE_ALL=1: every file).
check-standalone: deps-test
	bash tools/check-standalone.sh build-files $(JOBS)

fuzz: deps-test
	bash tools/run-fuzzers.sh

format:
	git ls-files '*.h' '*.cc' | xargs clang-format -i

format-check: deps-test
	bash tools/check-format.sh

# clang-tidy (.clang-tidy: bugprone, performance) over our sources, from the ASan tree's compile
# commands: it is built file by file, where build/ lists unity batches (TESTBED_UNITY_BUILD).
tidy: deps-test
	STANDALONE_ALL=1 bash tools/check-standalone.sh build-files $(JOBS)
	run-clang-tidy -p build-files -quiet \
	  '$(CURDIR)/(app|controllers|hal|kinematics|outputs|render|scenario|sim|sysid|tasks)/.*\.cc$$'

# Each program prints its figures and ratios; all of them also land in
# $(BUILD)/bench/summary.json ({"name": value}, units in the names: tools/bench_summary.py), and
# the benchmark table of docs/benchmarks.md is rewritten from it (tools/bench_readme.py).
BENCH_OUT = $(BUILD)/bench/results
bench_gb = TESTBED_BENCH_JSON=$(BENCH_OUT)/$(1).figures.json ./$(BUILD)/bench/$(1) \
	--benchmark_out=$(BENCH_OUT)/$(1).json --benchmark_out_format=json

# The benchmark binaries: not in `make test`'s build, so `make check` builds them (they keep
# compiling in CI) and `make bench` before it runs them.
bench-build: configure-test
	cmake --build $(BUILD) -j $(JOBS) --target benchmarks

bench: build bench-build
	rm -rf $(BENCH_OUT) && mkdir -p $(BENCH_OUT)
	$(call bench_gb,sim_bench)
	$(call bench_gb,render_bench)
	$(call bench_gb,kinematics_bench)
	$(call bench_gb,force_control_bench)
	$(call bench_gb,sysid_bench)
	TESTBED_BENCH_JSON=$(BENCH_OUT)/realtime_loop_bench.json ./$(BUILD)/bench/realtime_loop_bench 10
	TESTBED_BENCH_JSON=$(BENCH_OUT)/ur_loop_bench.json bash bench/ur_loop_bench.sh ./$(BUILD)/testbed 60
	TESTBED_BENCH_JSON=$(BENCH_OUT)/abb_loop_bench.json bash bench/abb_loop_bench.sh ./$(BUILD)/testbed $(ABB_BENCH_SECONDS)
	TESTBED_BENCH_JSON=$(BENCH_OUT)/scenario_runs_bench.json python3 bench/scenario_runs_bench.py ./$(BUILD)/testbed 5
	TESTBED_BENCH_JSON=$(BENCH_OUT)/virtual_ur_connections_bench.json python3 bench/virtual_ur_connections_bench.py ./$(BUILD)/testbed 10000 10
	python3 tools/bench_summary.py $(BENCH_OUT) $(BUILD)/bench/summary.json
	python3 tools/bench_readme.py $(BUILD)/bench/summary.json docs/benchmarks.md

clean:
	rm -rf $(BUILD) $(ASAN_BUILD) build-fuzz
