#!/usr/bin/env bash
# Installs Pinocchio's C++ headers for the benchmark: the `pin` wheel from PyPI into a venv under
# the build folder (BUILD_DIR/pinocchio-venv). Usage: bench/install_pinocchio.sh BUILD_DIR
set -euo pipefail
build=${1:?usage: bench/install_pinocchio.sh BUILD_DIR}
venv="$build/pinocchio-venv"
if compgen -G "$venv/lib/python3*/site-packages/cmeel.prefix/include/pinocchio" >/dev/null; then
  exit 0
fi
echo "marionette: installing Pinocchio (pip install pin) into $venv"
python3 -m venv "$venv"
"$venv/bin/pip" install --quiet --disable-pip-version-check pin
