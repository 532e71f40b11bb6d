# The commands a newcomer needs: `make run` and `make test`. Each first installs any missing
# Debian packages (scripts/deps.sh), then configures and builds with CMake.
BUILD_DIR ?= build
SANITIZE_DIR ?= build-sanitize
JOBS ?= $(shell nproc)
CMAKE_FLAGS ?= -DCMAKE_BUILD_TYPE=RelWithDebInfo -DVOXSCOPE_WERROR=ON
# Tracked files and new ones git does not ignore, so a file is formatted before its first commit.
SOURCES = $(shell git ls-files --cached --others --exclude-standard '*.cpp' '*.h')

.PHONY: all deps build run test sanitize bench format format-check clean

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

# The unit tests under AddressSanitizer and UndefinedBehaviorSanitizer; any report fails.
sanitize: deps
	cmake -S . -B $(SANITIZE_DIR) -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS="-O1" \
	    -DVOXSCOPE_SANITIZE=ON -DVOXSCOPE_WERROR=ON -DVOXSCOPE_BUILD_BENCH=OFF
	cmake --build $(SANITIZE_DIR) -j$(JOBS) --target voxscope_unit_tests voxscope
	ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
	    ctest --test-dir $(SANITIZE_DIR) -L unit --output-on-failure -j$(JOBS)

bench: build
	$(BUILD_DIR)/bench/voxscope_core_bench --benchmark_counters_tabular=true

format: deps
	clang-format -i $(SOURCES)

format-check: deps
	clang-format --dry-run --Werror $(SOURCES)

clean:
	rm -rf $(BUILD_DIR) $(SANITIZE_DIR)
