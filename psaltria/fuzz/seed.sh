#!/bin/sh
# Seeds both fuzz corpora with the conformance programs and error cases.
set -e
cd "$(dirname "$0")"
mkdir -p corpus/compile corpus/run
cp ../tests/conformance/*.c ../tests/errors/*.c corpus/compile/
cp ../tests/conformance/*.c corpus/run/
