#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Installs every system package SAMBA Studio needs on Debian 12 (run as root), then the npm packages
# of the browser tests. Safe to run again; quick when everything is there (nothing is downloaded).
set -euo pipefail
cd "$(dirname "$0")/.."

# Each entry: a Debian package, and optionally after ":" a command that stands for it when the same
# tool came from elsewhere (for example Node.js and npm from NodeSource instead of Debian).
required=(
  cmake:cmake ninja-build:ninja g++:g++ make:make git:git
  clang:clang++ libclang-rt-14-dev
  libeigen3-dev doctest-dev nlohmann-json3-dev
  emscripten:emcc nodejs:node npm:npm chromium:chromium firefox-esr:firefox-esr
  webkit2gtk-driver:WebKitWebDriver xvfb:xvfb-run
)

missing=()
for entry in "${required[@]}"; do
  package=${entry%%:*}
  command=${entry#*:}
  [ "$command" = "$entry" ] && command=""
  if dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
    continue
  fi
  if [ -n "$command" ] && command -v "$command" >/dev/null 2>&1; then
    continue
  fi
  missing+=("$package")
done

if [ ${#missing[@]} -gt 0 ]; then
  if [ "$(id -u)" -ne 0 ]; then
    echo "setup.sh: missing packages (${missing[*]}); run this script as root to install them" >&2
    exit 1
  fi
  echo "setup.sh: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update
  apt-get install -y "${missing[@]}"
fi

# npm ci when the lockfile is newer than the last install (npm writes node_modules/.package-lock.json),
# tried three times: a connection reset mid-download fails the whole install, and npm's own fetch
# retries do not cover a body cut short.
if [ -f package.json ] && [ -f package-lock.json ]; then
  if [ ! -d node_modules ] || [ ! -f node_modules/.package-lock.json ] ||
     [ package-lock.json -nt node_modules/.package-lock.json ]; then
    for try in 1 2 3; do
      npm ci --no-audit --no-fund && break
      if [ "$try" = 3 ]; then
        echo "setup.sh: npm ci failed three times" >&2
        exit 1
      fi
      echo "setup.sh: npm ci failed; trying again in 10 s" >&2
      sleep 10
    done
  fi
fi
