# wheelsoil: the two commands of the README, and a few more.
#   make demo   install dependencies, build, run the 707-class gear landing on soil A (outputs, figures, report)
#   make test   install dependencies, build, run the test suite
.PHONY: all deps configure build program demo reproduce test test-long test-sanitize bench install clean

JOBS ?= $(shell nproc)
DEMO_DIR ?= out/demo-landing-gear

all: build

deps:
	@bash scripts/install-deps

configure: deps
	@cmake --preset release -DWHEELSOIL_WERROR=$${WHEELSOIL_WERROR:-OFF} >/dev/null

build: configure
	@cmake --build --preset release -j $(JOBS)

# Only the program (not the tests or the benchmark): what the demo needs.
program: configure
	@echo "building wheelsoil (first build takes a few minutes)..."
	@cmake --build --preset release -j $(JOBS) --target wheelsoil

# The demo directory is the demo's own: each `make demo` replaces the previous demo's outputs. The gear
# landing on the grid refined twice: its drag, sinkage and strut force are within 2 % of refine 4
# (README).
demo: program
	@./build/release/wheelsoil run scenarios/landing-gear-367-80.toml --set domain.refine=2 -o $(DEMO_DIR) --overwrite
	@echo "Report: $(DEMO_DIR)/report.html (figures in $(DEMO_DIR)/figures, ParaView: $(DEMO_DIR)/fields.pvd)"

# The source's reference landings (scenarios/thesis/) and their study (docs/reference-landing.md)
# into out/study.
reproduce: program
	@bash scripts/reference_study.sh out/study

# The suite without the long studies (label "long": minutes of runs each), which test-long runs.
test: build
	@ctest --preset release -j $(JOBS) -LE long

test-long: build
	@ctest --preset release -j $(JOBS) -L long

test-sanitize: deps
	@cmake --preset debug -DWHEELSOIL_WERROR=$${WHEELSOIL_WERROR:-OFF} >/dev/null
	@cmake --build --preset debug -j $(JOBS)
	@# The doc-number checks (DocsNumbers.*) reproduce the release program's tables and run in
	@# `make test`; under the sanitizers they would re-run whole studies many times slower and
	@# reach no code the other tests do not.
	@ctest --preset debug -j $(JOBS) -E '^DocsNumbers[.]' -LE long

# The program, its plot scripts and the Python module where Debian's python3 finds them (PREFIX,
# default /usr/local: bin/wheelsoil, share/wheelsoil/scripts, lib/python3.X/dist-packages/wheelsoil).
PREFIX ?= /usr/local
install: build
	@cmake --install build/release --prefix $(PREFIX)

bench: build
	@./build/release/wheelsoil_bench --benchmark_counters_tabular=true

clean:
	rm -rf build
