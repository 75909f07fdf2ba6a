#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Writes dist/: the page and its WebAssembly module as static files, for any static host. Every path
# in them is relative, so dist/ may be served from any folder. dist/files.json lists the files, which
# the service worker stores on the first visit so that the page then works offline.
set -euo pipefail
cd "$(dirname "$0")/.."

bash build-scripts/build-wasm.sh
rm -rf dist
mkdir -p dist/wasm
cp web/*.html web/*.js web/*.css web/*.svg web/*.webmanifest dist/
# The modules by concern (README.md, Layout); the typed declaration stays behind.
for folder in io panels piece solver stage; do
  mkdir -p "dist/$folder"
  cp "web/$folder"/*.js "dist/$folder/"
done
cp web/wasm/samba-core.js web/wasm/samba-core.wasm web/wasm/samba-core-threads.js web/wasm/samba-core-threads.wasm \
  web/wasm/samba-core-threads.worker.js dist/wasm/
node -e '
const { readdirSync, writeFileSync } = require("node:fs");
const files = readdirSync("dist", { recursive: true, withFileTypes: true })
  .filter((entry) => entry.isFile())
  .map((entry) => `${entry.path === "dist" ? "" : entry.path.slice("dist/".length) + "/"}${entry.name}`)
  .sort();
writeFileSync("dist/files.json", JSON.stringify(["./", ...files]) + "\n");
'
echo "dist/ holds $(find dist -type f | wc -l) files, $(du -sh dist | cut -f1)"
