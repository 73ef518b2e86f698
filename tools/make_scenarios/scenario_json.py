"""Shared by the scenario generators: deterministic JSON text for scenario files."""
import json
import re


def dumps(obj):
    """JSON with two-space indentation, arrays of numbers kept on one line."""
    text = json.dumps(obj, indent=2)
    return re.sub(r"\[[\s\d.eE+\-,]*\]",
                  lambda m: "[" + ", ".join(x.strip() for x in m.group(0)[1:-1].split(",")) + "]"
                  if m.group(0)[1:-1].strip() else "[]", text) + "\n"
