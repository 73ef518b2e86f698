#!/usr/bin/env bash
# Quick start, second command: install what is missing, build (dev preset), run the test suite.
# Extra arguments go to ctest (e.g. -L unit, or -LE slow).
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
owb_install_missing
owb_build dev
cd "$OWB_ROOT"
ctest --preset dev "$@"
