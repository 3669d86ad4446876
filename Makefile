# babble — the two commands of the README are `make serve` and `make test`.
SHELL := /bin/bash
.PHONY: serve test test-study test-python setup-python setup-serve setup-rust setup-web setup-slurm check-static test-native test-slow test-web test-wasm test-e2e test-slurm bench wasm dist test-not-reproduced fuzz soak oracle-explauto

# The wasm-bindgen CLI must be the exact version of the wasm-bindgen crate in Cargo.lock.
WBG_VERSION = $(shell awk '/^name = "wasm-bindgen"$$/{getline; gsub(/version = |"/,""); print; exit}' Cargo.lock)
WASM = target/wasm32-unknown-unknown/release/babble_web.wasm
PORT ?= 8000

# The build tools (wasm-bindgen-cli, wasm-pack) are built without optimisation and without
# debug information: `cargo install` then takes about 2 minutes each on 2 cores instead of
# 5–19 (docs/benchmarks.md, "What make test costs"), and wasm-bindgen still turns the page's
# wasm into its glue in about a second.
TOOL_INSTALL = CARGO_PROFILE_DEV_DEBUG=false cargo install --debug

# What serving the page needs, and nothing more: the wasm target and the wasm-bindgen CLI.
# Each step says what it does and how long it usually takes, and is skipped when done.
setup-serve:
	@if rustup target list --installed | grep -qx wasm32-unknown-unknown; then \
	  echo "setup-serve 1/2: the wasm32-unknown-unknown target is installed"; \
	else \
	  echo "setup-serve 1/2: installing the wasm32-unknown-unknown target (rustup, a ~20 MB download: usually under a minute)"; \
	  rustup target add wasm32-unknown-unknown; fi
	@if [ "$$(wasm-bindgen --version 2>/dev/null | awk '{print $$2}')" = "$(WBG_VERSION)" ]; then \
	  echo "setup-serve 2/2: wasm-bindgen-cli $(WBG_VERSION) is installed"; \
	else \
	  echo "setup-serve 2/2: installing wasm-bindgen-cli $(WBG_VERSION) (cargo install, once per machine: 166 crates, about 2 minutes on 2 cores)"; \
	  $(TOOL_INSTALL) wasm-bindgen-cli --version "$(WBG_VERSION)"; fi

# Everything a fresh machine lacks for the native part, idempotently.
setup-rust:
	rustup target add wasm32-unknown-unknown x86_64-unknown-none
	rustup component add rustfmt clippy

# Everything a fresh machine lacks for the tests in the browser, idempotently: each step
# is skipped when its tool is already there.
setup-web: setup-rust setup-serve
	@command -v chromedriver >/dev/null && command -v chromium >/dev/null || { \
	  echo "setup-web: installing chromium and chromium-driver"; \
	  apt-get update && DEBIAN_FRONTEND=noninteractive apt-get install -y chromium chromium-driver; }
	@command -v wasm-pack >/dev/null || { echo "setup-web: installing wasm-pack (cargo install, once per machine: about 2 minutes on 2 cores)"; $(TOOL_INSTALL) wasm-pack --locked; }
	@[ -d tests/e2e/node_modules/playwright-core ] || (cd tests/e2e && npm ci --no-audit --no-fund)

# Debian's Slurm (slurmctld, slurmd, the clients) and munge, for test-slurm; skipped when present.
setup-slurm:
	@for t in slurmctld slurmd sbatch munged mungekey; do PATH="$$PATH:/usr/sbin:/sbin" command -v $$t >/dev/null || missing=1; done; \
	if [ -n "$$missing" ]; then echo "setup-slurm: installing slurm-wlm and munge (apt, a 3.8 MB download: 21 s measured, the apt-get update included)"; \
	  apt-get update && DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends slurm-wlm munge; fi

# The page's wasm, its JS glue (classic script, usable in the page and in the workers)
# and the glue's TypeScript declarations (pkg/babble_web.d.ts, for editors: www/jsconfig.json);
# and the committed comparisons the page draws beside its own (www/data/, copies of docs/compare-*.json).
wasm: setup-serve
	@echo "wasm: building the page's wasm (cargo, release: about 3 minutes from a fresh clone on a busy 2-core machine, seconds after)"
	cargo build -p babble-web --release --target wasm32-unknown-unknown
	wasm-bindgen --target no-modules --out-dir www/pkg $(WASM)
	mkdir -p www/data && cp docs/compare-*.json www/data/

# Build the page and serve it on 127.0.0.1 only (only what serving needs is installed:
# setup-serve; the test targets install the rest).
serve: wasm
	@echo "babble: serving the lab on http://127.0.0.1:$(PORT)/ (Ctrl-C to stop)"
	python3 -m http.server --bind 127.0.0.1 --directory www $(PORT)

# dist/: the page for any static host (relative paths; the declarations stay out), and
# dist/babble.html: one self-contained file (JS and the wasm inlined, base64) that also opens from file://.
dist: setup-web wasm
	rm -rf dist && mkdir -p dist
	cp -r www/index.html www/style.css www/js www/data dist/
	mkdir -p dist/pkg && cp www/pkg/babble_web.js www/pkg/babble_web_bg.wasm dist/pkg/
	node web/bundle.mjs www dist/babble.html

check-static: setup-rust
	cargo fmt --all --check
	cargo clippy --workspace --all-targets -- -D warnings
	cargo clippy -p babble --all-targets --features measure -- -D warnings
	cargo clippy -p babble-web --target wasm32-unknown-unknown --all-targets -- -D warnings
	cargo build -p babble --no-default-features --target wasm32-unknown-unknown
	cargo build -p babble --no-default-features --target x86_64-unknown-none

