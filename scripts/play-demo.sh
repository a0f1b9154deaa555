#!/usr/bin/env bash
# Plays the demo channel (channels/001-boxes) headless and writes its frames to out/001-boxes/.
# Installs what is missing first (scripts/setup.sh). Extra arguments go to `ultraport play`.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/setup.sh
cargo run --release --locked -- play channels/001-boxes --frames 3 --out out/001-boxes "$@"
echo "frames written to out/001-boxes/"
