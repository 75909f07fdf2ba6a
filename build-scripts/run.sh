#!/usr/bin/env bash
# Builds SAMBA Studio and serves it: build-scripts/run.sh [port]   (or PORT=... build-scripts/run.sh)
set -euo pipefail
cd "$(dirname "$0")/.."
port="${1:-${PORT:-8080}}"

# Install the toolchain on a fresh machine (setup.sh installs the Debian packages and npm ci).
if ! command -v emcc > /dev/null || ! command -v node > /dev/null || [ ! -d /usr/include/eigen3 ]; then
  build-scripts/setup.sh
fi

build-scripts/build-wasm.sh
echo "Ctrl+C stops the server."
exec node build-scripts/serve.mjs "$port"
