#!/usr/bin/env bash
# Writes the bytecode of every seed shader and every dEQP case (when the
# cases are there) to DIR as .lvm files, so that two compilers' output can
# be compared byte for byte: `diff -r BEFORE AFTER` is empty when a change
# to the compiler leaves every program as it was.
# Usage: scripts/bytecode-digest.sh BUILD_DIR OUT_DIR
set -euo pipefail
build=$(cd "$1" && pwd)
rm -rf "$2" && mkdir -p "$2"
out=$(cd "$2" && pwd)
root=$(cd "$(dirname "$0")/.." && pwd)
# Relative names: a .lvm file records the name it was compiled from.
cd "$root"
for f in samples/shaders/*; do
  "$build/tools/lanevm" compile "$f" -o "$out/seed-$(basename "$f").lvm" > /dev/null
done
deqp=${LANEVM_DEQP_DIR:-$root/../shared/deqp-gles2}
if [ -d "$deqp" ]; then
  "$build/tools/lanevm" conform "$deqp" --dump-bytecode "$out" | tail -n 1
fi
echo "$(ls "$out" | wc -l) programs in $out"
