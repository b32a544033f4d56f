# reliefseg: `make demo` and `make test` are the two commands of the README's quick start.
JOBS ?= $(shell nproc)
DATA ?= $(abspath ../shared/data)
FUZZ_SECONDS ?= 30
CMAKE_FLAGS = -G Ninja -DRELIEFSEG_DATA_DIR=$(DATA)

.PHONY: setup build demo test test-sanitize fuzz bench accuracy format format-check clean

setup:
	@scripts/setup

# The Release build compiles the benchmarks too, so that no change leaves them behind (CI
# builds this; `make bench` runs them).
build: setup
	@cmake -S . -B build/release $(CMAKE_FLAGS) -DCMAKE_BUILD_TYPE=Release -DRELIEFSEG_BENCH=ON >/dev/null
	@cmake --build build/release -j $(JOBS)

demo: build
	@scripts/demo build/release/reliefseg $(DATA)

test: build
	@ctest --test-dir build/release --output-on-failure -j $(JOBS)

# Debug build (assertions on, -O1 so the geometry tests stay quick, -g1: line tables for the
# sanitizers' stack traces, 20% less compile time than -g) of the tests with
# AddressSanitizer and UndefinedBehaviorSanitizer, without the slow end-to-end tests. Every
# target is built in unity translation units, as in Release (CMakeLists.txt).
test-sanitize: setup
	@cmake -S . -B build/sanitize $(CMAKE_FLAGS) -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g1" \
	  -DRELIEFSEG_SANITIZE=ON -DRELIEFSEG_SLOW_TESTS=OFF -DRELIEFSEG_PYTHON=OFF >/dev/null
	@cmake --build build/sanitize -j $(JOBS)
	@ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
	  ctest --test-dir build/sanitize --output-on-failure -j $(JOBS)

# libFuzzer targets (clang): replay the committed corpus, then fuzz each reader (meshes,
# spots, contours, labels, .npy) FUZZ_SECONDS.
fuzz: setup
	@cmake -S . -B build/fuzz $(CMAKE_FLAGS) -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	  -DCMAKE_CXX_COMPILER=clang++ -DRELIEFSEG_FUZZ=ON -DRELIEFSEG_TESTS=OFF -DRELIEFSEG_PYTHON=OFF >/dev/null
	@cmake --build build/fuzz -j $(JOBS) --target fuzz_off fuzz_obj fuzz_ply fuzz_stl \
	  fuzz_spots fuzz_curves fuzz_labels fuzz_npy
	@scripts/fuzz build/fuzz $(FUZZ_SECONDS)

# Benchmarks, then CGAL's isotropic remeshing beside ours, the Princeton benchmark's scores of
# partition (psb-dev with CGAL's shape-diameter segmentation beside them; psb-train with k
# given and chosen), then the CLI's timings.
bench:
	@scripts/setup --bench
	@cmake -S . -B build/bench $(CMAKE_FLAGS) -DCMAKE_BUILD_TYPE=Release -DRELIEFSEG_BENCH=ON -DRELIEFSEG_TESTS=OFF >/dev/null
	@cmake --build build/bench -j $(JOBS)
	@build/bench/bench/reliefseg_bench
	@build/bench/bench/reliefseg_remesh_vs_cgal $(DATA)
	@build/bench/bench/reliefseg_psb $(DATA)/psb-dev
	@build/bench/bench/reliefseg_psb $(DATA)/psb-train --skip-cgal 1
	@build/bench/bench/reliefseg_psb $(DATA)/psb-train --skip-cgal 1 --auto-k 1
	@cmake --build build/bench --target reliefseg_cli -j $(JOBS) >/dev/null
	@scripts/bench-cli build/bench/reliefseg $(DATA)

# extract by each method over the random scene family, scored against the truth
# (docs/accuracy.md), one extract at a time so that the seconds are a single run's: SEEDS and
# VERTICES as reliefseg_accuracy takes them.
SEEDS ?= 10001-10040
VERTICES ?= 14000,57000
accuracy: build
	@mkdir -p out
	@build/release/bench/reliefseg_accuracy build/release/reliefseg --seeds $(SEEDS) \
	  --vertices $(VERTICES) --jobs 1 --json out/accuracy.json

format:
	@git ls-files '*.h' '*.cpp' | xargs clang-format -i

format-check:
	@git ls-files '*.h' '*.cpp' | xargs clang-format --dry-run --Werror

clean:
	rm -rf build out
