# babble — the two commands of the README are `make serve` and `make test`.
SHELL := /bin/bash
.PHONY: serve test setup-rust check-static test-native test-slow test-not-reproduced bench dist

# Everything a fresh machine lacks for the native part, idempotently.
setup-rust:
	rustup target add wasm32-unknown-unknown x86_64-unknown-none
	rustup component add rustfmt clippy

# Build everything and serve the page (until the page exists: build the workspace).
serve: setup-rust
	cargo build --release --workspace
	@echo "babble: the workspace is built (target/release/babble); the web page comes with the browser lab."

check-static: setup-rust
	cargo fmt --all --check
	cargo clippy --workspace --all-targets -- -D warnings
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

test: check-static test-native test-slow

bench:
	cargo bench -p babble
