#!/usr/bin/env bash
# Installs what is needed, builds into build/, runs every test under ctest.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${JOINTD_BUILD_DIR:-$root/build}
"$root/scripts/build.sh" "$@"
# Test tooling (not dependencies of jointd): matplotlib for jointctl plot, Node.js and the MCAP
# reader @mcap/core (npm, into build/test-tools) that checks jointctl record's MCAP files.
need=()
dpkg-query -W -f='${Status}' python3-matplotlib 2>/dev/null | grep -q "install ok installed" || need+=(python3-matplotlib)
command -v node >/dev/null || need+=(nodejs)
command -v npm >/dev/null || need+=(npm)
if [ ${#need[@]} -gt 0 ]; then
  SUDO=""
  [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${need[@]}" >/dev/null
fi
[ -d "$build/test-tools/node_modules/@mcap/core" ] ||
  npm install --silent --no-audit --no-fund --prefix "$build/test-tools" @mcap/core >/dev/null
cd "$build"
ctest --output-on-failure -j "$(nproc)" --timeout 900
