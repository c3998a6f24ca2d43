# The README's two commands: `make run` and `make test`.
BUILD ?= build
JOBS ?= $(shell nproc)

.PHONY: all bootstrap configure build run test install clean grade lab-run fuzz asan test-asan

all: build

bootstrap:
	@scripts/bootstrap.sh

configure: bootstrap
	@test -f $(BUILD)/CMakeCache.txt || cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release

build: configure
	@cmake --build $(BUILD) -j $(JOBS)

# Only what it runs (the viewer, and the CLI beside it): no test program.
run: configure
	@cmake --build $(BUILD) -j $(JOBS) --target skinlab skinlab-cli
	$(BUILD)/bin/skinlab

test: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS) --timeout 600

# make install [PREFIX=DIR]: the programs, the importer's helper, the project's cat and the
# manual pages under DIR (core/io/program_files.hpp's layout; the programs find them there).
# Only what it installs is built (no test program).
PREFIX ?= /usr/local
install: configure
	@cmake --build $(BUILD) -j $(JOBS) --target skinlab skinlab-cli skinlab-import skinlab_man_pages
	cmake --install $(BUILD) --prefix $(PREFIX)

# The lab (docs/lab.md): builds and grades lab/student, or LAB=DIR (any copy of it).
LAB ?= lab/student
grade: configure
	@cmake --build $(BUILD) -j $(JOBS) --target skinlab-cli
	@$(BUILD)/bin/skinlab-cli grade --lab $(LAB)
# The viewer on the lab's code (docs/lab.md): rebuilt as its files are saved. MODEL=PATH: on a
# model (the course's cat, Q24-25) rather than the cylinder.
lab-run: configure
	@cmake --build $(BUILD) -j $(JOBS) --target skinlab skinlab-cli
	$(BUILD)/bin/skinlab --lab $(LAB) $(MODEL)

clean:
	rm -rf $(BUILD)

# Fuzzing and sanitizers (docs/testing.md): clang, each in a build directory of its own.
FUZZ_BUILD ?= build-fuzz
FUZZ_SECONDS ?= 60
# FUZZ_PARALLEL=1: all targets at once
FUZZ_PARALLEL ?= 0
ASAN_BUILD ?= build-asan
SANITIZERS = address,undefined,float-cast-overflow
# clang's driver links with binutils' ld (Debian's default); named, or CMake records ld.lld
# wherever lld happens to be installed, a linker the build never calls (packages.installed_by_bootstrap).
CLANG_CONFIGURE = CC=clang CXX=clang++ cmake -S . -DCMAKE_BUILD_TYPE=None -DCMAKE_LINKER=/usr/bin/ld \
	"-DCMAKE_C_FLAGS=-O1 -gline-tables-only" "-DCMAKE_CXX_FLAGS=-O1 -gline-tables-only" -DSKINLAB_SANITIZE=$(SANITIZERS)
# Leaks are findings; the suppressions name Mesa's libraries only (tests/sanitizers/lsan.supp).
# Mesa's DRI driver (the viewer's GLX context under Xvfb) is preloaded so that it is never
# unloaded: LeakSanitizer names a library unloaded before exit "<unknown module>", which no
# suppression can match, and its allocations at context creation would count as leaks.
MESA_DRI_DRIVER = $(wildcard /usr/lib/$(shell gcc -dumpmachine)/dri/swrast_dri.so)
SANITIZER_ENV = ASAN_OPTIONS=detect_leaks=1:strict_string_checks=1:detect_stack_use_after_return=1 \
	LSAN_OPTIONS=suppressions=$(CURDIR)/tests/sanitizers/lsan.supp:print_suppressions=0 \
	UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 LD_PRELOAD=$(MESA_DRI_DRIVER)

# Every libFuzzer target of tests/fuzz for FUZZ_SECONDS seconds each; fails on any finding.
fuzz: bootstrap
	@test -f $(FUZZ_BUILD)/CMakeCache.txt || $(CLANG_CONFIGURE) -B $(FUZZ_BUILD) -DSKINLAB_FUZZ=ON
	@cmake --build $(FUZZ_BUILD) -j $(JOBS) --target skinlab_fuzz_targets
	FUZZ_PARALLEL=$(FUZZ_PARALLEL) tests/fuzz/run.sh $(FUZZ_BUILD) $(FUZZ_SECONDS)

# The whole project built with clang -fsanitize=address,undefined (float-cast-overflow included).
asan: bootstrap
	@test -f $(ASAN_BUILD)/CMakeCache.txt || $(CLANG_CONFIGURE) -B $(ASAN_BUILD)
	@cmake --build $(ASAN_BUILD) -j $(JOBS)

# The whole ctest suite on that build, with leak detection on.
test-asan: asan
	cd $(ASAN_BUILD) && $(SANITIZER_ENV) ctest --output-on-failure -j $(JOBS) --timeout 2400
