#!/usr/bin/env python3
"""Plans analog1_paper (or another scenario) with the sun moved, with and without the shadow.

Usage: tools/sweep/sun_sweep.py OPTIWB SCENARIO AZIMUTHS ELEVATIONS [WORKDIR]
  OPTIWB      the optiwb binary (e.g. build/release/tools/cli/optiwb)
  SCENARIO    a scenario file with a sun and a target (e.g. scenarios/analog1_paper/scenario.json)
  AZIMUTHS    comma-separated degrees, e.g. 200,215,230
  ELEVATIONS  comma-separated degrees, e.g. 20,27,35
  WORKDIR     where the variants and results go (default: a new temporary folder)

One line per sun: the status and the DDP's and the smoothed trajectory's continuous costs with
the shadow on, whether the plan with the shadow off shades the target (`optiwb check` of it
against the shadow-on variant: the shadow binds), and the message of a plan that is not optimal.
"""
import itertools
import json
import os
import sys
import tempfile

from sweep_run import check, copy_assets, plan


def main():
    if len(sys.argv) < 5:
        print(__doc__)
        return 2
    optiwb, scenario = sys.argv[1], sys.argv[2]
    azs = [float(a) for a in sys.argv[3].split(',')]
    els = [float(e) for e in sys.argv[4].split(',')]
    work = sys.argv[5] if len(sys.argv) > 5 else tempfile.mkdtemp(prefix='owb_sun_')
    copy_assets(scenario, work)
    base = json.load(open(scenario))
    for az, el in itertools.product(azs, els):
        paths, results = {}, {}
        for shadow in (True, False):
            s = json.loads(json.dumps(base))
            s['environment']['sun']['azimuth_deg'] = az
            s['environment']['sun']['elevation_deg'] = el
            s.setdefault('planner', {}).setdefault('constraints', {})['shadow'] = shadow
            name = os.path.join(work, f'sun_{az:g}_{el:g}_{"on" if shadow else "off"}')
            results[shadow] = plan(optiwb, s, name)
            paths[shadow] = name
        on = results[True]
        binds = 'shadow' in check(optiwb, paths[True] + '.json', paths[False] + '.result.json')
        ddp = on['ddp']['cost_continuous']['total'] if on.get('ddp') else float('nan')
        sm = on['smoothed']['cost_continuous']['total'] if on.get('smoothed') else float('nan')
        line = (f'az {az:7.2f} el {el:5.1f}  {on["status"]:9s} ddp {ddp:8.3f} '
                f'smoothed {sm:8.3f}  shadow binds: {"yes" if binds else "no"}')
        if on['status'] != 'optimal':
            line += '  | ' + on.get('message', '')[:300]
        print(line, flush=True)
    return 0


if __name__ == '__main__':
    sys.exit(main())
