#!/bin/bash
# Paired A/B of two builds of ddp_benchmark on this shared 2-core machine, whose speed drifts by
# 10-40 % from minute to minute: both binaries run at the same time, one pinned to each core
# (taskset), swapping cores every run; prints the median of a counter for each and the geometric
# mean of the per-run ratios B/A (the number to quote).
#   tools/bench/paired_ab.sh A_BINARY B_BINARY [FILTER] [RUNS] [COUNTER]
#   e.g. tools/bench/paired_ab.sh /tmp/ddp_old build/release/bench/ddp_benchmark 'lattice_0p1_0p2/1' 10
set -euo pipefail
if [[ $# -lt 2 ]]; then
  sed -n 2,7p "$0" >&2
  exit 2
fi
A=$1
B=$2
FILTER=${3:-lattice_0p1_0p2/1}
RUNS=${4:-10}
COUNTER=${5:-ns_per_trans_cpu}
OUT=$(mktemp -d)
trap 'rm -rf "$OUT"' EXIT
for i in $(seq 1 "$RUNS"); do
  if ((i % 2)); then ca=0 cb=1; else ca=1 cb=0; fi
  taskset -c $ca "$A" --benchmark_filter="$FILTER" --benchmark_format=json >"$OUT/a.$i.json" 2>/dev/null &
  taskset -c $cb "$B" --benchmark_filter="$FILTER" --benchmark_format=json >"$OUT/b.$i.json" 2>/dev/null &
  wait
done
python3 - "$OUT" "$RUNS" "$COUNTER" <<'PY'
import json, math, statistics, sys
out, runs, counter = sys.argv[1], int(sys.argv[2]), sys.argv[3]
def values(tag):
    return [json.load(open(f"{out}/{tag}.{i}.json"))["benchmarks"][0][counter]
            for i in range(1, runs + 1)]
a, b = values("a"), values("b")
for tag, v in (("A", a), ("B", b)):
    print(f"{tag} {counter}: median {statistics.median(v):.4g}  runs " +
          " ".join(f"{x:.4g}" for x in v))
r = [y / x for x, y in zip(a, b)]
print("B/A per run " + " ".join(f"{x:.3f}" for x in r) +
      f"  geometric mean {math.exp(sum(map(math.log, r)) / len(r)):.3f}")
PY
