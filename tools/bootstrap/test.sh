#!/usr/bin/env bash
# Quick start, second command: install what is missing, build (dev preset), run the test suite.
# Extra arguments go to ctest (e.g. -L unit, or -LE slow). Without arguments the browser tests
# (label browser, outside the default preset) run too; OWB_SKIP_BROWSER=1 leaves them out where
# no browser can be installed. Without arguments the unit and scenario suites (labels unit,
# scenario; the capi tests carry unit) then run again under AddressSanitizer + UBSan and under
# ThreadSanitizer (presets asan, tsan: build/asan, build/tsan, Debug -O1, no benchmarks);
# OWB_SKIP_SANITIZERS=1 leaves them out locally. CI (.ci/run) runs everything.
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
owb_install_missing
owb_build dev
cd "$OWB_ROOT"
ctest --preset dev "$@"
if [ $# -eq 0 ] && [ "${OWB_SKIP_BROWSER:-0}" != "1" ]; then
  ctest --test-dir build/dev -L browser --output-on-failure --timeout 900
fi
if [ $# -eq 0 ] && [ "${OWB_SKIP_SANITIZERS:-0}" != "1" ]; then
  for preset in asan tsan; do
    owb_build "$preset"
    cd "$OWB_ROOT"
    ctest --preset "$preset" -L "unit|scenario"
  done
fi
