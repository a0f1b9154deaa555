#!/usr/bin/env bash
# Runs the whole test suite (every crate's tests and the whole-system tests in tests/), rendering
# through wgpu on whatever adapter is present: Mesa's software Vulkan driver when there is no GPU.
# Installs what is missing first (scripts/setup.sh). Extra arguments go to `cargo test`.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/setup.sh
cargo test --workspace --locked "$@"
