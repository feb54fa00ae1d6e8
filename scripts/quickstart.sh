#!/usr/bin/env bash
# Install, build, and run the default scene: README's first command.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh default # build and run only; scripts/test.sh adds the tests' readers
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc)"
# the library, its headers, the colony command and the Python module into ~/.local (on PATH and in Python's
# user site: `import colony` works from here on; docs/library.md, "As a library")
cmake --install build --prefix "$HOME/.local" >/dev/null
mkdir -p out
./build/colony run scenes/default.ini -o out/default.h5 --force
./build/colony render out/default.h5 --color size -o out/default_size.png --force
./build/colony movie out/default.h5 --color size -o out/default_size.mp4 --force
echo "installed colony, its C library and the Python module colony into $HOME/.local"
case ":$PATH:" in *":$HOME/.local/bin:"*) ;; *) echo "colony is $HOME/.local/bin/colony (or build/colony here): put it on your PATH with: export PATH=\"\$HOME/.local/bin:\$PATH\"" ;; esac
echo "wrote out/default.h5 (schema: docs/file-format.md; h5py or h5dump; out/default.xmf opens it in ParaView), out/default_size.png and out/default_size.mp4"
