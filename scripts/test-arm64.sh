#!/usr/bin/env bash
# make test-arm64: the VM on AArch64, cross-built with Debian's
# g++-aarch64-linux-gnu and run under qemu-user, against the x86-64 host's
# scalar reference, bit for bit.
#   1. A core-only build (LANEVM_CORE_ONLY: no compiler, glslang or
#      SPIRV-Tools) of the core library, lanevm-run-lvm (on its public API)
#      and the VM's tests.
#   2. Every opcode test on every backend the emulated CPU has: NEON,
#      generic vectors and the scalar reference.
#   3. Every seed shader, compiled to .lvm on the host and run on a
#      benchmark scene's data: the emulated NEON, generic and scalar outputs
#      must be the host scalar reference's, byte for byte; and the host
#      runner's must be `lanevm run`'s, the public API's path.
#   4. Every draw of the dEQP cases (LANEVM_DEQP_DIR, else
#      ../shared/deqp-gles2, skipped when absent), vertex and fragment
#      stages: `lanevm conform --dump-bytecode` writes each program and each
#      draw's data on the host, and the emulated backends must give the host
#      scalar reference's outputs for every one.
# Speed under emulation means nothing; nothing here is timed.
set -euo pipefail
HOST=${1:-build}
ARM=${2:-build-arm64}
VERTICES=1001  # not a multiple of any batch: the last batch is partial

cmake -S . -B "$ARM" -DCMAKE_TOOLCHAIN_FILE=cmake/aarch64-linux-gnu.cmake -DLANEVM_CORE_ONLY=ON \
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

deqp=${LANEVM_DEQP_DIR:-../shared/deqp-gles2}
if [ ! -d "$deqp" ]; then
  echo "test-arm64: SKIP the dEQP draws: no cases at $deqp (set LANEVM_DEQP_DIR)"
  exit $failed
fi
dump="$ARM/deqp"
rm -rf "$dump" && mkdir -p "$dump"
"$HOST/tools/lanevm" conform "$deqp" --backend scalar --dump-bytecode "$dump" \
  --expected-failures conform/expected-failures.txt >"$ARM/deqp.log" ||
  { echo "test-arm64: lanevm conform failed on the host (see $ARM/deqp.log)"; exit 1; }
list="$ARM/deqp-draws.txt"
: >"$list"
for data in "$dump"/*.json; do
  stage=${data%.json}
  echo "${data%.sample*}.${stage##*.}.lvm $data" >>"$list"
done
"$HOST/tools/lanevm-run-lvm" --list "$list" scalar >"$ARM/deqp.host.txt"
draws=$(grep -c '^# ' "$ARM/deqp.host.txt")
for backend in neon generic; do
  "${qemu[@]}" "$ARM/tools/lanevm-run-lvm" --list "$list" "$backend" >"$ARM/deqp.$backend.txt"
  if cmp -s "$ARM/deqp.host.txt" "$ARM/deqp.$backend.txt"; then
    echo "test-arm64: $draws dEQP draws on $backend: the same bits as the host's scalar reference"
  else
    echo "test-arm64: dEQP draws on $backend differ from the host's scalar reference:"
    diff "$ARM/deqp.host.txt" "$ARM/deqp.$backend.txt" | head -10
    failed=1
  fi
done
exit $failed
