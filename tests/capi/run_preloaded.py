#!/usr/bin/env python3
"""Runs a Python script with a sanitizer runtime preloaded into the interpreter itself (python3 is
not instrumented, so an instrumented liboptiwb loaded by ctypes needs the runtime first). The
interpreter is re-executed directly: a launcher in between (pyenv's shims are bash scripts) would
run under the preload too, and bash does not survive libtsan.
Usage: run_preloaded.py RUNTIME SCRIPT [ARGS...]"""
import os
import sys

env = dict(os.environ, LD_PRELOAD=sys.argv[1])
os.execve(sys.executable, [sys.executable, *sys.argv[2:]], env)
