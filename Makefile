# The two commands a newcomer needs (see README.md):
#   make serve   set up, build, and serve the page on http://127.0.0.1:4173/
#   make test    set up and run every test layer
.PHONY: setup setup-tests build serve dev test bench
SHELL := /bin/bash

# What the page needs (no root); setup-tests adds the test tools (Chromium from apt: root).
setup:
	@bash .ci/setup

setup-tests:
	@bash .ci/setup --tests

# web/build runs the set-up itself, beside the cargo builds (which need only cargo).
build:
	@bash web/build

serve: build
	@echo "serving the production build on http://127.0.0.1:4173/ (Ctrl-C stops it)"
	@npm --prefix web run --silent preview

# Vite's dev server with hot reload (rebuild the wasm with `bash web/build` after Rust changes).
dev: build
	@npm --prefix web run --silent dev

test: setup-tests
	@bash tests/run-all

# The benchmark (not a test): criterion on the native Rust, then our wasm builds (scalar and SIMD)
# against three.js, gl-matrix and a tuned plain JS loop at 10³…10⁷ samples (tests/bench/bench.mjs),
# then the page's speed in Chromium (tests/bench/page.spec.js: bytes and time to the first result,
# keystroke until painted).
bench: setup-tests
	@bash web/build --simd
	@cargo bench --quiet -p xform3d --bench batch
	@node tests/bench/bench.mjs
	@cd tests && npx playwright test --config bench.config.js
