# The two commands of the README: `make run` (the main job on an example) and `make test`.
# Each does its own set-up: missing Debian packages are installed, then the project is built.
BUILD ?= build
JOBS  ?= 2
EXAMPLE ?= examples/blocks.btg
BTGC := $(BUILD)/btgc

.PHONY: setup configure build run test clean

setup:
	@bash scripts/setup.sh

configure: setup
	@cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release >/dev/null

build: configure
	@cmake --build $(BUILD) -j$(JOBS)

# The grounding command (`btgc ground`) is being built (issue 6); until it lands, the main job
# checks the example, plans a behavior tree for every task and executes each symbolically.
run: build
	$(BTGC) check $(EXAMPLE)
	$(BTGC) plan $(EXAMPLE) --all --simulate --format text

test: build
	ctest --test-dir $(BUILD) --output-on-failure -j$(JOBS)

clean:
	rm -rf $(BUILD)
