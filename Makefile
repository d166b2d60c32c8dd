# tapsim: the user's entry point.
#   make test      install missing Debian packages, build, run the test suite
#   make figures   the figure pipeline (not built yet: see below)
#   make bench     engine benchmark (events per second, seconds per tap)
# Everything is built by CMake into $(BUILD); nothing is written elsewhere.

BUILD ?= build
JOBS  ?= 2
DEBIAN_PACKAGES := cmake g++ make libeigen3-dev libcgal-dev libgsl-dev \
                   nlohmann-json3-dev libsqlite3-dev doctest-dev gnuplot-nox \
                   libmpfr-dev sqlite3

.PHONY: all deps build test bench figures clean

all: build

# Check first, install only what is missing (apt-get as root, else sudo).
deps:
	@missing=$$(for p in $(DEBIAN_PACKAGES); do \
	    dpkg-query -W -f='$${Status}\n' $$p 2>/dev/null | grep -q 'install ok installed' || echo $$p; \
	  done); \
	if [ -n "$$missing" ]; then \
	  echo "deps: installing $$missing"; \
	  if [ "$$(id -u)" -eq 0 ]; then SUDO=; else SUDO=sudo; fi; \
	  $$SUDO apt-get update -qq && \
	  DEBIAN_FRONTEND=noninteractive $$SUDO apt-get install -y -qq $$missing >/dev/null || \
	  { echo "deps: could not install $$missing; install them and rerun" >&2; exit 1; }; \
	fi

build: deps
	@cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release >/dev/null
	@cmake --build $(BUILD) -j $(JOBS)

test: build
	@ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS)

bench: build
	@$(BUILD)/tests/engine_bench

figures: build
	@echo "make figures: the figure pipeline (issue 5) is not built yet." >&2
	@echo "  What exists: the engine (settle, tap, runinfo); see README 'A first run'." >&2
	@exit 1

clean:
	rm -rf $(BUILD)
