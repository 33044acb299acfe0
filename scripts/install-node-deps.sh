#!/usr/bin/env bash
# What the npm tests need (docs/viewer.md, "Tests"): Node, npm and Chromium
# from Debian when they are missing, then `npm ci` in viewer/ (three.js) and
# tools/ (gltf-validator, rhino3dm, playwright-core, pngjs), the versions
# pinned in each folder's package-lock.json. No tool downloads a browser of
# its own: playwright-core has no install script and drives Debian's
# chromium. Run as root (or with sudo) where packages are missing.
set -euo pipefail
cd "$(dirname "$0")/.."
missing=()
command -v node > /dev/null 2>&1 || missing+=(nodejs)
command -v npm > /dev/null 2>&1 || missing+=(npm)
[ -x "${CHROMIUM:-/usr/bin/chromium}" ] || missing+=(chromium)
# By command, not package: a Node from elsewhere (NodeSource's bundles npm)
# must not pull in Debian's npm beside it.
[ ${#missing[@]} -eq 0 ] || scripts/install-deps.sh "${missing[@]}"
export PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD=1
for folder in viewer tools; do
  (cd "$folder" && npm ci --no-audit --no-fund --loglevel=error)
done
echo "install-node-deps: node $(node --version), npm $(npm --version), viewer/ and tools/ installed"
