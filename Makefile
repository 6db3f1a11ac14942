# The README's two commands: `make run` and `make test`. Both install what is missing first.
PRESET ?= release
BUILD_DIR = build/$(PRESET)
JOBS ?= $(shell nproc)

.PHONY: run test deps build test-asan test-clang bench format format-check clean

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

bench: build
	@for b in $(BUILD_DIR)/bin/bench-*; do echo "== $$b"; $$b; done

format:
	@git ls-files '*.h' '*.cpp' | xargs clang-format -i

format-check:
	@git ls-files '*.h' '*.cpp' | xargs clang-format --dry-run --Werror

clean:
	@rm -rf build
