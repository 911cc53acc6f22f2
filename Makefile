# The two quick-start commands (README): `make demo` and `make test`. Both install what is
# missing (Debian packages, tools/debian-packages.txt), configure and build into build/.
BUILD ?= build
ASAN_BUILD ?= build-asan
JOBS ?= $(shell nproc)
CMAKE_FLAGS ?= -DCMAKE_BUILD_TYPE=RelWithDebInfo
# Seconds per fuzz target in `make test` (CI); run longer locally with `make fuzz FUZZ_SECONDS=600`.
FUZZ_SECONDS ?= 45
export FUZZ_SECONDS

.PHONY: all deps configure build demo force-study test test-unit test-asan fuzz format format-check tidy bench clean

all: build

deps:
	@bash tools/install-deps.sh

$(BUILD)/build.ninja: | deps
	cmake -S . -B $(BUILD) -G Ninja $(CMAKE_FLAGS)

configure: deps $(BUILD)/build.ninja

build: configure
	cmake --build $(BUILD) -j $(JOBS)

demo: build
	./$(BUILD)/testbed run scenarios/demo.yaml --out renders/demo

# Seed 2 in one command: identification, the four force controllers, Table 3.1, report.html.
force-study: build
	./$(BUILD)/testbed force-study --out renders/force_study

# Everything CI checks: the unit and end-to-end tests, formatting, the same tests under
# AddressSanitizer + UndefinedBehaviorSanitizer, and a bounded run of every fuzz target.
test: test-unit format-check test-asan fuzz

test-unit: build
	ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS)

# A second build with the sanitizers: tests only (no benchmarks), -O1 to keep it quick, and
# -g1 (function names and line tables: what a sanitizer report's stack trace needs) instead of
# full debug info, which compiles the Eigen- and gtest-heavy files 25-45 % faster.
$(ASAN_BUILD)/build.ninja: | deps
	cmake -S . -B $(ASAN_BUILD) -G Ninja -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS=-O1 \
	  -DCMAKE_CXX_FLAGS_DEBUG=-g1 -DTESTBED_SANITIZE=ON -DTESTBED_BUILD_BENCH=OFF

test-asan: $(ASAN_BUILD)/build.ninja
	cmake --build $(ASAN_BUILD) -j $(JOBS)
	LSAN_OPTIONS=suppressions=$(CURDIR)/tools/lsan.supp UBSAN_OPTIONS=print_stacktrace=1 \
	  ctest --test-dir $(ASAN_BUILD) --output-on-failure -j $(JOBS)

fuzz: deps
	bash tools/run-fuzzers.sh

format:
	git ls-files '*.h' '*.cc' | xargs clang-format -i

format-check:
	bash tools/check-format.sh

# clang-tidy (.clang-tidy: bugprone, performance) over our sources, from build/'s compile commands.
tidy: build
	run-clang-tidy -p $(BUILD) -quiet \
	  '$(CURDIR)/(app|controllers|hal|kinematics|outputs|render|scenario|sim|sysid|tasks)/.*\.cc$$'

bench: build
	./$(BUILD)/bench/sim_bench
	./$(BUILD)/bench/render_bench
	./$(BUILD)/bench/kinematics_bench
	./$(BUILD)/bench/force_control_bench
	./$(BUILD)/bench/sysid_bench
	./$(BUILD)/bench/realtime_loop_bench 10

clean:
	rm -rf $(BUILD) $(ASAN_BUILD) build-fuzz
