# Two commands do everything on a fresh machine: `make run` and `make test`.
SHELL := /bin/bash
VENV  := .venv
PY    := $(VENV)/bin/python
WS    := ros2_ws
STAMP := $(VENV)/.setup-done
BUILD := $(WS)/install/.build-stamp
SRCS  := $(shell find $(WS)/src -type f \( -name '*.py' -o -name '*.msg' -o -name '*.xml' -o -name '*.txt' -o -name '*.cfg' -o -name '*.yaml' -o -name '*.eng' -o -name '*.rse' -o -name '*.csv' \) 2>/dev/null)
ENVSH := source $(VENV)/bin/activate && export AMENT_PREFIX_PATH=$(CURDIR)/$(VENV) CMAKE_PREFIX_PATH=$(CURDIR)/$(VENV)
RUNSH := source $(VENV)/bin/activate && source $(WS)/install/setup.sh
CONFIG ?= $(WS)/src/rocket_bringup/config/ad_astra_ii.yaml

.PHONY: setup build run run-hosts docker-run fly mc test test-fast bench bench-mc bench-paced bench-hosts clean

setup: $(STAMP)
$(STAMP): requirements/ros.txt requirements/python.txt requirements/no-deps.txt tools/setup_venv.sh
	./tools/setup_venv.sh

build: $(BUILD)
$(BUILD): $(STAMP) $(SRCS)
	$(ENVSH) && cd $(WS) && colcon build --event-handlers console_cohesion- --cmake-args -DPython3_EXECUTABLE=$$(which python) > build.log 2>&1 || (tail -40 build.log; exit 1)
	touch $@

run: $(BUILD)
	$(RUNSH) && python -m rocket_bringup.cli run --config $(CONFIG)

# each node on its own network host (Linux network namespaces; root); FAULTS e.g. "--loss 0.05 --bandwidth 20"
run-hosts: $(BUILD)
	$(RUNSH) && python -m rocket_bringup.cli run --config $(CONFIG) --hosts $(FAULTS)

# what `make run` does, in containers (docker/run.sh: daemon, base image, project image, compose, summary)
docker-run:
	./docker/run.sh

fly: $(BUILD)
	$(RUNSH) && python -m rocket_bringup.cli fly --config $(CONFIG)

mc: $(BUILD)
	$(RUNSH) && python -m rocket_bringup.cli mc --config $(CONFIG) --flights $(or $(FLIGHTS),1000)

test: $(BUILD)
	$(RUNSH) && python -m pytest -q -n 2 --dist loadgroup

test-fast: $(BUILD)
	$(RUNSH) && python -m pytest -q -n 2 -m "not graph and not docker"

bench: $(BUILD)
	$(RUNSH) && python bench/bench_runtime.py

bench-mc: $(BUILD)
	$(RUNSH) && python bench/bench_monte_carlo.py --flights 100 1000 --rocketpy-loop 100 --rocketpy-mc 20

bench-paced: $(BUILD)
	$(RUNSH) && python bench/bench_paced.py --seconds 60

bench-hosts: $(BUILD)
	$(RUNSH) && python bench/bench_hosts.py

clean:
	rm -rf $(WS)/build $(WS)/install $(WS)/log
