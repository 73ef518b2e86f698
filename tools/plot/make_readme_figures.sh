#!/usr/bin/env bash
# Regenerates the README's analog1_paper figures (docs/viz.md): plans analog1_paper (or takes
# the result file given as $1), draws the figures with `optiwb plot` and a replay screenshot at
# t = end with headless Chromium, into docs/figures/analog1_paper/.
#   tools/plot/make_readme_figures.sh [RESULT]      OWB_BUILD_DIR=build/release by default
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
build="${OWB_BUILD_DIR:-$root/build/release}"
optiwb="$build/tools/cli/optiwb"
scenario="$root/scenarios/analog1_paper/scenario.json"
out="$root/docs/figures/analog1_paper"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
[ -x "$optiwb" ] || { echo "no $optiwb: build first (cmake --build --preset release)" >&2; exit 2; }

result="${1:-$tmp/analog1_paper.result.json}"
if [ $# -eq 0 ]; then
  rc=0
  "$optiwb" plan "$scenario" -o "$result" -q || rc=$?
  # 0 optimal, 4 ddp_only (the checked DDP plan): both are plans to draw.
  if [ "$rc" -ne 0 ] && [ "$rc" -ne 4 ]; then echo "optiwb plan exited with $rc" >&2; exit "$rc"; fi
fi
"$optiwb" plot "$result" --scenario "$scenario" -o "$tmp/fig" --formats png
mkdir -p "$out"
rm -f "$out"/*.png "$out"/figures.json
cp "$tmp"/fig/*.png "$tmp/fig/figures.json" "$out/"
"$optiwb" replay "$result" --scenario "$scenario" -o "$tmp/plan.html"
chromium="${OWB_CHROMIUM:-$(command -v chromium || command -v chromium-browser || true)}"
if [ -n "$chromium" ]; then
  "$chromium" --headless --no-sandbox --disable-dev-shm-usage --use-angle=swiftshader \
    --enable-unsafe-swiftshader --ignore-gpu-blocklist --window-size=1280,800 \
    --virtual-time-budget=3000 --user-data-dir="$tmp/profile" \
    --screenshot="$out/replay.png" "file://$tmp/plan.html?t=end" 2>/dev/null
else
  echo "no Chromium: replay.png not regenerated" >&2
fi
status="$(grep -o '"status": *"[a-z_]*"' "$result" | head -1)"
echo "figures of $result ($status) in $out"
