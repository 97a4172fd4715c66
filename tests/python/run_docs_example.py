#!/usr/bin/python3
"""Runs the first ```python block of a Markdown file exactly as written (docs/python.md's example) and checks
what it says it makes: the plot file, and its printed statistics line.

usage: run_docs_example.py DOC.md
"""
import os
import re
import sys

text = open(sys.argv[1], encoding="utf-8").read()
blocks = re.findall(r"```python\n(.*?)```", text, re.S)
if not blocks:
    sys.exit("no ```python block in " + sys.argv[1])
namespace = {"__name__": "__main__"}
exec(compile(blocks[0], sys.argv[1] + " (example)", "exec"), namespace)
ok = os.path.getsize("dp_loads.png") > 10000 and namespace.get("held_m", 1e9) < 5.0
print("ok: the example ran, drew dp_loads.png and held position" if ok else "FAIL: example output")
sys.exit(0 if ok else 1)
