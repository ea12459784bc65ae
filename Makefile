# ase-hil - the two commands of the quick start are `make demo` and `make test`.
# Every target installs what it needs (Debian packages, the .venv) and is idempotent.

SHELL := /bin/bash
VENV := .venv
PY := $(VENV)/bin/python
HIL := $(VENV)/bin/hil
BUILD := build/firmware_c
APT_PACKAGES := can-utils cmake clang iproute2 kmod qemu-system-x86 linux-image-amd64 busybox-static
STAMP := build/.stamps

.PHONY: all setup deps venv build generate check-generated test test-c test-py test-vm demo clean

all: build

$(STAMP):
	@mkdir -p $(STAMP)

# Debian packages: install only what is missing (apt-get update once when needed).
deps: | $(STAMP)
	@missing=""; for p in $(APT_PACKAGES); do dpkg -s $$p >/dev/null 2>&1 || missing="$$missing $$p"; done; \
	if [ -n "$$missing" ]; then \
	  echo "installing Debian packages:$$missing"; \
	  SUDO=""; [ "$$(id -u)" = 0 ] || SUDO=sudo; \
	  $$SUDO apt-get update -qq && DEBIAN_FRONTEND=noninteractive $$SUDO apt-get install -y -qq $$missing >/dev/null; \
	fi

$(STAMP)/venv: pyproject.toml | $(STAMP)
	@test -x $(PY) || python3 -m venv $(VENV) || { apt-get install -y -qq python3-venv && python3 -m venv $(VENV); }
	$(PY) -m pip install -q --upgrade pip
	$(PY) -m pip install -q -e '.[dev]'
	@touch $@

venv: $(STAMP)/venv

setup: deps venv

build: setup
	cmake -S firmware_c -B $(BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
	cmake --build $(BUILD) -j2

# Regenerate every codec and the design table from the contracts and the model database.
generate: venv
	$(PY) tools/generate_codecs.py
	$(PY) -m hil.design

# CI: generated files must be fresh.
check-generated: generate
	@if ! git diff --quiet -- firmware_c/generated hil/generated; then \
	  echo "generated code is stale: run 'make generate' and commit"; \
	  git diff --stat -- firmware_c/generated hil/generated; exit 1; fi
	@echo "generated code is fresh"

test-c: build
	ctest --test-dir $(BUILD) --output-on-failure

test-py: build
	$(VENV)/bin/ruff check hil plant_server tests tools
	$(VENV)/bin/pytest -q -m "not vm"

# The SocketCAN lane: natively where vcan exists, otherwise in a virtme-ng VM.
test-vm: build
	$(VENV)/bin/pytest -q -m vm

test: check-generated test-c test-py test-vm

demo: build
	@echo "== ase-hil demo: LCO case 1 over SocketCAN (vcan0), lockstep, open and closed loop =="
	$(HIL) run scenarios/lco_case1.toml --link can --mode lockstep --out runs/demo_lco_case1

clean:
	rm -rf build runs
