#!/usr/bin/env bash
# Refreshes src/io/schemas/foxglove.SceneUpdate.json, the JSON schema that `export --format mcap`
# embeds for its channels, from the @foxglove/schemas package that the web part's npm ci installs
# (foxglove/foxglove-sdk, MIT). The export test checks that the embedded text is the package's.
set -euo pipefail
cd "$(dirname "$0")/.."
node -e 'const s = require("./report/web/node_modules/@foxglove/schemas/jsonschema");
process.stdout.write(JSON.stringify(s.SceneUpdate));' >src/io/schemas/foxglove.SceneUpdate.json
echo "wrote src/io/schemas/foxglove.SceneUpdate.json" >&2
