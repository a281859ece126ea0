#!/usr/bin/env bash
# Fuzzes every reader of user files with libFuzzer, AddressSanitizer (with LeakSanitizer) and UBSan:
# builds the targets of tests/fuzz/ with clang-14 in build-fuzz/ and runs each for SECONDS
# (default 600), starting from its seed corpus (tests/fuzz/corpus/<target>/) and the inputs it
# found before (out/fuzz/<target>/corpus/). A crash, hang (> 10 s), leak or sanitizer report
# stops a target and leaves its input in out/fuzz/<target>/; make it a regression input
# (tests/fuzz/regressions/<target>/), fix the reader, and the normal build's CTest replays it.
# Usage: tools/fuzz.sh [SECONDS] [TARGET...]   (targets: map_file configs cognitive_map
#        results_file sweep_spec shard checkpoint; HAIF_FUZZ_TORCH=OFF leaves out the last two)
set -euo pipefail
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
seconds="${1:-600}"
shift || true
with_torch="${HAIF_FUZZ_TORCH:-ON}"
targets=("$@")
if ((${#targets[@]} == 0)); then
  targets=(map_file configs cognitive_map results_file sweep_spec)
  [[ "$with_torch" == ON ]] && targets+=(shard checkpoint)
fi

missing=()
for package in clang-14 libfuzzer-14-dev; do
  dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" || missing+=("$package")
done
if ((${#missing[@]} > 0)); then
  echo "fuzz: installing ${missing[*]}" >&2
  as_root=()
  [[ $(id -u) -ne 0 ]] && as_root=(sudo)
  DEBIAN_FRONTEND=noninteractive "${as_root[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

build="$repo/build-fuzz"
flags="-fsanitize=address,undefined,fuzzer-no-link -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
if [[ ! -f "$build/build.ninja" ]]; then
  cmake -S "$repo" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 \
    -DCMAKE_C_FLAGS="$flags" -DCMAKE_CXX_FLAGS="$flags" -DHAIF_FUZZ=ON -DHAIF_WITH_TORCH="$with_torch" >/dev/null
fi
cmake --build "$build" --parallel "$(nproc)" --target $(printf 'fuzz_%s ' "${targets[@]}")

export ASAN_OPTIONS="detect_leaks=1:allocator_may_return_null=1"
export LSAN_OPTIONS="suppressions=$repo/tools/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
status=0
summary=""
for target in "${targets[@]}"; do
  out="$repo/out/fuzz/$target"
  mkdir -p "$out/corpus"
  log="$out/fuzz.log"
  echo "fuzz: $target for ${seconds}s" >&2
  set +e
  "$build/tests/fuzz/fuzz_$target" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=4096 -print_final_stats=1 \
    -artifact_prefix="$out/" "$out/corpus" "$repo/tests/fuzz/corpus/$target" >"$log" 2>&1
  rc=$?
  set -e
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  cov=$(grep -o 'cov: [0-9]*' "$log" | tail -1 | cut -d' ' -f2)
  if [[ $rc -eq 0 ]]; then
    result="clean"
  else
    result="FOUND (exit $rc): $(grep -m1 -E 'ERROR|SUMMARY|escaped|deadly|timeout' "$log" || echo "see $log")"
    status=1
  fi
  summary+=$(printf '%-14s %12s executions  coverage %6s  %s' "$target" "${runs:-?}" "${cov:-?}" "$result")$'\n'
done
printf '\n%s' "$summary"
exit $status
