#!/usr/bin/env python3
"""The dynamic symbols liboptiwb defines are exactly the functions optiwb.h declares (OWB_API):
nothing of the engine, Eigen, TBB or the C++ runtime leaks, and nothing declared is missing.
Usage: check_symbols.py LIBRARY HEADER"""
import re
import subprocess
import sys


def main():
    library, header = sys.argv[1], sys.argv[2]
    with open(header, encoding="utf-8") as f:
        text = re.sub(r"/\*.*?\*/", "", f.read(), flags=re.S)
    declared = set(re.findall(r"OWB_API\s+[^;(]*?\b(owb_\w+)\s*\(", text))
    out = subprocess.run(["nm", "-D", "--defined-only", library], check=True,
                         capture_output=True, text=True).stdout
    exported = set()
    for line in out.splitlines():
        fields = line.split()
        if len(fields) >= 3:
            exported.add(fields[2].split("@")[0])
    ok = True
    if len(declared) < 20:
        print(f"only {len(declared)} OWB_API declarations found in {header}")
        ok = False
    for name in sorted(exported - declared):
        print(f"exported but not declared in optiwb.h: {name}")
        ok = False
    for name in sorted(declared - exported):
        print(f"declared in optiwb.h but not exported: {name}")
        ok = False
    print(f"{len(exported)} exported, {len(declared)} declared")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
