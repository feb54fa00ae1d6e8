#!/usr/bin/env bash
# Install what the tests add (scripts/install-deps.sh test: only what is missing), build (if needed) and run the
# test suite: README's second command.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh test
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc)"
cd build && ctest --output-on-failure -j1
