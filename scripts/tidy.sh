#!/usr/bin/env bash
# Runs clang-tidy with the curated .clang-tidy over src/ and apps/ (needs clang-tidy and a build
# folder configured with compile commands; this script configures build/ that way).
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build -DCMAKE_EXPORT_COMPILE_COMMANDS=ON >/dev/null
ls src/*/*.cpp apps/cli/*.cpp | xargs -P"$(nproc 2>/dev/null || echo 2)" -n4 clang-tidy -p build --quiet
echo "tidy: clean"
