# The two commands a newcomer needs (see README.md):
#   make serve   set up, build, and serve the page on http://127.0.0.1:4173/
#   make test    set up and run every test layer
.PHONY: setup build serve dev test bench
SHELL := /bin/bash

setup:
	@bash .ci/setup

build: setup
	@bash web/build

serve: build
	@echo "serving the production build on http://127.0.0.1:4173/ (Ctrl-C stops it)"
	@npm --prefix web run --silent preview

# Vite's dev server with hot reload (rebuild the wasm with `bash web/build` after Rust changes).
dev: build
	@npm --prefix web run --silent dev

test: setup
	@bash tests/run-all

# The benchmark (not a test): native Rust vs our wasm batch API under Node vs three.js vs gl-matrix.
bench: build
	@native="$$(cargo run --quiet --release -p xform3d --example bench)" && node tests/bench/bench.mjs "$$native"
