#!/usr/bin/env bash
# Quick start, first command: install what is missing, build (release), run the main job.
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
owb_install_missing
owb_build release
cd "$OWB_ROOT"
if [ -f scenarios/analog1_paper/scenario.json ] && build/release/tools/cli/optiwb plan --help >/dev/null 2>&1; then
  mkdir -p out
  build/release/tools/cli/optiwb plan scenarios/analog1_paper/scenario.json -o out/analog1_paper.result.json
else
  build/release/tools/cli/optiwb demo
fi
