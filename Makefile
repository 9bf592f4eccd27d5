# quartic-report: one entry point for a fresh Debian 12 machine (run as root).
#   make reports  install missing packages, build, render every figures/*.yaml into reports/
#                 (reports/index.html shows them all, reports/paper.pdf collects them)
#   make test     install missing packages, build, run every test
#   make bench    install missing packages, build, run the benchmarks
BUILD_DIR ?= build
JOBS      ?= $(shell nproc 2>/dev/null || echo 2)
CMAKE_BUILD_TYPE ?= Release

# Debian packages the build, the tests and the reports need.
PACKAGES := build-essential cmake pkg-config \
            libboost-dev libboost-math-dev libfmt-dev libyaml-cpp-dev libcli11-dev \
            libcairo2-dev libpango1.0-dev libpng-dev fonts-dejavu-core \
            libosmesa6-dev libgif-dev libavformat-dev libavcodec-dev libavutil-dev ffmpeg \
            catch2 libbenchmark-dev poppler-utils python3-mpmath \
            chromium chromium-driver python3-selenium python3-pil tidy libxml2-utils

QR := $(BUILD_DIR)/src/cli/quartic-report
FIGURES := $(wildcard figures/*.yaml)

.PHONY: all deps build test reports bench clean

all: build

# Installs only what is missing; silent when nothing is.
deps:
	@missing=$$(for p in $(PACKAGES); do \
	    dpkg-query -W -f='$${Status}\n' $$p 2>/dev/null | grep -q '^install ok installed' || echo $$p; \
	  done); \
	if [ -n "$$missing" ]; then \
	  echo "installing:" $$missing; \
	  apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends $$missing >/dev/null; \
	fi

$(BUILD_DIR)/CMakeCache.txt: | deps
	cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=$(CMAKE_BUILD_TYPE)

build: deps $(BUILD_DIR)/CMakeCache.txt
	cmake --build $(BUILD_DIR) -j $(JOBS)

test: build
	cd $(BUILD_DIR) && ctest --output-on-failure -j $(JOBS)

reports: build
	@if [ -z "$(FIGURES)" ]; then \
	  echo "reports: figures/ holds no experiment yet; nothing to render"; \
	else \
	  $(QR) run $(FIGURES) -o reports --paper reports/paper.pdf --html reports/index.html; \
	fi

bench: build
	$(BUILD_DIR)/bench/quartic-bench
	$(BUILD_DIR)/bench/quartic-bench-run

clean:
	rm -rf $(BUILD_DIR)
