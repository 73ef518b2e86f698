#!/usr/bin/env bash
# Quick start, first command: install what is missing, build (release), plan analog1_paper.
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
owb_install_missing
owb_build release
cd "$OWB_ROOT"
mkdir -p out
rc=0
build/release/tools/cli/optiwb plan scenarios/analog1_paper/scenario.json \
  -o out/analog1_paper.result.json --csv out/analog1_paper || rc=$?
# 0 optimal, 4 ddp_only (a checked DDP plan without smoothing): both are plans.
if [ "$rc" -ne 0 ] && [ "$rc" -ne 4 ]; then
  echo "optiwb plan failed with exit code $rc" >&2
  exit "$rc"
fi
echo "result: out/analog1_paper.result.json (CSV: out/analog1_paper_ddp.csv, out/analog1_paper_smoothed.csv)"
