#!/usr/bin/env python3
"""The `optiwb` command from an install tree, moved after installing (relocatable): it loads
liboptiwb from the prefix, finds its assets in <prefix>/share/optiwb rather than in the tree it
was built from, and plans, replays and exports with them.
Usage: cli_install_test.py CMAKE BUILD_DIR SCENARIOS_DIR TEMP_DIR"""
import json
import os
import re
import shutil
import subprocess
import sys
import unittest

CMAKE, BUILD, SCENARIOS, TMP = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4]
INSTALLED = os.path.join(TMP, "cli_install_a")
MOVED = os.path.join(TMP, "cli_install_b")
EXIT = {"optimal": 0, "ddp_only": 4}


def optiwb(*args):
    # No asset overrides from the caller's environment: the lookup itself is under test.
    env = {k: v for k, v in os.environ.items()
           if k not in ("OWB_PLOT_SCRIPT", "OWB_REPLAY_TEMPLATE", "OWB_REPLAY_BUNDLE",
                        "OWB_IIWA_VISUAL_DIR")}
    return subprocess.run([os.path.join(MOVED, "bin", "optiwb"), *args], stdout=subprocess.PIPE,
                          stderr=subprocess.PIPE, text=True, timeout=300, env=env)


def setUpModule():
    for d in (INSTALLED, MOVED):
        shutil.rmtree(d, ignore_errors=True)
    subprocess.run([CMAKE, "--install", BUILD, "--prefix", INSTALLED], check=True,
                   stdout=subprocess.DEVNULL)
    os.rename(INSTALLED, MOVED)


class InstalledCommand(unittest.TestCase):
    def test_version_names_the_installed_assets(self):
        p = optiwb("version")
        self.assertEqual(p.returncode, 0, p.stderr)
        self.assertRegex(p.stdout, r"^optiwb \d+\.\d+\.\d+\n")
        self.assertRegex(p.stdout, r"(?m)^abi\s+1 \(header 1\)$")
        data = os.path.join(MOVED, "share", "optiwb")
        self.assertRegex(p.stdout, rf"(?m)^install data\s+{re.escape(data)}$")
        for what in ("plot script", "replay page", "replay script", "iiwa meshes"):
            m = re.search(rf"(?m)^{what}\s+(\S+)$", p.stdout)
            self.assertIsNotNone(m, f"{what} missing or marked missing:\n{p.stdout}")
            self.assertTrue(m.group(1).startswith(data + os.sep), m.group(1))
            self.assertTrue(os.path.exists(m.group(1)), m.group(1))

    def test_plan_replay_export(self):
        scenario = os.path.join(SCENARIOS, "straight_line", "scenario.json")
        result = os.path.join(TMP, "cli_install_result.json")
        p = optiwb("plan", scenario, "-o", result, "--quiet")
        with open(result, encoding="utf-8") as f:
            status = json.load(f)["status"]
        self.assertIn(status, EXIT)
        self.assertEqual(p.returncode, EXIT[status], p.stderr)

        page = os.path.join(TMP, "cli_install_replay.html")
        p = optiwb("replay", result, "--scenario", scenario, "-o", page)
        self.assertEqual(p.returncode, 0, p.stderr)
        with open(os.path.join(MOVED, "share", "optiwb", "replay", "replay.bundle.js"),
                  encoding="utf-8") as f:
            bundle_head = f.read(400)
        with open(page, encoding="utf-8") as f:
            html = f.read()
        self.assertIn(bundle_head, html)  # the installed script, inlined
        self.assertIn('"vertex_count"', html)  # the installed meshes, embedded

        urdf = os.path.join(TMP, "cli_install.urdf")
        p = optiwb("export", result, "--urdf", urdf)
        self.assertEqual(p.returncode, 0, p.stderr)
        with open(urdf, encoding="utf-8") as f:
            text = f.read()
        meshes = re.findall(r'filename="([^"]+)"', text)
        self.assertTrue(meshes, "no meshes in the URDF")
        prefix = "file://" + os.path.join(MOVED, "share", "optiwb", "iiwa14", "visual") + "/"
        for m in meshes:
            self.assertTrue(m.startswith(prefix), m)
            self.assertTrue(os.path.exists(m[len("file://"):]), m)


if __name__ == "__main__":
    unittest.main(argv=[sys.argv[0]], verbosity=2)
