#!/usr/bin/env bash
# Installs every Debian 12 package that tau4d's build, tests and main job need, and the report's
# web part (npm ci). Safe to run again; quiet when everything is already there.
set -euo pipefail
cd "$(dirname "$0")/.."

# The list, with why each package is there: scripts/debian-packages.txt.
mapfile -t packages < <(grep -v -e '^#' -e '^[[:space:]]*$' scripts/debian-packages.txt)
# Node.js and npm for the report's web part: Debian's, unless the machine already has them
# (a Node.js from another source ships its own npm and conflicts with Debian's npm package).
command -v node >/dev/null 2>&1 || packages+=(nodejs)
command -v npm >/dev/null 2>&1 || packages+=(npm)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -gt 0 ]; then
  echo "install-deps: installing ${missing[*]}" >&2
  sudo_cmd=()
  if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
  export DEBIAN_FRONTEND=noninteractive
  "${sudo_cmd[@]}" apt-get update -qq
  "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

# The web part: npm ci when node_modules is missing or older than the lock file.
web=report/web
if [ ! -f "$web/node_modules/.package-lock.json" ] || [ "$web/package-lock.json" -nt "$web/node_modules/.package-lock.json" ]; then
  echo "install-deps: npm ci in $web" >&2
  (cd "$web" && npm ci --no-audit --no-fund --loglevel=error >/dev/null)
fi
