#!/usr/bin/python3
"""The 20-line writer of docs/run_format.md, run as written: its ```python block is executed, write_run() makes
three folders of a made-up solver (a front at 3 L* per T*, levels from the dam-break's initial state), and
wcbsmpm-validate must accept them with --grid-study. Usage: run_format_example.py DOC VALIDATE WORKDIR"""
import json, math, os, re, shutil, subprocess, sys

doc, validate, work = sys.argv[1:4]
block = re.search(r"```python\n(.*?)```", open(doc).read(), re.S).group(1)
namespace = {}
exec(block, namespace)
shutil.rmtree(work, ignore_errors=True)
folders = []
for dx in (0.04, 0.02, 0.01):
    t = [0.002 * i for i in range(701)]
    tstar = [ti * math.sqrt(9.81 / 0.3) for ti in t]
    front = [min(0.3 * (2.0 + 3.0 * ts), 1.61 - dx / 2) for ts in tstar]
    levels = [[0.3 * max(0.3, 1.0 - 0.1 * ts) for ts in tstar]] + [[0.3 * min(0.5, 0.05 * ts) for ts in tstar]] * 3
    folder = os.path.join(work, "runs", f"d{dx}")
    namespace["write_run"](folder, dx, t, front, levels)
    folders.append(folder)
out = os.path.join(work, "validation")
r = subprocess.run([validate, *folders, "--out", out, "--grid-study", "--quiet"], capture_output=True, text=True)
if r.returncode != 0:
    sys.exit(f"wcbsmpm-validate refused the documented writer's folders: {r.stderr.strip()}")
claims = json.load(open(os.path.join(out, "claims.json")))
study = json.load(open(os.path.join(out, "grid_study.json")))
if [c["id"] for c in claims["claims"]] != ["C1", "C2"] or len(study["peer_series"]) != 1:
    sys.exit("expected the claims C1, C2 and one studied series")
print("docs/run_format.md's writer: 3 folders accepted, claims C1 and C2, one series studied")
