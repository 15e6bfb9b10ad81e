#!/usr/bin/env bash
# Runs clang-tidy with the curated .clang-tidy over src/ and apps/ (apps/cli/commands/ too). With a build folder as argument
# it uses that folder's compile commands (configured with CMAKE_EXPORT_COMPILE_COMMANDS=ON and
# built, so that the generated message headers exist); without one it configures build/ that way.
set -euo pipefail
cd "$(dirname "$0")/.."
dir=${1:-}
if [ -z "$dir" ]; then
  dir=build
  cmake -S . -B "$dir" -DCMAKE_EXPORT_COMPILE_COMMANDS=ON >/dev/null
fi
[ -f "$dir/compile_commands.json" ] || { echo "tidy: $dir has no compile_commands.json" >&2; exit 2; }
ls src/*/*.cpp apps/cli/*.cpp apps/cli/commands/*.cpp | xargs -P"$(nproc 2>/dev/null || echo 2)" -n4 clang-tidy -p "$dir" --quiet
echo "tidy: clean"
