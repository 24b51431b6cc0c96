# Two entry points (see README.md):
#   make run   install what is missing, build, start the desktop app
#   make test  install what is missing, build, run the whole test suite (but the `long` soak test);
#              with SANITIZE=asan|tsan|all also the sanitizer stage(s) of scripts/ci-sanitize.sh.
#              The default is 0 (none): with the ASan stage CI would take 26-29 min of its 30 and
#              the stages have not yet been seen clean end to end (docs/hardening.md).
BUILD_DIR ?= build/release
BUILD_TYPE ?= Release
JOBS ?= $(shell nproc)
CMAKE_FLAGS ?=
SANITIZE ?= 0
FUZZ_SECONDS ?= 60

.PHONY: run test test-sanitize fuzz setup configure build bench clean

setup:
	@./scripts/setup.sh

$(BUILD_DIR)/CMakeCache.txt:
	cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=$(BUILD_TYPE) $(CMAKE_FLAGS)

configure: setup $(BUILD_DIR)/CMakeCache.txt

build: configure
	cmake --build $(BUILD_DIR) -j $(JOBS)

run: build
	@./scripts/run-app.sh $(BUILD_DIR)

test: build
	cd $(BUILD_DIR) && ctest --output-on-failure -j $(JOBS) --timeout 600 -LE long
ifneq ($(SANITIZE),0)
	@$(MAKE) --no-print-directory test-sanitize
endif

# ASan+UBSan build of the test programs (build/asan) and/or TSan build of the threaded ones (build/tsan);
# `make test-sanitize` alone runs the ASan stage, SANITIZE=tsan|all chooses.
test-sanitize: setup
	JOBS=$(JOBS) ./scripts/ci-sanitize.sh $(if $(filter 1,$(SANITIZE)),all,$(if $(filter 0,$(SANITIZE)),asan,$(SANITIZE)))

# libFuzzer run of every loader target, FUZZ_SECONDS each (clang; build/fuzz).
fuzz:
	./scripts/fuzz.sh $(FUZZ_SECONDS)

bench: build
	$(BUILD_DIR)/tactus-headless bench

clean:
	rm -rf build
