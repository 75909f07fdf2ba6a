#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Builds SAMBA Studio and serves it: build-scripts/run.sh [port]   (or PORT=... build-scripts/run.sh)
set -euo pipefail
cd "$(dirname "$0")/.."
port="${1:-${PORT:-8080}}"

# Installs whatever is missing (the Debian packages, npm ci); quick when nothing is.
build-scripts/setup.sh

build-scripts/build-wasm.sh
echo "Ctrl+C stops the server."
exec node build-scripts/serve.mjs "$port"
