# SPDX-License-Identifier: BSD-3-Clause
# quartic-report: one entry point for a fresh Debian 12 machine (run as root).
#   make reports  install missing packages, build the command and its modules (no test,
#                 no benchmark), render every figures/*.yaml into reports/
#                 (reports/index.html shows them all, reports/paper.pdf collects them)
#   make test     install missing packages, build everything, run every test
#   make core-only  the core alone in build-core-only (Boost and Catch2, every other option
#                 off): its tests, and no Cairo, Pango, OSMesa or libav* linked
#   make bench    install missing packages, build, run the benchmarks
#   make sanitize the same with ASan + UBSan in build-asan, then every test there
#   make fuzz     build the libFuzzer targets with clang in build-fuzz, fuzz FUZZ_SECONDS in all
#   make install  build, then install into PREFIX (default /usr/local; DESTDIR honoured)
#   make package  build, then the Debian packages $(BUILD_DIR)/PACKAGE_VERSION_ARCH.deb (libquartic0,
#                 libquartic-dev, python3-quartic, quartic-report), reproducibly
#   make format-check  clang-format --dry-run -Werror over every C++ file in git
#   make tidy     clang-tidy (.clang-tidy) over every source of src/, warnings as errors
BUILD_DIR ?= build
JOBS      ?= $(shell nproc 2>/dev/null || echo 2)
CMAKE_BUILD_TYPE ?= Release

# Debian packages the build, the tests, the reports and `make package` need.
PACKAGES := build-essential cmake pkg-config \
            libboost-dev libboost-math-dev libfmt-dev libyaml-cpp-dev libcli11-dev \
            libcairo2-dev libpango1.0-dev libpng-dev libdeflate-dev fonts-dejavu-core \
            libosmesa6-dev libgif-dev libavformat-dev libavcodec-dev libavutil-dev ffmpeg \
            catch2 libbenchmark-dev poppler-utils python3-mpmath \
            chromium chromium-driver python3-selenium python3-pil tidy libxml2-utils \
            python3-dev pybind11-dev python3-numpy python3-pytest python3-matplotlib \
            python3-setuptools python3-wheel python3-build python3-pip mypy \
            file man-db strace nlohmann-json3-dev zlib1g-dev lintian zsh
# And those of `make bench` only: SciPy, what the Python module is measured against.
BENCH_PACKAGES := python3-scipy
# And those of `make fuzz` only (GCC's sanitizers, for `make sanitize`, come with g++).
FUZZ_PACKAGES := clang-14 libclang-rt-14-dev

