#!/usr/bin/env python3
"""tools/sweep/independent_check.py on real plans, and on copies broken on purpose.

Usage: independent_check_test.py OPTIWB SOURCE_DIR. Plans three shipped scenarios with the CLI
(analog1_paper for its target: the camera and the visibility cost; it ends ddp_only);
the second opinion must find nothing in the written results, and must find each fault planted
in a copy (a joint moved at a waypoint, a cost changed in its ninth digit, a lateral velocity, a
joint velocity over its limit, a missing sample time). Exit 0 on success.
"""
import copy
import json
import os
import subprocess
import sys
import tempfile

OPTIWB, SOURCE = sys.argv[1], sys.argv[2]
sys.path.insert(0, os.path.join(SOURCE, 'tools', 'sweep'))
import independent_check  # noqa: E402

failures = 0


def expect(cond, what):
    global failures
    if not cond:
        failures += 1
        print('FAILED:', what)


work = tempfile.mkdtemp(prefix='owb_indep_')
EXPECTED = {'straight_line': 'optimal', 'rotate_in_place': 'optimal', 'analog1_paper': 'ddp_only'}
for name in ['straight_line', 'rotate_in_place', 'analog1_paper']:
    scenario_file = os.path.join(SOURCE, 'scenarios', name, 'scenario.json')
    out = os.path.join(work, name + '.result.json')
    plan = subprocess.run([OPTIWB, 'plan', scenario_file, '-o', out, '--threads', '1'],
                          capture_output=True, text=True, check=False)
    expect(plan.returncode in (0, 4), f'{name}: optiwb plan exit {plan.returncode} '
           f'{plan.stderr[-300:]}')
    if not os.path.exists(out):
        continue
    scenario = json.load(open(scenario_file))
    result = json.load(open(out))
    expect(result['status'] == EXPECTED[name], f'{name}: status {result["status"]}')
    found = independent_check.check(scenario, result)
    expect(not found, f'{name}: the written plan: {found[:3]}')

    def broken(change, what):
        r = copy.deepcopy(result)
        change(r)
        expect(independent_check.check(scenario, r), f'{name}: {what} not found')

    def move_joint(r):
        r['ddp']['trajectory']['q'][1][4] += 1e-5

    def change_cost(r):
        r['ddp']['cost']['tv'] = r['ddp']['cost']['tv'] * (1 + 1e-8) + 1e-12

    def lateral(r):
        tr = r['smoothed']['trajectory']
        k = len(tr['t']) // 2
        h = tr['q'][k][2]
        tr['qd'][k][0] += -1e-4 * __import__('math').sin(h)
        tr['qd'][k][1] += 1e-4 * __import__('math').cos(h)

    def too_fast(r):
        r['smoothed']['trajectory']['qd'][2][3] = 1.49  # a1: 85 deg/s = 1.4835 rad/s

    def drop_sample(r):
        tr = r['smoothed']['trajectory']
        for key in ('t', 'q', 'qd', 'qdd'):
            del tr[key][1]

    broken(move_joint, 'a joint moved at a waypoint')
    broken(change_cost, 'a cost changed by 1e-8')
    if result['status'] != 'optimal':
        continue  # the smoothed samples are checked for optimal plans only
    broken(lateral, 'a lateral velocity of 1e-4 m/s')
    broken(too_fast, 'a1 over its velocity limit')
    broken(drop_sample, 'a missing sample time')

print('ok' if failures == 0 else f'{failures} failure(s)')
sys.exit(1 if failures else 0)
