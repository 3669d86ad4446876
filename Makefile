# babble — the two commands of the README are `make serve` and `make test`.
SHELL := /bin/bash
.PHONY: serve test setup-rust setup-web check-static test-native test-slow test-web test-wasm test-e2e bench wasm dist test-not-reproduced oracle-explauto

# The wasm-bindgen CLI must be the exact version of the wasm-bindgen crate in Cargo.lock.
WBG_VERSION = $(shell awk '/^name = "wasm-bindgen"$$/{getline; gsub(/version = |"/,""); print; exit}' Cargo.lock)
WASM = target/wasm32-unknown-unknown/release/babble_web.wasm
PORT ?= 8000

# Everything a fresh machine lacks for the native part, idempotently.
setup-rust:
	rustup target add wasm32-unknown-unknown x86_64-unknown-none
	rustup component add rustfmt clippy

# Everything a fresh machine lacks for the browser part, idempotently: each step
# is skipped when its tool is already there.
setup-web: setup-rust
	@command -v chromedriver >/dev/null && command -v chromium >/dev/null || { \
	  echo "setup-web: installing chromium and chromium-driver"; \
	  apt-get update && DEBIAN_FRONTEND=noninteractive apt-get install -y chromium chromium-driver; }
	@if [ "$$(wasm-bindgen --version 2>/dev/null | awk '{print $$2}')" != "$(WBG_VERSION)" ]; then \
	  echo "setup-web: installing wasm-bindgen-cli $(WBG_VERSION)"; \
	  cargo install wasm-bindgen-cli --version "$(WBG_VERSION)"; fi
	@command -v wasm-pack >/dev/null || { echo "setup-web: installing wasm-pack"; cargo install wasm-pack --locked; }
	@[ -d tests/e2e/node_modules/playwright-core ] || (cd tests/e2e && npm ci --no-audit --no-fund)

# The page's wasm, its JS glue (classic script, usable in the page and in the workers)
# and the glue's TypeScript declarations (pkg/babble_web.d.ts, for editors: www/jsconfig.json).
wasm: setup-rust
	cargo build -p babble-web --release --target wasm32-unknown-unknown
	wasm-bindgen --target no-modules --out-dir www/pkg $(WASM)

# Build the page and serve it on 127.0.0.1 only.
serve: setup-web wasm
	@echo "babble: serving the lab on http://127.0.0.1:$(PORT)/ (Ctrl-C to stop)"
	python3 -m http.server --bind 127.0.0.1 --directory www $(PORT)

# dist/: the page for any static host (relative paths; the declarations stay out), and
# dist/babble.html: one self-contained file (JS and the wasm inlined, base64) that also opens from file://.
dist: setup-web wasm
	rm -rf dist && mkdir -p dist
	cp -r www/index.html www/style.css www/js dist/
	mkdir -p dist/pkg && cp www/pkg/babble_web.js www/pkg/babble_web_bg.wasm dist/pkg/
	node web/bundle.mjs www dist/babble.html

check-static: setup-rust
	cargo fmt --all --check
	cargo clippy --workspace --all-targets -- -D warnings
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
	cd tests/e2e && node --test --test-concurrency=1 e2e.test.mjs

test-web: test-wasm test-e2e

test: check-static test-native test-slow test-web

bench:
	cargo bench -p babble

# babble's nearest-neighbour model beside Explauto 1.4 on the same arm (on demand, not in CI):
# installs Explauto in its own venv (target/explauto-venv, Python 3.11), prints both learning
# curves and the time per iteration, and rewrites tests/fixtures/explauto_nn.json.
oracle-explauto:
	python3 tests/oracles/explauto_oracle.py --write