QR := $(BUILD_DIR)/src/cli/quartic-report
FIGURES := $(wildcard figures/*.yaml)

PREFIX ?= /usr/local

.PHONY: all deps deps-fuzz deps-lint build test reports bench sanitize fuzz install package \
        format-check tidy core-only clean

all: build

# Installs only what is missing of the packages $(1); silent when nothing is.
define install_missing
	@missing=$$(for p in $(1); do \
	    dpkg-query -W -f='$${Status}\n' $$p 2>/dev/null | grep -q '^install ok installed' || echo $$p; \
	  done); \
	if [ -n "$$missing" ]; then \
	  echo "installing:" $$missing; \
	  apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends $$missing >/dev/null; \
	fi
endef

deps:
	$(call install_missing,$(PACKAGES))

deps-fuzz: deps
	$(call install_missing,$(FUZZ_PACKAGES))

$(BUILD_DIR)/CMakeCache.txt: | deps
	cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=$(CMAKE_BUILD_TYPE)

build: deps $(BUILD_DIR)/CMakeCache.txt
	cmake --build $(BUILD_DIR) -j $(JOBS)

test: build
	cd $(BUILD_DIR) && ctest --output-on-failure -j $(JOBS)

# Only what it runs: the command, which builds its 3D and MP4 modules.
reports: deps $(BUILD_DIR)/CMakeCache.txt
	cmake --build $(BUILD_DIR) -j $(JOBS) --target quartic-report
	@if [ -z "$(FIGURES)" ]; then \
	  echo "reports: figures/ holds no experiment yet; nothing to render"; \
	else \
	  $(QR) run $(FIGURES) -o reports --paper reports/paper.pdf --html reports/index.html; \
	fi

install: build
	cmake --install $(BUILD_DIR) --prefix $(PREFIX)

# CPack's DEB generator, four packages (cmake/package.cmake); dpkg-shlibdeps (dpkg-dev)
# computes Depends, `file` finds the ELF files. SOURCE_DATE_EPOCH, the time of the last
# commit, stamps every file and archive member, so that two runs give the same bytes; umask
# 022, as CPack gives the archive's control members the umask's modes.
SOURCE_DATE_EPOCH ?= $(shell git log -1 --format=%ct 2>/dev/null)
package: build
	cd $(BUILD_DIR) && umask 022 && SOURCE_DATE_EPOCH=$(SOURCE_DATE_EPOCH) cpack

bench: build
	$(call install_missing,$(BENCH_PACKAGES))
	$(BUILD_DIR)/bench/quartic-bench
	$(BUILD_DIR)/bench/quartic-bench-run
	PYTHONPATH=$(BUILD_DIR)/python /usr/bin/python3 bench/bench_python.py

# The style checks CI runs (.ci/run): the formatter over every C++ file git knows, and
# clang-tidy over src/ from a compile database of its own (no precompiled header, which
# clang cannot read from g++).
LINT_PACKAGES := clang-format clang-tidy git
TIDY_DIR ?= build-tidy

deps-lint:
	$(call install_missing,$(LINT_PACKAGES))

format-check: deps-lint
	git ls-files -z '*.cpp' '*.hpp' '*.h' | xargs -0 clang-format --dry-run -Werror

tidy: deps deps-lint
	cmake -S . -B $(TIDY_DIR) -DCMAKE_BUILD_TYPE=Release -DCMAKE_EXPORT_COMPILE_COMMANDS=ON \
	      -DCMAKE_DISABLE_PRECOMPILE_HEADERS=ON -DQUARTIC_BUILD_TESTS=OFF \
	      -DQUARTIC_BUILD_BENCHMARKS=OFF >/dev/null
	run-clang-tidy -quiet -p $(TIDY_DIR) -j $(JOBS) $$(git ls-files 'src/*.cpp')

# ASan + UBSan (docs/design.md §4): its own build directory, benchmarks left out.
# intercept_tls_get_addr=0: the runtimes of GCC 12 and clang 14 take a dynamic TLS block
# that happens to start 16 bytes into a page for glibc's old TLS header, and LeakSanitizer's
# tracer then reads through it and dies at exit (SIGSEGV, "Tracer caught signal 11").
ASAN_DIR ?= build-asan
SANITIZER_ENV := ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:intercept_tls_get_addr=0 \
                 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
                 LSAN_OPTIONS=suppressions=$(CURDIR)/tests/sanitize/lsan.supp:print_suppressions=0

sanitize: deps
	cmake -S . -B $(ASAN_DIR) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DQUARTIC_SANITIZE=ON \
	      -DQUARTIC_BUILD_BENCHMARKS=OFF
	cmake --build $(ASAN_DIR) -j $(JOBS)
	cd $(ASAN_DIR) && $(SANITIZER_ENV) ctest --output-on-failure -j $(JOBS)

# libFuzzer (tests/fuzz), two targets: experiment loading (fuzz_experiment.cpp) and
# recipe's readers of PNG and JSON (fuzz_recipe.cpp). Each fuzzes half of FUZZ_SECONDS
# (two minutes in all by default). The seeds of each are its committed corpus,
# tests/fuzz/corpus/TARGET/ (small valid and invalid inputs; make_recipe_corpus.py wrote
# recipe's), and for experiment the repository's experiments too; what the fuzzer adds and
# any crash stay in $(FUZZ_DIR)/fuzz/TARGET/. To keep new finds, merge them into the
# committed corpus: $(FUZZ_DIR)/tests/fuzz/quartic-fuzz-TARGET -merge=1
# tests/fuzz/corpus/TARGET $(FUZZ_DIR)/fuzz/TARGET/corpus.
# The slowest valid refusal found takes 8 s of CPU under the fuzzer's instrumentation (an
# attitude body whose precession rate needs 2^20 samples, tests/report/bad), hence
# -timeout=60 for experiment; recipe reads any input in linear time.
FUZZ_DIR ?= build-fuzz
FUZZ_SECONDS ?= 120
FUZZ_SEEDS := $(wildcard figures/*.yaml tests/report/bad/* tests/report/good/*.yaml templates/starter-*.yaml)
FUZZ_FLAGS_experiment := -timeout=60 -max_len=16384 -dict=tests/fuzz/experiment.dict
FUZZ_FLAGS_recipe := -timeout=10 -max_len=65536 -dict=tests/fuzz/recipe.dict

fuzz: deps-fuzz
	cmake -S . -B $(FUZZ_DIR) -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	      -DQUARTIC_FUZZ=ON -DQUARTIC_BUILD_TESTS=OFF -DQUARTIC_BUILD_BENCHMARKS=OFF
	cmake --build $(FUZZ_DIR) --target quartic-fuzz-experiment quartic-fuzz-recipe -j $(JOBS)
	rm -rf $(FUZZ_DIR)/fuzz/seeds && mkdir -p $(FUZZ_DIR)/fuzz/seeds
	@for f in $(FUZZ_SEEDS); do cp $$f $(FUZZ_DIR)/fuzz/seeds/$$(echo $$f | tr / _); done
	$(call fuzz_target,experiment,$(FUZZ_DIR)/fuzz/seeds)
	$(call fuzz_target,recipe,)

# $(1) for FUZZ_SECONDS / 2 from its corpus, tests/fuzz/corpus/$(1) and the dirs $(2).
define fuzz_target
	mkdir -p $(FUZZ_DIR)/fuzz/$(1)/corpus $(FUZZ_DIR)/fuzz/$(1)/crashes
	$(SANITIZER_ENV) $(FUZZ_DIR)/tests/fuzz/quartic-fuzz-$(1) -max_total_time=$$(( $(FUZZ_SECONDS) / 2 )) \
	      $(FUZZ_FLAGS_$(1)) -rss_limit_mb=2048 -print_final_stats=1 \
	      -artifact_prefix=$(FUZZ_DIR)/fuzz/$(1)/crashes/ $(FUZZ_DIR)/fuzz/$(1)/corpus \
	      tests/fuzz/corpus/$(1) $(2)
endef

# The core-only build (CMakePresets.json's core-only) from scratch in its own directory, on
# this machine as if it had Boost and Catch2 alone (tests/core/test_core_only_build.sh).
CORE_ONLY_DIR ?= build-core-only

core-only: deps
	tests/core/test_core_only_build.sh $(CURDIR) $(CORE_ONLY_DIR) $(JOBS)

clean:
	rm -rf $(BUILD_DIR)
