# ase-hil - the two commands of the quick start are `make demo` and `make test`.
# Every target installs what it needs (Debian packages, the .venv) and is idempotent.

SHELL := /bin/bash
VENV := .venv
PY := $(VENV)/bin/python
HIL := $(VENV)/bin/hil
BUILD := build/firmware_c
# What the demo needs (build the controller, fly the can lane, in a VM where the kernel has no
# CAN), and what only the test lanes need on top (the C gates, 32 bit, the firmware lanes).
# The demo's set without its recommends: the VM is headless (vng runs QEMU with -display none
# -vga none, on the host's root over 9p, no disk image), so qemu-system-x86's GUI (GTK, SDL,
# Mesa), qemu-utils, OVMF and the kernel's firmware and AppArmor are never used. Simulated
# against a minimal Debian 12 (apt-get -s): 129 packages, 185 MB to download, instead of 402
# and 400 MB with the recommends (and 471, 963 MB with the test toolchains, as before issue 22).
APT_PACKAGES := gcc libc6-dev make cmake python3-venv can-utils iproute2 kmod \
                qemu-system-x86 linux-image-amd64 busybox-static
APT_TEST_PACKAGES := clang clang-tidy cppcheck gcc-multilib libc6-dev-i386 \
                     gcc-arm-none-eabi libnewlib-arm-none-eabi qemu-system-arm
# The report in a real browser (tests/test_report_browser.py). Without its recommends: they
# would bring avahi-daemon (multicast DNS) and a desktop's worth of packages.
APT_TEST_NORECOMMENDS := chromium-headless-shell
STAMP := build/.stamps
NPROC := $(shell nproc 2>/dev/null || echo 2)
# One progress line per step, with the time since this make started: $(call step,WHAT)
# (no commas in WHAT).
T0 := $(shell date +%s)
step = @printf '== [%4ss] %s\n' "$$(( $$(date +%s) - $(T0) ))" "$(1)"

.PHONY: all setup setup-demo deps deps-test venv venv-demo mavproxy nastran build build-controller \
        mpl-cache plant-kernel generate check-generated check-models test test-c test-py test-vm demo clean \
        test-c-quality lint-c test-c-clang test-c-asan test-c-32 test-c-cov test-fuzz

all: build

$(STAMP):
	@mkdir -p $(STAMP)

# Debian packages: install only what is missing (apt-get update once when needed).
define apt_install
	@missing=""; for p in $(1); do dpkg -s $$p >/dev/null 2>&1 || missing="$$missing $$p"; done; \
	if [ -n "$$missing" ]; then \
	  echo "installing Debian packages:$$missing"; \
	  SUDO=""; [ "$$(id -u)" = 0 ] || SUDO=sudo; \
	  $$SUDO apt-get update -qq && DEBIAN_FRONTEND=noninteractive $$SUDO apt-get install -y -qq $(2) $$missing >/dev/null; \
	fi
