# The commands a newcomer needs: `make run` and `make test`. Each first installs any missing
# Debian packages (scripts/deps.sh), then configures and builds with CMake.
BUILD_DIR ?= build
SANITIZE_DIR ?= build-sanitize
JOBS ?= $(shell nproc)
CMAKE_FLAGS ?= -DCMAKE_BUILD_TYPE=RelWithDebInfo -DVOXSCOPE_WERROR=ON
# Tracked files and new ones git does not ignore, so a file is formatted before its first commit.
SOURCES = $(shell git ls-files --cached --others --exclude-standard '*.cpp' '*.h')

FUZZ_DIR ?= build-fuzz
FUZZ_SECONDS ?= 60

.PHONY: all deps build run test sanitize bench bench-compare fuzz format format-check clean

all: build

deps:
	@bash scripts/deps.sh

build: deps
	cmake -S . -B $(BUILD_DIR) $(CMAKE_FLAGS)
	cmake --build $(BUILD_DIR) -j$(JOBS)

# The application on the built-in phantom; it needs a display (X11 or Wayland).
run: build
	@if [ -z "$$DISPLAY$$WAYLAND_DISPLAY" ]; then \
	    echo "No display (DISPLAY and WAYLAND_DISPLAY are empty): start it from a desktop session,"; \
	    echo "or under a virtual one: xvfb-run -a $(BUILD_DIR)/voxscope --screenshot out.png"; \
	    exit 1; \
	fi
	$(BUILD_DIR)/voxscope

test: build
	ctest --test-dir $(BUILD_DIR) --output-on-failure -j$(JOBS)

# Every test (unit, GL on llvmpipe, the widget tests and the 60 s monkey) under
# AddressSanitizer, LeakSanitizer and UndefinedBehaviorSanitizer; any report fails.
sanitize: deps
	cmake -S . -B $(SANITIZE_DIR) -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS="-O1" \
	    -DVOXSCOPE_SANITIZE=ON -DVOXSCOPE_WERROR=ON -DVOXSCOPE_BUILD_BENCH=OFF
	cmake --build $(SANITIZE_DIR) -j$(JOBS)
	ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
	    ctest --test-dir $(SANITIZE_DIR) --output-on-failure -j$(JOBS)

# Each libFuzzer target for FUZZ_SECONDS, from its seed corpus in fuzz/corpus (new inputs it
# finds go to $(FUZZ_DIR)/corpus, crashes to $(FUZZ_DIR)/crash-*). fuzz_dicom_reader reads
# through the voxscope-read child process, as the application does: Debian's GDCM 3.0 keeps its
# assertions, and an input that makes it abort is a refusal there, not a finding; a sanitizer
# report inside the child is one (reproduce it with $(FUZZ_DIR)/voxscope-read volume FILE).
fuzz: deps
	CC=clang CXX=clang++ cmake -S . -B $(FUZZ_DIR) -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	    -DVOXSCOPE_FUZZ=ON -DVOXSCOPE_BUILD_BENCH=OFF
	cmake --build $(FUZZ_DIR) -j$(JOBS) --target fuzz_raw_loader fuzz_transfer_function fuzz_slicer_presets \
	    fuzz_scene fuzz_nrrd_reader fuzz_metaimage_reader fuzz_nifti_reader fuzz_dicom_reader
	for target in raw_loader transfer_function slicer_presets scene nrrd_reader metaimage_reader nifti_reader \
	    dicom_reader; do \
	    mkdir -p $(FUZZ_DIR)/corpus/$$target && \
	    LSAN_OPTIONS=suppressions=tests/lsan.supp $(FUZZ_DIR)/fuzz/fuzz_$$target -max_total_time=$(FUZZ_SECONDS) -rss_limit_mb=2048 \
	        -malloc_limit_mb=1024 -artifact_prefix=$(FUZZ_DIR)/ \
	        $(FUZZ_DIR)/corpus/$$target fuzz/corpus/$$target || exit 1; \
	done

bench: build
	$(BUILD_DIR)/bench/voxscope_core_bench --benchmark_counters_tabular=true
	$(BUILD_DIR)/bench/voxscope_pass_bench --benchmark_counters_tabular=true

# Voxscope against VTK 9.1's GPU and CPU ray casters doing the same work (scripts/bench_compare.py):
# one table of ms per frame, results.json and side-by-side first frames in $(BUILD_DIR)/bench-compare.
# About 2.5 minutes on a quiet 2-core machine with FRAMES=5; not part of CI. Example:
#   make bench-compare DATASETS=foot MODES=dvr FRAMES=10 VOXSCOPE_ARGS="--pipeline compute"
FRAMES ?= 5
GPU_SHADED_FRAMES ?= 0
DATASETS ?= foot,bonsai,cthead16,pancreas16
MODES ?= mip,dvr,dvr-shaded
VOXSCOPE_ARGS ?=

bench-compare: build
	@bash scripts/deps.sh bench
	/usr/bin/python3 scripts/bench_compare.py --voxscope $(BUILD_DIR)/voxscope \
	    --out $(BUILD_DIR)/bench-compare --frames $(FRAMES) --gpu-shaded-frames $(GPU_SHADED_FRAMES) \
	    --datasets $(DATASETS) --modes $(MODES) --voxscope-args="$(VOXSCOPE_ARGS)"

format: deps
	clang-format -i $(SOURCES)

format-check: deps
	clang-format --dry-run --Werror $(SOURCES)

clean:
	rm -rf $(BUILD_DIR) $(SANITIZE_DIR) $(FUZZ_DIR)
