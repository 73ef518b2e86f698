"""What the scenario sweeps share (sun_sweep.py, binding_sweep.py): a work folder with the
scenario's meshes and maps, and `optiwb plan` / `optiwb check` of a variant written there."""
import json
import os
import shutil
import subprocess


def copy_assets(scenario, work):
    """Copies the files beside `scenario` that are not JSON (meshes, maps) into `work`."""
    os.makedirs(work, exist_ok=True)
    src_dir = os.path.dirname(os.path.abspath(scenario))
    for f in os.listdir(src_dir):
        if not f.endswith(".json"):
            shutil.copy(os.path.join(src_dir, f), work)


def plan(optiwb, scenario, path):
    """Writes the scenario dict to PATH.json, plans it into PATH.result.json, returns the result."""
    with open(path + ".json", "w") as f:
        json.dump(scenario, f, indent=1)
    subprocess.run([optiwb, "plan", path + ".json", "-o", path + ".result.json"],
                   capture_output=True, check=False)
    with open(path + ".result.json") as f:
        return json.load(f)


def check(optiwb, scenario_path, result_path):
    """The table of `optiwb check SCENARIO RESULT` (stdout)."""
    return subprocess.run([optiwb, "check", scenario_path, result_path], capture_output=True,
                          text=True, check=False).stdout