endef
deps: | $(STAMP)
	$(call step,Debian packages: the demo's set (missing ones only))
	$(call apt_install,$(APT_PACKAGES),--no-install-recommends)
deps-test: deps
	$(call step,Debian packages: the test lanes' toolchains (missing ones only))
	$(call apt_install,$(APT_TEST_PACKAGES))
	$(call apt_install,$(APT_TEST_NORECOMMENDS),--no-install-recommends)

# The venv in two sets (pyproject.toml, [project.optional-dependencies]):
#   venv-demo  the runtime and virtme-ng: what `make demo` needs (no Ray, no test tools)
#   venv       the `test` set: the demo's, Ray, pytest and its plugins, hypothesis, ruff,
#              gcovr, websockets: what every test lane needs (`make test`, `make build`)
# Each stamp is named by a hash of pyproject.toml and constraints.txt, so editing either
# installs again and nothing else does; the test set holds the demo set, so after `make test`
# a `make demo` installs nothing. A stamp without its .venv (deleted) installs again.
# pip talks (tools/venv_install.sh: a line per wheel it downloads, a line whenever it has been
# silent 10 s; its full output in build/pip-*.log).
DEPS_KEY := $(shell cat pyproject.toml constraints.txt 2>/dev/null | sha256sum | cut -c1-12)
VENV_DEMO_STAMP := $(STAMP)/venv-demo-$(DEPS_KEY)
VENV_TEST_STAMP := $(STAMP)/venv-test-$(DEPS_KEY)
VENV_MISSING := $(if $(wildcard $(PY)),,venv-missing)
.PHONY: venv-missing
venv-missing:
	@rm -f $(STAMP)/venv-demo-* $(STAMP)/venv-test-*
$(VENV_DEMO_STAMP): $(VENV_MISSING) | $(STAMP)
	$(call step,Python venv: the demo set (pip install -e '.[demo]'))
	@if [ -f $(VENV_TEST_STAMP) ]; then echo "   the test set is installed: it holds the demo set"; \
	 else tools/venv_install.sh demo build/pip-demo.log; fi
	@rm -f $(STAMP)/venv-demo-*; touch $@

$(VENV_TEST_STAMP): $(VENV_MISSING) | $(STAMP)
	$(call step,Python venv: the test set (pip install -e '.[test]'))
	@tools/venv_install.sh test build/pip-test.log
	@rm -f $(STAMP)/venv-test-* $(STAMP)/venv-demo-* $(STAMP)/venv; touch $@ $(VENV_DEMO_STAMP)

venv-demo: $(VENV_DEMO_STAMP)
venv: $(VENV_TEST_STAMP)

# MAVProxy, a real ground station, for tests/test_mavproxy.py: its core only. Its wheel declares
# vtk, opencv-python, matplotlib and quantized-mesh-tile for the map and 3D modules, which a
# headless `mavproxy.py --master=udpin:...` never loads: installed without its dependencies,
# plus the three its core imports (pymavlink and numpy are the venv's already); pinned in
# constraints.txt.
MAVPROXY_PACKAGES := MAVProxy pynmeagps pyserial defusedxml
$(STAMP)/mavproxy: $(VENV_TEST_STAMP) constraints.txt
	$(PY) -m pip install -q --no-deps -c constraints.txt $(MAVPROXY_PACKAGES)
	@touch $@

mavproxy: $(STAMP)/mavproxy

# pyNastran, for `hil models export-bdf` (the Nastran SOL 145 deck) and tests/test_export_bdf.py.
# Its newest wheel (1.4.1) declares numpy < 2, which the venv's numpy 2 does not meet, though
# its BDF reader and writer run on it for the cards the export uses (export.py puts back the alias
# they read, numpy.in1d): installed without its dependencies, plus the three it imports
# (numpy, scipy and matplotlib are the venv's already); pinned in constraints.txt.
NASTRAN_PACKAGES := pyNastran cpylog docopt-ng colorama
$(STAMP)/nastran: $(VENV_TEST_STAMP) constraints.txt
	$(PY) -m pip install -q --no-deps -c constraints.txt $(NASTRAN_PACKAGES)
	@touch $@

nastran: $(STAMP)/nastran

setup: deps venv
setup-demo: deps venv-demo

# The plant's sub-step loop in C (plant_server/plant_kernel.py: used only where it matches
# numpy's loop bit for bit; without it the plant runs numpy's, slower). The firmware's warnings.
PLANT_KERNEL := build/plant_kernel/libase_plant_step.so
PLANT_KERNEL_CFLAGS := -std=c11 -O2 -g -fPIC -shared -ffp-contract=off -Wall -Wextra -Werror \
    -pedantic -Wconversion -Wdouble-promotion -Wshadow -Wvla -Wmissing-prototypes \
    -Wstrict-prototypes
$(PLANT_KERNEL): plant_server/kernel/plant_step.c
	$(call step,C build: the plant's sub-step loop ($@))
	@mkdir -p $(@D)
	@gcc $(PLANT_KERNEL_CFLAGS) -o $@ $< -lm
# A sample's MAVLink exchange in C (plant_server/plant_exchange.py), with mavgen's C codec
# of the dialect (its headers are generated code: -isystem, our warnings are for our code)
PLANT_EXCHANGE := build/plant_kernel/libase_plant_exchange.so
$(PLANT_EXCHANGE): plant_server/kernel/plant_exchange.c $(wildcard firmware_c/generated/mavlink/ase_hil/*.h)
	$(call step,C build: the plant's MAVLink exchange ($@))
	@mkdir -p $(@D)
	@gcc $(PLANT_KERNEL_CFLAGS) -isystem firmware_c/generated/mavlink -o $@ $<
plant-kernel: $(PLANT_KERNEL) $(PLANT_EXCHANGE)

# Every C target (the test lanes'), or only the controller the demo flies (ase_rac).
CMAKE_CONFIGURE := cmake -S firmware_c -B $(BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
build: setup $(PLANT_KERNEL) $(PLANT_EXCHANGE)
	$(call step,C build: every target ($(BUILD)))
	$(CMAKE_CONFIGURE)
	cmake --build $(BUILD) -j$(NPROC)

build-controller: deps $(PLANT_KERNEL) $(PLANT_EXCHANGE)
	$(call step,C build: the controller ase_rac ($(BUILD)))
	@$(CMAKE_CONFIGURE)
	@cmake --build $(BUILD) --target ase_rac -j$(NPROC) -- --no-print-directory

# The VM lane's matplotlib font cache (hil/vmlane.py: MPLCONFIGDIR=build/vm-mplconfig, the
# guest sees the host's fonts) and the rig's own modules byte-compiled, both on the host (2 s)
# instead of in the guest under TCG (they took its start-up about 2 minutes: README). Nothing
# else changes: the guest still imports, flies and writes everything itself.
mpl-cache: venv-demo
	$(call step,caches for the VM: matplotlib's font list and the rig's byte code)
	@mkdir -p build/vm-mplconfig
	@MPLCONFIGDIR=$(CURDIR)/build/vm-mplconfig $(PY) -c 'import matplotlib.font_manager'
	@$(PY) -m compileall -q -j$(NPROC) ase_wire plant_server rac hil >/dev/null

# Regenerate every codec, the design table and the docs' parameter table from their sources.
generate: venv
	$(PY) tools/generate_codecs.py
	$(PY) -m rac.design
	$(PY) tools/param_table.py

# CI: generated files must be fresh.
# - The codecs are regenerated and compared byte for byte.
# - The model database: every committed case must carry the present pipeline's source digest
#   (checked without building: a pipeline change that was not rebuilt fails in a second); then
#   the smoke set MODEL_SMOKE is rebuilt from the sources and compared with the committed
#   cases (structure exactly, numbers within plant_server/aeroelastic/model_check.py's RTOL;
#   about 1 min). `make check-models` rebuilds all 13 cases (about 8 min on 2 cores): run it
#   after a pipeline change, or `hil models build --restamp` after one that moves no number.
# - Its table, docs/model_database.md, is regenerated from it and compared byte for byte.
# - The parameter table of docs/linux_port.md section 4 is tools/param_table.py's (from
#   hil/controller_params.py, itself held to firmware_c/src/link/param_table.c by a test).
# - The massive screening (docs/screening/screening.json) is rerun and compared as the
#   database is (about 1 min).
# - The design table (an optimisation's result) is recomputed without rewriting it: theta0,
#   L0 and the signatures compared within rac/design.py's CHECK_RTOL, the gains by their cost
#   and decay on the design loops (gain_problems: the optimisation is not converged,
#   docs/controller_design.md "Known limits").
# The smoke set covers each builder: the undamaged wing, a pseudo-hole damage case with its
# intact twin whose 7-state plant comes from the ranked POD candidates (damage_case2), a store
# case on the reference POD (lco_case1) and the rigid-body case (rbf.py).
MODEL_SMOKE := baseline,damage_case2,lco_case1,lco_rbf
check-generated: venv
	$(PY) tools/generate_codecs.py
	@if ! git diff --quiet -- firmware_c/generated/can firmware_c/generated/mavlink ase_wire/generated; then \
	  echo "generated code is stale: run 'make generate' and commit"; \
	  git diff --stat -- firmware_c/generated/can firmware_c/generated/mavlink ase_wire/generated; exit 1; fi
	@echo "generated codecs are fresh"
	$(HIL) models build --check --only $(MODEL_SMOKE)
	$(PY) tools/model_table.py >/dev/null
	@if ! git diff --quiet -- docs/model_database.md; then \
	  echo "docs/model_database.md is stale: run tools/model_table.py and commit"; exit 1; fi
	@echo "docs/model_database.md is the committed database's table"
	$(HIL) screen --check docs/screening
	$(PY) -m rac.design --check
	$(PY) tools/param_table.py --check

# The whole model database rebuilt and compared (after a change of the pipeline).
check-models: venv
	$(HIL) models build --check

test-c: build
	ctest --test-dir $(BUILD) --output-on-failure

# Two workers (pytest-xdist), a test file per worker (module fixtures built once): the lockstep
# scenario runs judge plant time, never wall time, so they do not care who shares the cores.
PYTEST_WORKERS ?= 2
test-py: build deps-test mavproxy nastran
	$(VENV)/bin/ruff check ase_wire plant_server rac hil tests tools bench
	$(VENV)/bin/pytest -q -m "not vm" -n $(PYTEST_WORKERS) --dist loadfile

# The SocketCAN lane: natively where vcan exists, otherwise in a virtme-ng VM.
test-vm: build
	$(VENV)/bin/pytest -q -m vm

# --- C quality gates (DESIGN.md section 7; each gate, its command and every suppression
# with its reason are in docs/quality.md). Each lane has its own build dir. ---------------
BUILD_CLANG := build/firmware_c_clang
BUILD_ASAN := build/firmware_c_asan
BUILD_32 := build/firmware_c_32
BUILD_COV := build/firmware_c_cov
# Minimum line coverage, in %, of the algorithm core firmware_c/src/core/*.c (test-c-cov).
CORE_COVERAGE_MIN := 95
# 32 bit: ILP32 with SSE2 arithmetic. x87 excess precision (FLT_EVAL_METHOD 2) is no
# property of our targets (arm-none-eabi with an FPU evaluates in the declared type) and
# would break the bit-equal host/target vectors -ffp-contract=off is there for.
M32_FLAGS := -m32 -msse2 -mfpmath=sse
ASAN_ENV := ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1 \
            UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
# Our own C code for clang-tidy and cppcheck; their headers (include/, src/, port/) are
# checked through it. Not generated/ (regenerated, never edited), nor the tests except
# the fake core (the port's second build of main.c links it).
LINT_C_SOURCES = $(sort $(wildcard firmware_c/src/*/*.c firmware_c/port/*/*.c firmware_c/bindings/*.c \
                   firmware_c/tests/fakes/*.c))
# Narrow clang-tidy suppressions: per file, the checks switched off for that file only.
# Each is a finding in a file owned elsewhere, reported with its fix (docs/quality.md);
# delete the line when the fix lands.
CPPCHECK_FLAGS := --enable=warning,style,performance,portability --error-exitcode=1 \
                  --inline-suppr --library=posix -q -j2 \
                  --file-filter='*/firmware_c/src/*' --file-filter='*/firmware_c/port/*' \
                  --file-filter='*/firmware_c/tests/fakes/*' --file-filter='*/firmware_c/bindings/*' \
                  --suppress='*:*/firmware_c/generated/*'

# clang build: the same warning set (-Werror) must hold with clang as with gcc.
test-c-clang: deps-test
	cmake -S firmware_c -B $(BUILD_CLANG) -DCMAKE_C_COMPILER=clang \
	  -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
	cmake --build $(BUILD_CLANG) -j2
	ctest --test-dir $(BUILD_CLANG) --output-on-failure

# clang-tidy (firmware_c/.clang-tidy) and cppcheck on compile_commands.json of the clang build.
lint-c: deps-test
	cmake -S firmware_c -B $(BUILD_CLANG) -DCMAKE_C_COMPILER=clang \
	  -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
	@# sources generated at build time that compile_commands.json names (cppcheck opens them)
	cmake --build $(BUILD_CLANG) --target rac_bench_vectors >/dev/null
	@echo "clang-tidy: $(words $(LINT_C_SOURCES)) files"
	@fail=0; $(foreach f,$(LINT_C_SOURCES),clang-tidy --quiet -p $(BUILD_CLANG) \
	  $(if $(TIDY_OFF_$(f)),--checks='$(TIDY_OFF_$(f))') $(f) 2>&1 | \
	  grep -v '^[0-9]* warnings* generated\.$$'; [ $${PIPESTATUS[0]} = 0 ] || fail=1;) \
	  if [ $$fail = 0 ]; then echo "clang-tidy: clean"; else echo "clang-tidy: findings above"; fi; \
	  exit $$fail
	cppcheck --project=$(CURDIR)/$(BUILD_CLANG)/compile_commands.json $(CPPCHECK_FLAGS)
	@echo "cppcheck: clean"

# AddressSanitizer + UndefinedBehaviorSanitizer (RAC_SANITIZE), every ctest.
test-c-asan: deps-test
	cmake -S firmware_c -B $(BUILD_ASAN) -DCMAKE_C_COMPILER=gcc -DRAC_SANITIZE=ON \
	  -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
	cmake --build $(BUILD_ASAN) -j2
	$(ASAN_ENV) ctest --test-dir $(BUILD_ASAN) --output-on-failure

# 32 bit (i386 multilib): every unit test runs; the CAN tests skip (77) as natively.
test-c-32: deps-test
	cmake -S firmware_c -B $(BUILD_32) -DCMAKE_C_COMPILER=gcc -DCMAKE_C_FLAGS="$(M32_FLAGS)" \
	  -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
	cmake --build $(BUILD_32) -j2
	@readelf -h $(BUILD_32)/tests/test_crc8 | grep -q 'Class: *ELF32' || \
	  { echo "test-c-32: not a 32-bit build"; exit 1; }
	ctest --test-dir $(BUILD_32) --output-on-failure

# Line coverage of the core (gcc --coverage, gcovr): fails below CORE_COVERAGE_MIN %.
test-c-cov: setup
	cmake -S firmware_c -B $(BUILD_COV) -DCMAKE_C_COMPILER=gcc -DRAC_COVERAGE=ON \
	  -DCMAKE_BUILD_TYPE=Debug >/dev/null
	cmake --build $(BUILD_COV) -j2
	find $(BUILD_COV) -name '*.gcda' -delete
	ctest --test-dir $(BUILD_COV) --output-on-failure
	$(VENV)/bin/gcovr --root . --filter 'firmware_c/src/core/[^/]*\.c$$' \
	  --txt-metric line --fail-under-line $(CORE_COVERAGE_MIN) $(BUILD_COV)

test-c-quality: lint-c test-c-clang test-c-asan test-c-32 test-c-cov

# libFuzzer harnesses (firmware_c/fuzz, RAC_FUZZ=ON: clang, ASan+UBSan, every library
# instrumented), each run FUZZ_SECONDS on its committed seeds plus a working corpus in
# $(FUZZ_OUT); a crashing input is saved in $(FUZZ_OUT)/crashes/<name>/ and fails the lane;
# the executions each reached are printed (docs/quality.md "Fuzzing"). 60 s each (the
# issue's figure): five fuzzers, about 6 min with the build on this 2-core machine.
# The seeds must be what gen_corpus.py writes from the encoders (checked first).
# `make test-fuzz FUZZ_SECONDS=600 FUZZERS=mav_udp` for a longer look at one.
BUILD_FUZZ := build/firmware_c_fuzz
FUZZ_OUT := build/fuzz
FUZZ_SECONDS ?= 60
FUZZERS ?= frame_guard param_table control_step mav_udp fw_mav
test-fuzz: deps-test venv
	$(PY) firmware_c/fuzz/gen_corpus.py --check
	cmake -S firmware_c -B $(BUILD_FUZZ) -DCMAKE_C_COMPILER=clang -DRAC_FUZZ=ON \
	  -DBUILD_TESTING=OFF -DRAC_BENCH=OFF -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
	cmake --build $(BUILD_FUZZ) --target fuzzers -j2
	firmware_c/fuzz/run_fuzzers.sh $(BUILD_FUZZ)/fuzz $(FUZZ_OUT) $(FUZZ_SECONDS) $(FUZZERS)

test: check-generated test-c test-c-quality test-fuzz test-py test-vm firmware-test

# The demo's set only: deps (its Debian packages), venv-demo (no Ray, no test tools), the
# controller binary alone, then the flight (the VM's boot and both runs talk as they go).
demo: setup-demo build-controller mpl-cache
	$(call step,flying LCO case 1 over SocketCAN (vcan0) in lockstep: open loop then closed loop)
	$(HIL) run scenarios/lco_case1.toml --link can --mode lockstep --out runs/demo_lco_case1 \
	  --force --capture-bus

# --- benchmarks (issue 20, bench/README.md): measurements, not tests, and not part of `make
# test`. Each benchmark script writes its section bench/results/<name>.md (and <name>.json with
# the budgets it checked); bench/write_results.py assembles bench/results.md from them under a
# header (machine, date, commit) and prints, last, every budget missed. A missed budget exits 0;
# only a benchmark that cannot run fails. A new benchmark: one recipe line before the last.
BENCH_REPEATS ?= 5
.PHONY: bench
bench: build
	$(PY) bench/bench_core.py --repeats $(BENCH_REPEATS)
	$(PY) bench/bench_loop.py --repeats $(BENCH_REPEATS)
	$(PY) bench/bench_soak.py --duration 60
	$(PY) bench/bench_campaign.py
	$(PY) bench/write_results.py

# The 10-minute realtime soak (issue 20): zero missed deadlines, on an otherwise idle machine.
.PHONY: bench-soak
bench-soak: build
	$(PY) bench/bench_soak.py --duration 600
	$(PY) bench/write_results.py

clean:
	rm -rf build runs

include mk/firmware.mk