test-native:
	cargo test --workspace

# The slow, paper-level tests (marked #[ignore]) in release mode.
# The paper claims our implementation does not reproduce live in `paper::not_reproduced`
# (figures in the README); run them with `make test-not-reproduced`.
test-slow:
	cargo test --workspace --release -- --ignored --skip not_reproduced

test-not-reproduced:
	cargo test --release -p babble-tests -- --ignored not_reproduced --nocapture

# The wasm boundary in headless Chromium, through wasm-pack and through cargo's runner.
test-wasm: setup-web
	WASM_BINDGEN_TEST_TIMEOUT=120 wasm-pack test --headless --chrome --chromedriver /usr/bin/chromedriver web
	WASM_BINDGEN_TEST_TIMEOUT=120 cargo test -p babble-web --target wasm32-unknown-unknown

# The page end to end in Debian's Chromium (playwright-core); screenshots in tests/e2e/screenshots/.
test-e2e: setup-web dist
	cd tests/e2e && node --test --test-concurrency=1 e2e.test.mjs layout.test.mjs hostile.test.mjs audio.test.mjs lecture.test.mjs playground.test.mjs tooluse.test.mjs vocaldev.test.mjs

test-web: test-wasm test-e2e

# The study's statistics (the equivalence test) and the committed evidence behind the default;
# the tool-use study's rule, and the Arm-Tool-Toy environment computed again in plain Python.
test-study:
	PYTHONDONTWRITEBYTECODE=1 python3 -m unittest docs/curiosity/test_study.py
	PYTHONDONTWRITEBYTECODE=1 python3 -m unittest docs/modules/test_study.py
	PYTHONDONTWRITEBYTECODE=1 python3 -m unittest docs/tool-use/test_study.py
	PYTHONDONTWRITEBYTECODE=1 python3 -m unittest docs/vocal-development/test_study.py
	PYTHONDONTWRITEBYTECODE=1 python3 -m unittest docs/adaptive/test_study.py
	python3 tests/oracles/tool_use_oracle.py

# `babble sweep` on a real one-node Slurm cluster on 127.0.0.1, started and stopped by
# tests/slurm/run.sh (25–40 s after the release build; as root).
test-slurm: setup-slurm
	cargo build --release -p babble-cli
	@echo "test-slurm: a one-node Slurm cluster on 127.0.0.1 runs babble sweep (25–40 s measured)"
	bash tests/slurm/run.sh

# The Python package (python/, PyO3 + maturin, its own cargo workspace): a venv with
# maturin, NumPy, pytest and mypy (PY_VENV), the package installed as a user would
# (`pip install ./python`, without build isolation: the venv's maturin), fmt and clippy of
# its crate, then its tests, which compare with the release `babble` binary.
PY_VENV ?= target/python-venv
PY = $(PY_VENV)/bin/python
setup-python:
	@[ -x $(PY) ] || { echo "setup-python: making the venv $(PY_VENV)"; python3 -m venv $(PY_VENV); }
	@$(PY) -c "import maturin, numpy, pytest, mypy" 2>/dev/null || { \
	  echo "setup-python: installing maturin, numpy, pytest, mypy (pip, about 20 s)"; \
	  $(PY) -m pip install -q -r python/requirements-test.txt; }

test-python: setup-python
	cargo fmt --manifest-path python/Cargo.toml --check
	PYO3_PYTHON=$(abspath $(PY)) cargo clippy --manifest-path python/Cargo.toml --all-targets -- -D warnings
	cargo build --release -p babble-cli
	PATH="$(abspath $(PY_VENV))/bin:$$PATH" $(PY) -m pip install -q --no-build-isolation ./python
	BABBLE_CLI="$${CARGO_TARGET_DIR:-target}/release/babble" $(PY) -m pytest -q python/tests

# Every stage in order, each one's wall time said as it ends (docs/benchmarks.md, "What make test costs").
TEST_STAGES = check-static test-native test-study test-python test-slow test-web test-slurm
test:
	@for t in $(TEST_STAGES); do s=$$(date +%s); $(MAKE) --no-print-directory $$t || exit 1; \
	  echo "make test: $$t took $$(( $$(date +%s) - s )) s"; done

bench:
	cargo bench -p babble

# The core's public API under random configurations and calls (tests/src/fuzz.rs), in
# release mode: FUZZ_CASES cases of each property or FUZZ_SECONDS, whichever comes first.
# (`make test` runs a few hundred cases of the same properties.)
FUZZ_CASES ?= 1000000
FUZZ_SECONDS ?= 1800
fuzz:
	PROPTEST_CASES=$(FUZZ_CASES) BABBLE_FUZZ_SECONDS=$(FUZZ_SECONDS) \
	  cargo test --release -p babble-tests fuzz -- --nocapture

# Each strategy on each environment for SOAK_ITERATIONS iterations, every output checked,
# the counters and the peak memory reported (tests/examples/soak.rs; `make test` runs 10^5).
SOAK_ITERATIONS ?= 10000000
soak:
	cargo run --release -p babble-tests --example soak -- $(SOAK_ITERATIONS)

# babble's nearest-neighbour model beside Explauto 1.4 on the same arm (on demand, not in CI):
# installs Explauto in its own venv (target/explauto-venv, Python 3.11), prints both learning
# curves and the time per iteration, and rewrites tests/fixtures/explauto_nn.json.
oracle-explauto:
	python3 tests/oracles/explauto_oracle.py --write
