# The two commands: `make run` and `make test` (each installs what it needs).
# Also: `make package`, `make bench`, `make experiments`, `make format`, `make clean`,
# and `make cross ARCH=arm64|armhf` (docs/cross.md).

JOBS ?= $(shell nproc)
OUT ?= out
CTEST_JOBS ?= $(JOBS)
ARCH ?= arm64

.PHONY: all deps build build-asan cross run test test-release test-asan test-cross bench experiments diagrams format clean package

all: build

deps:
	scripts/setup-deps

build: deps
	cmake --preset release
	cmake --build --preset release -j $(JOBS)

build-asan: deps
	cmake --preset asan
	cmake --build --preset asan -j $(JOBS)

# The whole tree cross-built for ARCH (arm64 or armhf) in build/cross-ARCH,
# against the sysroot scripts/setup-cross makes.
cross: deps
	scripts/setup-cross $(ARCH)
	cmake --preset cross-$(ARCH)
	cmake --build --preset cross-$(ARCH) -j $(JOBS)

# The main job: Algorithm 1 on the simulator HAL in the lab, then the learnt
# map judged against ground truth; writes out/run/report.{json,md} and PNGs.
run: build
	build/release/firmware/app/autochroma run --world worlds/lab.textproto --out $(OUT)/run

test: test-release test-asan test-cross

test-release: build
	ctest --preset release -j $(CTEST_JOBS)

# Unit tests under AddressSanitizer + UndefinedBehaviorSanitizer, then every
# libFuzzer target for a bounded time. The layering checks read link graphs
# and symbol tables, the same in both builds: test-release runs them, and
# under ASan nm alone took 78 s.
test-asan: build-asan
	ctest --preset asan -j $(CTEST_JOBS) -L unit -LE layering
	ctest --preset asan -j $(CTEST_JOBS) -L fuzz

# The ARM subset (label `arm`, declared in tests/CMakeLists.txt) cross-built
# for arm64, only what it needs, and run under qemu-aarch64; its short sim
# run is compared with the native build's.
test-cross: build
	scripts/setup-cross arm64
	cmake --preset cross-arm64 -DAUTOCHROMA_HOST_FIRMWARE=$(CURDIR)/build/release/firmware/app/autochroma
	cmake --build --preset cross-arm64 -j $(JOBS) --target autochroma_arm_tests
	ctest --preset cross-arm64 -j $(CTEST_JOBS)

bench: build
	scripts/run-benchmarks build/release/bench

experiments: build
	build/release/firmware/app/autochroma-lab experiment table1 --trials 5 --jobs $(JOBS) --out $(OUT)/experiments
	build/release/firmware/app/autochroma-lab experiment table2 --trials 10 --jobs $(JOBS) --out $(OUT)/experiments
	build/release/firmware/app/autochroma-lab experiment freespace --trials 20 --jobs $(JOBS) --out $(OUT)/experiments
	build/release/firmware/app/autochroma-lab experiment camera-ablation --trials 3 --jobs $(JOBS) --out $(OUT)/experiments
	build/release/firmware/app/autochroma-lab experiment generalisation --trials 3 --jobs $(JOBS) --out $(OUT)/experiments
	build/release/firmware/app/autochroma-lab experiment illumination --trials 3 --jobs $(JOBS) --out $(OUT)/experiments
	build/release/firmware/app/autochroma-lab experiment freespace-drive --trials 5 --jobs $(JOBS) --out $(OUT)/experiments
	build/release/firmware/app/autochroma-lab experiment freespace-constancy --trials 10 --jobs $(JOBS) --out $(OUT)/experiments

# Regenerates the state diagrams in docs/ from the machines themselves, and
# the target graph in docs/architecture.md from `cmake --graphviz`.
diagrams: build
	AUTOCHROMA_WRITE_DIAGRAMS=1 build/release/tests/statemachine/color_learning_tests \
	  --gtest_filter='*Diagram*'
	cmake -DSOURCE_DIR=$(CURDIR) -DWORK_DIR=$(CURDIR)/build/graph -DMODE=diagram \
	  -P tests/layering/check_layers.cmake

format:
	find firmware hal tests bench statemachine groundstation proto -name '*.[ch]pp' \
	  | xargs -r clang-format -i

# The Debian packages (docs/packaging.md) into out/packages: amd64 and arm64,
# or the one ARCH names (amd64, arm64, armhf). ARM is cross-built.
PACKAGE_ARCHS = $(if $(filter command line environment,$(origin ARCH)),$(ARCH),amd64 arm64)
package: deps
	OUT=$(OUT)/packages JOBS=$(JOBS) scripts/build-packages $(PACKAGE_ARCHS)

clean:
	rm -rf build
