#!/usr/bin/env python3
"""`optiwb plan` end to end (the command goes through the C API): exit codes, the summary table,
--json, --quiet, --csv, --threads, --time-limit, progress as plain lines on a pipe and as a bar
on a terminal. Usage: cli_plan_test.py OPTIWB SCENARIOS_DIR TEMP_DIR"""
import json
import os
import pty
import re
import subprocess
import sys
import unittest

OPTIWB, SCENARIOS, TMP = sys.argv[1], sys.argv[2], sys.argv[3]
EXIT = {"optimal": 0, "infeasible": 1, "invalid_input": 2, "ddp_only": 4, "time_limit": 5,
        "cancelled": 5}


def scenario(name):
    return os.path.join(SCENARIOS, name, "scenario.json")


def plan(*args, stderr=subprocess.PIPE):
    return subprocess.run([OPTIWB, "plan", *args], stdout=subprocess.PIPE, stderr=stderr,
                          text=True, timeout=300)


class PlanCommand(unittest.TestCase):
    def test_table_progress_lines_and_result_file(self):
        out = os.path.join(TMP, "cli_table.json")
        p = plan(scenario("straight_line"), "-o", out, "--threads", "1")
        with open(out, encoding="utf-8") as f:
            result = json.load(f)
        self.assertEqual(result["format"], "optiwb-result/1")
        self.assertEqual(p.returncode, EXIT[result["status"]], p.stderr)
        self.assertIn(result["status"], ("optimal", "ddp_only"))
        for row in ("scenario", "status", "cost", "ddp", "ddp_continuous", "smoothed", r"time \(s\)",
                    "ik", "feasibility", "relaxation", "smoothing", "check", "total", "nodes",
                    "transitions", "threads", "checker", "result"):
            self.assertRegex(p.stdout, rf"(?m)^\s*{row}(\s|$)", row)
        self.assertRegex(p.stdout, rf"(?m)^status\s+{result['status']}$")
        self.assertRegex(p.stdout, r"(?m)^threads\s+1$")
        self.assertRegex(p.stdout, r"(?m)^checker\s+pass, 0 violation\(s\)$")
        # not a terminal: plain lines, non-decreasing, ending at 100 %
        percents = [int(m) for m in re.findall(r"(?m)^progress\s+(\d+)%", p.stderr)]
        self.assertGreaterEqual(len(percents), 2, p.stderr)
        self.assertEqual(percents, sorted(percents))
        self.assertEqual(percents[-1], 100)
        self.assertNotIn("\r", p.stderr)

    def test_json_summary_matches_the_result_file(self):
        out = os.path.join(TMP, "cli_json.json")
        p = plan(scenario("straight_line"), "-o", out, "--json", "--threads", "2")
        summary = json.loads(p.stdout)
        with open(out, encoding="utf-8") as f:
            result = json.load(f)
        self.assertEqual(summary["status"], result["status"])
        self.assertEqual(summary["exit_code"], p.returncode)
        self.assertEqual(summary["threads"], 2)
        self.assertEqual(summary["nodes"], result["stats"]["nodes"])
        self.assertEqual(summary["transitions"], result["stats"]["transitions"])
        self.assertEqual(summary["cost"]["ddp"]["total"], result["ddp"]["cost"]["total"])
        self.assertEqual(summary["check"]["verdict"], "pass")
        self.assertEqual(set(summary["time_s"]),
                         {"ik", "feasibility", "relaxation", "smoothing", "check", "total"})

    def test_quiet_prints_nothing_and_csv(self):
        prefix = os.path.join(TMP, "cli_csv")
        p = plan(scenario("straight_line"), "-o", prefix + ".json", "--csv", prefix, "-q")
        self.assertIn(p.returncode, (0, 4), p.stderr)
        self.assertEqual(p.stdout, "")
        self.assertEqual(p.stderr, "")
        for kind in ("ddp", "smoothed"):
            with open(f"{prefix}_{kind}.csv", encoding="utf-8") as f:
                self.assertTrue(f.readline().startswith("t,base_x,base_y,base_heading,a1"))

    def test_infeasible(self):
        p = plan(scenario("unreachable_waypoint"), "-o", os.path.join(TMP, "cli_inf.json"))
        self.assertEqual(p.returncode, 1, p.stdout + p.stderr)
        self.assertRegex(p.stdout, r"(?m)^status\s+infeasible$")
        # Waypoint 2 is above the arm's reach from every lattice pose: no candidate at all.
        self.assertRegex(p.stdout, r"(?m)^dead at\s+waypoint 2: no candidate: no lattice pose")
        self.assertRegex(p.stdout, r"(?m)^\s+ddp\s+-\s+-\s+-$")

    def test_time_limit(self):
        p = plan(scenario("straight_line"), "-o", os.path.join(TMP, "cli_tl.json"),
                 "--time-limit", "1e-9", "--json")
        self.assertEqual(p.returncode, 5, p.stderr)
        self.assertEqual(json.loads(p.stdout)["status"], "time_limit")

    def test_bad_input(self):
        missing = os.path.join(TMP, "no_such_scenario.json")
        p = plan(missing, "-o", os.path.join(TMP, "cli_bad.json"))
        self.assertEqual(p.returncode, 2)
        self.assertEqual(p.stderr.count(missing), 1, p.stderr)
        self.assertEqual(plan(scenario("straight_line"), "-o", "x.json", "--json", "-q").returncode,
                         2)
        self.assertEqual(plan(scenario("straight_line"), "-o", "x.json", "--threads",
                              "-3").returncode, 2)
        self.assertEqual(plan(scenario("straight_line")).returncode, 2)  # -o is required

    def test_unwritable_result_is_internal_error(self):
        p = plan(scenario("straight_line"), "-o", "/nonexistent-dir/x/result.json", "-q")
        self.assertEqual(p.returncode, 3)
        self.assertIn("/nonexistent-dir/x/result.json", p.stderr)

    def test_progress_bar_on_a_terminal(self):
        master, slave = pty.openpty()
        try:
            p = plan(scenario("straight_line"), "-o", os.path.join(TMP, "cli_tty.json"),
                     stderr=slave)
            os.close(slave)
            slave = -1
            chunks = []
            while True:
                try:
                    data = os.read(master, 65536)
                except OSError:  # EIO: the other side is closed and drained
                    break
                if not data:
                    break
                chunks.append(data)
        finally:
            if slave >= 0:
                os.close(slave)
            os.close(master)
        bar = b"".join(chunks).decode()
        self.assertIn(p.returncode, (0, 4))
        self.assertIn("\r[", bar)
        self.assertRegex(bar, r"\[#{40}\] 100%")
        self.assertNotIn("progress ", bar)


if __name__ == "__main__":
    unittest.main(argv=[sys.argv[0], "-v"])
