#!/usr/bin/env bash
# Prepares the PonyGE2 baseline of `npm run bench` (bench/parts/ponyge2.js) under the gitignored
# bench/.ponyge2/: a Python venv with PonyGE2's imports from PyPI (versions that work together
# with its code, which still uses np.NaN), and PonyGE2's source checked out from a git
# repository: the first argument (a clone or mirror), else its public repository.
# PonyGE2's code is never committed here; the bench skips its row when this has not been run.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
target="$here/../.ponyge2"
source="${1:-https://github.com/PonyGE/PonyGE2.git}"
mkdir -p "$target"
if [ ! -x "$target/venv/bin/python" ]; then
  python3 -m venv "$target/venv"
fi
"$target/venv/bin/pip" install -q "numpy==1.26.4" "pandas==2.2.3" "matplotlib==3.9.4"
rm -rf "$target/PonyGE2"
git clone -q "$source" "$target/PonyGE2"
echo "PonyGE2 $(git -C "$target/PonyGE2" log -1 --format=%h) ready in $target"
