#!/bin/sh
# Seeds the fuzz corpora with the conformance programs and error cases.
set -e
cd "$(dirname "$0")"
mkdir -p corpus/compile corpus/run corpus/tiers
cp ../tests/conformance/*.c ../tests/errors/*.c corpus/compile/
cp ../tests/conformance/*.c corpus/run/
cp ../tests/conformance/*.c corpus/tiers/
