#!/usr/bin/env bash
# The whole unit suite under AddressSanitizer (with LeakSanitizer) and UndefinedBehaviorSanitizer:
# every target built with gcc and -fsanitize=address,undefined in build-asan/, then CTest with
# the README's flags. Leaks inside the system libraries that haif links but does not own
# (LibTorch, OpenMP, OpenBLAS, OpenCV, FFmpeg) are suppressed by tools/lsan.supp; any leak,
# memory error or undefined behaviour in haif's own code fails its test.
# Usage: tools/sanitize.sh [CTEST ARGS...]   (a first build takes ~30 min on 2 cores)
set -euo pipefail
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$repo/build-asan"
flags="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
if [[ ! -f "$build/build.ninja" ]]; then
  cmake -S "$repo" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_FLAGS="$flags" -DCMAKE_CXX_FLAGS="$flags" >/dev/null
fi
cmake --build "$build" --parallel "$(nproc)"
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:detect_odr_violation=0"
export LSAN_OPTIONS="suppressions=$repo/tools/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
# The Python tests run the ASan-built module inside Debian's interpreter, which is not built with
# ASan: the runtime is preloaded, and leaks are not checked there (the interpreter keeps its own).
# libstdc++ is preloaded with it, or ASan's __cxa_throw interceptor finds no real one to call
# (the interpreter loads libstdc++ only with the module) and aborts on the first C++ exception.
status=0
ctest --test-dir "$build" --output-on-failure -j2 -E '^python\.' "$@" || status=1
LD_PRELOAD="$(gcc -print-file-name=libasan.so) $(gcc -print-file-name=libstdc++.so)" ASAN_OPTIONS="detect_leaks=0:abort_on_error=1:detect_odr_violation=0" \
  ctest --test-dir "$build" --output-on-failure -j2 -R '^python\.' "$@" || status=1
exit $status
