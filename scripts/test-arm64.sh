#!/usr/bin/env bash
# make test-arm64: the VM on AArch64, cross-built with Debian's
# g++-aarch64-linux-gnu and run under qemu-user, against the x86-64 host's
# scalar reference, bit for bit.
#   1. A VM-only build (LANEVM_VM_ONLY: no compiler, glslang or runtime) of
#      the VM library, lanevm-run-lvm and the VM's tests.
#   2. Every opcode test on every backend the emulated CPU has: NEON,
#      generic vectors and the scalar reference.
#   3. Every seed shader, compiled to .lvm on the host and run on a
#      benchmark scene's data: the emulated NEON, generic and scalar outputs
#      must be the host scalar reference's, byte for byte; and the host
#      runner's must be `lanevm run`'s, the public API's path.
# Speed under emulation means nothing; nothing here is timed.
set -euo pipefail
HOST=${1:-build}
ARM=${2:-build-arm64}
VERTICES=1001  # not a multiple of any batch: the last batch is partial

cmake -S . -B "$ARM" -DCMAKE_TOOLCHAIN_FILE=cmake/aarch64-linux-gnu.cmake -DLANEVM_VM_ONLY=ON \
  -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$ARM" -j "$(nproc)" --target lanevm_vm_tests lanevm-run-lvm -- --no-print-directory
qemu=(qemu-aarch64 -L /usr/aarch64-linux-gnu)

echo "test-arm64: opcode tests on AArch64 (qemu)"
"${qemu[@]}" "$ARM/tests/lanevm_vm_tests" --gtest_brief=1

work="$ARM/seed"
mkdir -p "$work"
failed=0
for source in samples/shaders/*.vert; do
  name=$(basename "$source" .vert)
  "$HOST/tools/lanevm" compile "$source" -o "$work/$name.lvm" >/dev/null
  "$HOST/bench/lanevm_scene_data" "$name.vert" "$VERTICES" >"$work/$name.json"
  "$HOST/tools/lanevm-run-lvm" "$work/$name.lvm" "$work/$name.json" scalar >"$work/$name.host.json"
  "$HOST/tools/lanevm" run "$source" --input "$work/$name.json" --backend scalar >"$work/$name.api.json"
  cmp -s "$work/$name.host.json" "$work/$name.api.json" ||
    { echo "test-arm64: $name: lanevm-run-lvm and lanevm run disagree on the host"; failed=1; }
  for backend in neon generic scalar; do
    "${qemu[@]}" "$ARM/tools/lanevm-run-lvm" "$work/$name.lvm" "$work/$name.json" "$backend" >"$work/$name.$backend.json"
    if cmp -s "$work/$name.host.json" "$work/$name.$backend.json"; then
      echo "test-arm64: $name.vert on $backend: $VERTICES vertices, the same bits as the host's scalar reference"
    else
      echo "test-arm64: $name.vert on $backend differs from the host's scalar reference:"
      diff "$work/$name.host.json" "$work/$name.$backend.json" | head -5
      failed=1
    fi
  done
done
exit $failed
