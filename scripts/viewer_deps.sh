#!/usr/bin/env bash
# The viewer's dependencies (handy view, docs/viewer.md): Node.js and npm (Debian's nodejs and
# npm when no node is installed), then the npm packages of viewer/package-lock.json (`npm ci`,
# again only when the lock file changed). With --browser also Debian's Chromium, which the
# viewer's browser tests drive. As root, or with sudo for apt-get.
set -euo pipefail
cd "$(dirname "$0")/.."
SUDO=""
[ "$(id -u)" = 0 ] || SUDO=sudo
apt=()
command -v node >/dev/null 2>&1 || apt+=(nodejs)
command -v npm >/dev/null 2>&1 || apt+=(npm)
if [ "${1:-}" = --browser ]; then
  dpkg-query -W -f='${Status}' chromium 2>/dev/null | grep -q "install ok installed" || apt+=(chromium)
fi
if ((${#apt[@]})); then
  echo "viewer_deps: installing ${apt[*]}"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${apt[@]}"
fi
stamp=viewer/node_modules/.handy-lock
lock=$(sha256sum viewer/package-lock.json | cut -d' ' -f1)
if [ "$(cat "$stamp" 2>/dev/null)" != "$lock" ]; then
  echo "viewer_deps: npm ci --prefix viewer"
  npm ci --prefix viewer --no-audit --no-fund --loglevel=error
  echo "$lock" >"$stamp"
fi
