# Two entry points (see README.md):
#   make run   install what is missing, build, start the desktop app
#   make test  install what is missing, build, run the whole test suite (but the `long` soak test)
#   make test-sanitize  the sanitizer stages of scripts/ci-sanitize.sh: ASan + UBSan
#              (build/san-asan) and TSan (build/san-tsan); SANITIZE=asan|tsan runs one of them
#              (docs/hardening.md has what each stage covers and costs). .ci/run runs both targets.
BUILD_DIR ?= build/release
BUILD_TYPE ?= Release
JOBS ?= $(shell nproc)
CMAKE_FLAGS ?=
SANITIZE ?= all
# Ninja (scripts/setup.sh installs it) when a build directory is first configured: it compiles a
# test program's files while the libraries they link are still being built, and its .ninja_log
# has every step's time. An existing build directory keeps the generator it was made with.
CMAKE_GENERATOR ?= $(if $(shell command -v ninja 2>/dev/null),Ninja,Unix Makefiles)
FUZZ_SECONDS ?= 60

.PHONY: run test test-sanitize fuzz setup configure build bench clean

setup:
	@./scripts/setup.sh

$(BUILD_DIR)/CMakeCache.txt: | setup
	cmake -S . -B $(BUILD_DIR) -G "$(CMAKE_GENERATOR)" -DCMAKE_BUILD_TYPE=$(BUILD_TYPE) -DPython_EXECUTABLE=$(CURDIR)/.venv/bin/python $(CMAKE_FLAGS)

configure: setup $(BUILD_DIR)/CMakeCache.txt

build: configure
	cmake --build $(BUILD_DIR) -j $(JOBS)

run: build
	@./scripts/run-app.sh $(BUILD_DIR)

test: build
	cd $(BUILD_DIR) && ctest --output-on-failure -j $(JOBS) --timeout 600 -LE long

# The sanitizer stages (their own builds, no release suite): clang ASan+UBSan build of the test
# programs (build/san-asan) and/or TSan build of the threaded ones (build/san-tsan); SANITIZE=asan|tsan|all.
test-sanitize: setup
	JOBS=$(JOBS) ./scripts/ci-sanitize.sh $(if $(filter 0 1,$(SANITIZE)),all,$(SANITIZE))

# libFuzzer run of every loader target, FUZZ_SECONDS each (clang; build/fuzz).
fuzz:
	./scripts/fuzz.sh $(FUZZ_SECONDS)

bench: build
	$(BUILD_DIR)/tactus-headless bench

clean:
	rm -rf build
