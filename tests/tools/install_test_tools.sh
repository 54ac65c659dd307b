#!/usr/bin/env bash
# Installs the test-only tools of the asset tests into DIR (a folder under the build folder), at
# pinned versions; nothing outside DIR changes and the product depends on none of them:
#   DIR/node   the Khronos glTF validator (npm gltf-validator)
#   DIR/venv   pygltflib and numpy (PyPI), an independent glTF reader
# Usage: tests/tools/install_test_tools.sh DIR. Exits 1 naming what could not be installed; a
# second run with everything in place does nothing.
set -euo pipefail
dir=${1:?usage: install_test_tools.sh DIR}
GLTF_VALIDATOR=2.0.0-dev.3.10
PYGLTFLIB=1.16.5
NUMPY=1.26.4
mkdir -p "$dir"
failed=()

if [ ! -f "$dir/node/node_modules/gltf-validator/package.json" ] ||
   ! grep -q "\"version\": \"$GLTF_VALIDATOR\"" "$dir/node/node_modules/gltf-validator/package.json"; then
  if ! command -v npm >/dev/null 2>&1; then
    failed+=("gltf-validator (npm is not installed: apt-get install npm)")
  elif ! npm install --silent --no-audit --no-fund --prefix "$dir/node" "gltf-validator@$GLTF_VALIDATOR" \
      >"$dir/npm.log" 2>&1; then
    failed+=("gltf-validator@$GLTF_VALIDATOR (npm failed: $dir/npm.log)")
  fi
fi

python=/usr/bin/python3
[ -x "$python" ] || python=python3
if ! "$dir/venv/bin/python" -c "import pygltflib, numpy, sys; sys.exit(0 if (pygltflib.__version__ == '$PYGLTFLIB' and numpy.__version__ == '$NUMPY') else 1)" \
    >/dev/null 2>&1; then
  if ! "$python" -m venv "$dir/venv" >"$dir/pip.log" 2>&1; then
    failed+=("a Python venv (apt-get install python3-venv; $dir/pip.log)")
  elif ! "$dir/venv/bin/pip" install --quiet --disable-pip-version-check \
      "pygltflib==$PYGLTFLIB" "numpy==$NUMPY" >>"$dir/pip.log" 2>&1; then
    failed+=("pygltflib==$PYGLTFLIB numpy==$NUMPY (pip failed: $dir/pip.log)")
  fi
fi

if [ ${#failed[@]} -gt 0 ]; then
  printf 'marionette: test tools not installed: %s\n' "${failed[@]}" >&2
  exit 1
fi
echo "marionette: test tools in $dir (gltf-validator $GLTF_VALIDATOR, pygltflib $PYGLTFLIB, numpy $NUMPY)"
