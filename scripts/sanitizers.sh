#!/usr/bin/env bash
# The controller's tests under the sanitizers, behind this script (not in the default run):
#   build-tsan/  ThreadSanitizer: the loop thread and a client thread on ControllerPort
#                (tests/daemon/controller_threads_test.cpp), and the drivers' threaded tests
#   build-asan/  AddressSanitizer + UndefinedBehaviorSanitizer: the whole controller suite
# Usage: scripts/sanitizers.sh [tsan|asan]...   (default: both). Exit 1 on any report.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/deps.sh"
kinds=("$@")
[ ${#kinds[@]} -eq 0 ] && kinds=(tsan asan)
status=0
for kind in "${kinds[@]}"; do
  build="$root/build-$kind"
  flag=-DJOINTD_TSAN=ON
  [ "$kind" = asan ] && flag=-DJOINTD_ASAN=ON
  cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo "$flag" \
    -DJOINTD_BENCH=OFF >/dev/null
  cmake --build "$build" --target test_controller test_command_check test_supervisor \
    test_servo_cycle -j "$(nproc)"
  export TSAN_OPTIONS="halt_on_error=1 second_deadlock_stack=1"
  export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1"
  export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
  for t in test_controller test_command_check test_supervisor test_servo_cycle; do
    # The allocation counter's hook and the sanitizers' allocators do not mix: those tests skip.
    if "$build/tests/$t" --gtest_brief=1 >"$build/$t.log" 2>&1; then
      echo "$kind $t: ok ($(grep -o "PASSED.*" "$build/$t.log"))"
    else
      echo "$kind $t: FAILED (see $build/$t.log)"; status=1
    fi
  done
done
exit $status
