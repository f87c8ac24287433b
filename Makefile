# The two commands of the README. Each installs what is missing (Debian
# packages, through scripts/install-deps.sh), configures a Release build in
# build/, builds with all cores and runs.
BUILD ?= build
JOBS ?= $(shell nproc)
CMAKE_FLAGS ?=

.PHONY: all deps configure build demo test test-arm64 bench sanitize sanitize-thread fuzz docs clean

all: build

deps:
	@bash scripts/install-deps.sh

configure: deps
	@cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS) >/dev/null

build: configure
	@cmake --build $(BUILD) -j $(JOBS) -- --no-print-directory

# The demo scene (samples/rasterizer): the seed's shaders on lanevm's
# software rasterizer, to build/demo.png, then its frame time beside Mesa's
# llvmpipe at 960x540 and 1920x1080, on one thread and on all of them.
demo: build
	@$(BUILD)/samples/rasterizer/lanevm-demo --out $(BUILD)/demo.png --bench

test: build
	@cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

# The VM cross-built for AArch64 and run under qemu-user, bit for bit
# against this machine's scalar reference (scripts/test-arm64.sh). Installs
# the cross compiler and qemu too.
test-arm64: build
	@bash scripts/install-deps.sh --arm64
	@bash scripts/test-arm64.sh $(BUILD) $(BUILD)-arm64

# Every benchmark in one run (lanevm on every backend, native code, Mesa's
# llvmpipe and softpipe), then the report: JSON, Markdown table and plot in
# bench/results, the table printed. Installs Mesa, python3 and gnuplot too.
bench:
	@bash scripts/install-deps.sh --bench
	@$(MAKE) --no-print-directory build
	@DOC=docs/speed.md bash scripts/bench.sh $(BUILD) bench/results

# The sanitizer and fuzzing builds: optimised as the code ships, with line
# tables only (-g1), which is all a sanitizer's report needs for FILE:LINE
# and compiles a quarter faster than full debug information.
SANITIZED = -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -g1 -DNDEBUG" \
            -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O2 -g1 -DNDEBUG"

# The whole suite under AddressSanitizer (with LeakSanitizer) and UBSan,
# optimised (-O2 -g1) as the code ships: the time bounds of the hostile-input
# tests hold there too. One clang build serves the sanitizers and the
# fuzzers: it carries libFuzzer's coverage too, so `make fuzz` links its
# targets in this build instead of compiling everything again. Only what a
# stage runs is built (not the benchmarks).
SANITIZED_CLANG = $(SANITIZED) -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
                  -DLANEVM_SANITIZE=address,undefined -DLANEVM_FUZZ=ON
sanitize: deps
	@cmake -S . -B $(BUILD)-asan $(SANITIZED_CLANG) >/dev/null
	@cmake --build $(BUILD)-asan -j $(JOBS) --target lanevm lanevm-run-lvm lanevm_tests lanevm_c_api_test lanevm-demo lanevm_raster_tests -- --no-print-directory
	@cd $(BUILD)-asan && ctest --output-on-failure -j $(JOBS)

# ThreadSanitizer over the tests that run threads (compiles and draws from
# several threads at once; the rasterizer's tiles on its workers).
sanitize-thread: deps
	@cmake -S . -B $(BUILD)-tsan $(SANITIZED) -DLANEVM_SANITIZE=thread >/dev/null
	@cmake --build $(BUILD)-tsan -j $(JOBS) --target lanevm_thread_tests lanevm_raster_tests -- --no-print-directory
	@$(BUILD)-tsan/tests/lanevm_thread_tests
	@$(BUILD)-tsan/samples/rasterizer/lanevm_raster_tests

# libFuzzer (clang, with ASan and UBSan), in the sanitizer build: each
# target for FUZZ_SECONDS. CI runs the short default; `make fuzz
# FUZZ_SECONDS=3600` is a long run.
FUZZ_SECONDS ?= 10
fuzz: deps
	@cmake -S . -B $(BUILD)-asan $(SANITIZED_CLANG) >/dev/null
	@cmake --build $(BUILD)-asan -j $(JOBS) --target lanevm fuzz_compile fuzz_preprocess fuzz_bytecode fuzz_rundata fuzz_api -- --no-print-directory
	@bash scripts/fuzz.sh $(BUILD)-asan $(FUZZ_SECONDS)

# Rewrites the generated opcode list in vm/README.md from the opcode table.
docs: build
	@{ sed '/<!-- opcodes begin -->/q' vm/README.md; $(BUILD)/tools/lanevm opcodes; \
	   sed -n '/<!-- opcodes end -->/,$$p' vm/README.md; } > vm/README.md.new && mv vm/README.md.new vm/README.md

clean:
	rm -rf $(BUILD) $(BUILD)-asan $(BUILD)-tsan $(BUILD)-arm64
