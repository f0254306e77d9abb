# The two commands of the README: `make run` (the main job on an example) and `make test`.
# Each does its own set-up: missing Debian packages are installed, then the project is built.
BUILD ?= build
JOBS  ?= 2
EXAMPLE ?= examples/blocks_holes.btg
TASK ?= hard
BTGC := $(BUILD)/btgc

.PHONY: setup configure build run test clean

setup:
	@bash scripts/setup.sh

configure: setup
	@cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release >/dev/null

build: configure
	@cmake --build $(BUILD) -j$(JOBS)

# The main job: ground the example (its action models are holes) in the Simbody world, then
# execute one task of the grounded system in simulation.
GROUND_DIR = $(BUILD)/ground/$(basename $(notdir $(EXAMPLE)))
run: build
	$(BTGC) ground $(EXAMPLE) -o $(GROUND_DIR)
	$(BTGC) run --system $(GROUND_DIR)/system.json --task $(TASK)

test: build
	ctest --test-dir $(BUILD) --output-on-failure -j$(JOBS)

clean:
	rm -rf $(BUILD)
