# The README's two commands: `make run` and `make test`. Both install what is missing first.
PRESET ?= release
BUILD_DIR = build/$(PRESET)
JOBS ?= $(shell nproc)

.PHONY: run test deps build test-asan test-clang bench bench-micro format format-check clean

deps:
	@scripts/install-deps

build: deps
	@cmake --preset $(PRESET) >/dev/null
	@cmake --build --preset $(PRESET) -j $(JOBS)

test: build
	@ctest --preset $(PRESET) -j $(JOBS)

test-asan:
	@$(MAKE) --no-print-directory test PRESET=asan

test-clang:
	@$(MAKE) --no-print-directory test PRESET=clang

run: build
	@$(BUILD_DIR)/bin/tumble

# Side by side against Box2D 2.4.1 and Chipmunk 7 (spec/bench.md): every scene but the spinner, 3 runs of each
# scene's first 120 steps (minutes on a 2-core machine). `make bench SCENE=large_pyramid` runs one scene,
# SCENE=all adds the spinner, STEPS=0 runs each scene's full count, BENCH_ARGS="--scaling --out prefix" more.
SCENE ?=
RUNS ?= 3
STEPS ?= 120
bench: build
	@$(BUILD_DIR)/bin/bench-compare $(if $(SCENE),--scene $(SCENE)) --runs $(RUNS) $(if $(filter-out 0,$(STEPS)),--steps $(STEPS)) $(BENCH_ARGS)

# The Google Benchmark micro-benchmarks (bench/micro/).
bench-micro: build
	@for b in $(BUILD_DIR)/bin/bench-*; do case "$$b" in */bench-compare|*/bench-plot) continue;; esac; echo "== $$b"; $$b; done

format:
	@git ls-files '*.h' '*.cpp' | xargs clang-format -i

format-check:
	@git ls-files '*.h' '*.cpp' | xargs clang-format --dry-run --Werror

clean:
	@rm -rf build
