#!/usr/bin/env bash
# Runs each libFuzzer target for SECONDS from seed corpora made of the
# project's own inputs, and of the dEQP shader sources where they are
# (LANEVM_DEQP_DIR, or ../shared/deqp-gles2 and deqp-gles3).
# Usage: scripts/fuzz.sh BUILD_DIR SECONDS
# A crash leaves its input in BUILD_DIR/findings/TARGET/; copy it into
# tests/fuzz/TARGET/ and the regression test replays it in every build.
set -euo pipefail
build=$(cd "$1" && pwd)
seconds=$2
root=$(cd "$(dirname "$0")/.." && pwd)
corpus=$build/corpus
targets=(compile preprocess bytecode rundata api)
mkdir -p "${targets[@]/#/$corpus/}"

# compile and preprocess: each shader with its first byte picking the stage
# (0 vertex, 1 fragment).
for f in "$root"/samples/shaders/*.vert "$root"/tests/data/*.vert "$root"/tests/hostile/*.vert; do
  { printf '\x00'; cat "$f"; } > "$corpus/compile/$(basename "$f")"
done
for f in "$root"/samples/shaders/*.frag; do
  { printf '\x01'; cat "$f"; } > "$corpus/compile/$(basename "$f")"
done
# Every source of the dEQP shader-library cases: the text between "" lines.
deqp_dirs=("${LANEVM_DEQP_DIR:-}" "$root/../shared/deqp-gles2" "$root/../shared/deqp-gles3")
for dir in "${deqp_dirs[@]}"; do
  [ -n "$dir" ] && [ -d "$dir" ] || continue
  for test in "$dir"/*.test; do
    awk -v out="$corpus/compile/deqp-$(basename "$dir")-$(basename "$test" .test)" '
      /""/ { if (inside) { close(file); inside = 0 } else { inside = 1; file = out "-" ++n; printf "\0" > file }; next }
      inside { sub(/^\t\t\t/, ""); print > file }' "$test"
  done
done
cp "$corpus"/compile/* "$corpus/preprocess/"
# bytecode: the seed shaders compiled to .lvm.
for f in "$root"/samples/shaders/*.vert "$root"/samples/shaders/*.frag; do
  "$build/tools/lanevm" compile "$f" -o "$corpus/bytecode/$(basename "$f").lvm" > /dev/null
done
# api: a few call sequences (any bytes are one).
printf '\x00\x00\x00\x00\x01\x00\x05\x00\x00\x00\x10' > "$corpus/api/seed"
# rundata: the JSON inputs of lanevm run.
for f in "$root"/samples/data/*.json "$root"/tests/data/*.json; do
  cp "$f" "$corpus/rundata/$(basename "$(dirname "$f")")-$(basename "$f")"
done

status=0
for target in "${targets[@]}"; do
  cp "$root"/tests/fuzz/$target/* "$corpus/$target/" 2>/dev/null || true
  mkdir -p "$build/findings/$target"
  dict=()
  if [ "$target" = compile ] || [ "$target" = preprocess ]; then dict=(-dict="$root/fuzz/glsl.dict"); fi
  echo "fuzz_$target: $seconds s, $(ls "$corpus/$target" | wc -l) seeds"
  if ! (cd "$build/findings/$target" &&
        "$build/fuzz/fuzz_$target" -max_total_time="$seconds" -timeout=20 -rss_limit_mb=4096 "${dict[@]}" \
          -print_final_stats=1 "$corpus/$target" 2>&1 | tail -n 12); then
    status=1
  fi
  if ls "$build/findings/$target"/crash-* "$build/findings/$target"/timeout-* "$build/findings/$target"/oom-* \
       > /dev/null 2>&1; then
    echo "fuzz_$target found inputs that fail: $build/findings/$target"
    status=1
  fi
done
exit $status
