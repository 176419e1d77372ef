#!/usr/bin/env bash
# Rebuilds dist/viewer.js, the committed bundle the gateway serves at /viewer/viewer.js, from
# src/*.js (entry src/viewer.js) and the pinned npm packages (package-lock.json): three.js and
# esbuild.
# Needs node and the npm registry; the build of the tree does not (README.md, "Viewer").
#
#   services/gateway/viewer/web/build.sh          # after editing src/*.js or the lock file
#   services/gateway/viewer/web/build.sh --check  # exit 1 when dist/ is not built from src/
set -euo pipefail
cd "$(dirname "$0")"

# The bundle's first line records a hash of what it was built from, so a test can tell a stale
# bundle without node (viewer_bundle_test).
source_hash() { cat package.json package-lock.json $(LC_ALL=C ls src/*.js) | sha256sum | cut -c1-64; }

if [ "${1:-}" = "--check" ]; then
  recorded=$(head -1 dist/viewer.js |
    sed -n 's/^\/\* negrasp viewer bundle, sources sha256 \([0-9a-f]*\).*/\1/p')
  if [ "$recorded" != "$(source_hash)" ]; then
    echo "dist/viewer.js is stale: rebuild it with $0" >&2
    exit 1
  fi
  exit 0
fi

npm ci --no-audit --no-fund
three=$(node -p 'require("./node_modules/three/package.json").version')
mkdir -p dist
npx --no-install esbuild src/viewer.js --bundle --minify --format=iife --target=es2020 \
  --legal-comments=eof \
  --banner:js="/* negrasp viewer bundle, sources sha256 $(source_hash); built by build.sh from three $three */" \
  --outfile=dist/viewer.js
echo "wrote dist/viewer.js ($(wc -c < dist/viewer.js) bytes)"
