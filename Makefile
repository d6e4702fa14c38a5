# flexfly: two commands for a user (README), a few more for developers.
BUILD ?= build
JOBS ?= $(shell nproc)
CMAKE_FLAGS ?=
# ccache keys relative to the checkout, so that a fresh clone in another folder reuses the cache.
export CCACHE_BASEDIR := $(CURDIR)
export CCACHE_NOHASHDIR := 1

.PHONY: run test deps build sanitize bench verify clean

deps:
	@bash scripts/install-deps.sh

$(BUILD)/build.ninja:
	cmake -S . -B $(BUILD) -G Ninja -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS)

build: deps $(BUILD)/build.ninja
	cmake --build $(BUILD) -j $(JOBS)

# Build, then run the default case (the revolving hawkmoth wing) into out/default.
run: build
	$(BUILD)/flexfly run --output out/default

# Build with warnings as errors, run every unit and quick verification test, then the unit
# tests again under AddressSanitizer + UndefinedBehaviorSanitizer.
test: deps
	cmake -S . -B $(BUILD) -G Ninja -DCMAKE_BUILD_TYPE=Release -DFLEXFLY_WERROR=ON $(CMAKE_FLAGS)
	cmake --build $(BUILD) -j $(JOBS)
	cd $(BUILD) && ctest -L 'unit|verify' -LE slow --output-on-failure -j $(JOBS)
	$(MAKE) sanitize

# Line tables only (-g1): enough for the sanitizers' stack traces, and it keeps the tree at a
# fraction of the 4 GB that full debug information of the Eigen templates takes.
sanitize: deps
	cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG=-g1 -DFLEXFLY_SANITIZE=ON -DFLEXFLY_WERROR=ON
	cmake --build build-asan -j $(JOBS)
	cd build-asan && ctest -L unit -LE slow --output-on-failure -j $(JOBS)

verify: build
	$(BUILD)/flexfly verify

bench: deps
	cmake -S . -B build-bench -G Ninja -DCMAKE_BUILD_TYPE=Release -DFLEXFLY_NATIVE=ON -DFLEXFLY_BENCHMARKS=ON
	cmake --build build-bench -j $(JOBS)

clean:
	rm -rf $(BUILD) build-asan build-bench
