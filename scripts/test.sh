#!/bin/sh
# README command 2: install what is missing, build, run every test.
set -eu
here=$(cd "$(dirname "$0")/.." && pwd)
"$here/scripts/install-deps.sh"
"$here/scripts/build.sh"
cd "$here/build"
ctest -j"$(nproc)" --output-on-failure --timeout 900
