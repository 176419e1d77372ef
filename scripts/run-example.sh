#!/usr/bin/env bash
# The main job: builds negrasp if needed, starts the five services with the embedded defaults
# (rule parser, shipped model), grasps the built-in example mug while forbidding its handle
# (32 particles, every one refined, checked by physics in the sampler's order and the first
# stable one returned: at the default 16 none of the example mug's candidates holds for seeds 1-5,
# at 32 seeds 1-5 all return a stable grasp, docs/results/refine-top-k/), prints the
# summary, writes the scene to /tmp/negrasp-example.glb (any glTF viewer opens it),
# and stops the services.
#
#   scripts/run-example.sh ["instruction"] [category]
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
instruction="${1:-Grasp the mug by the body but never touch the handle}"
category="${2:-mug}"
# Only what the main job runs (the five services and the CLI: 135 of the tree's 337 build
# steps; the model files are committed in models/). scripts/test.sh builds the rest.
binaries=(negrasp-gateway negrasp-parser negrasp-grounding negrasp-sampler negrasp-physics
          negrasp-cli)
for b in "${binaries[@]}"; do
  if [ ! -x "$here/build/bin/$b" ]; then
    bash "$here/scripts/build.sh" "${binaries[@]}"
    break
  fi
done
trap 'bash "$here/scripts/negrasp-local.sh" down >/dev/null 2>&1 || true' EXIT
bash "$here/scripts/negrasp-local.sh" up
echo "negrasp: grasping the example $category: \"$instruction\""
"$here/build/bin/negrasp-cli" grasp --target=127.0.0.1:7000 --category="$category" \
  --instruction="$instruction" --particles=32 --refine_top_k=32 --validate \
  --physics_checked_selection --timeout_s=300 \
  --scene=/tmp/negrasp-example.glb --scene_particles
