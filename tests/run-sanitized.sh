#!/usr/bin/env bash
# The whole test suite under AddressSanitizer and UndefinedBehaviorSanitizer, in its own build
# folder (default build-asan; the MSTS_SANITIZE option of the top-level CMakeLists.txt). It is the
# README's test command (and so CI, .ci/run): one build of everything, so that CI builds once.
#
# It fails on any report, also from a process a test starts (the msts command line, whose exit
# code a test may expect to be 1 or 2): a report aborts the process (abort_on_error), so that it
# ends by a signal, which no test accepts; AddressSanitizer's reports (also leaks) are written to
# BUILD/sanitizer-reports/, which must stay empty, UndefinedBehaviorSanitizer's (which ignores
# log_path beside AddressSanitizer) go to stderr and are looked for in ctest's log. All are printed.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build-asan}

cmake -S . -B "$build" -G Ninja -DMSTS_SANITIZE=ON
cmake --build "$build"

reports="$PWD/$build/sanitizer-reports"
rm -rf "$reports"
mkdir -p "$reports"
# halt_on_error: the first report ends the process (the build also has -fno-sanitize-recover=all).
# detect_leaks: leaks are reports too (tests/lsan.supp: for leaks of Qt's own, none needed so far).
export ASAN_OPTIONS="halt_on_error=1:abort_on_error=1:detect_leaks=1:check_initialization_order=1:strict_init_order=1:log_path=$reports/asan"
export LSAN_OPTIONS="suppressions=$PWD/tests/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="halt_on_error=1:abort_on_error=1:print_stacktrace=1"

status=0
ctest --test-dir "$build" --output-on-failure -j2 || status=$?
log="$build/Testing/Temporary/LastTest.log"
if compgen -G "$reports/*" > /dev/null || grep -q "runtime error:" "$log" 2>/dev/null; then
    for report in "$reports"/*; do
        [ -e "$report" ] && { echo "==== sanitizer report $report"; cat "$report"; }
    done
    grep -n -A30 "runtime error:" "$log" || true
    echo "run-sanitized.sh: sanitizer reports above (in $reports and $log)" >&2
    exit 1
fi
exit "$status"
