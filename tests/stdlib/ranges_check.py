#!/usr/bin/env python3
"""Every standard program of stdlib/programs covers its section type's whole range on cart01:
each section at every corner of the parameter box where the requirements hold (and at the
range rules' points inside) is retargeted, its touches cast and its whole path simulated as
`weldc compile` does, and none fails. weldc lint's range rules do exactly that; this asserts
they ran for every program (a range-margin note each, naming how many sections) and found
nothing. Usage: ranges_check.py WELDC"""
import json
import pathlib
import re
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parents[2]


def main():
    weldc = sys.argv[1]
    programs = sorted(str(p.relative_to(ROOT)) for p in (ROOT / "stdlib/programs").glob("*.weld"))
    run = subprocess.run([weldc, "lint", "--stdlib", "stdlib", *programs, "stdlib/robots/cart01.weld", "--margins",
                          "--format=json"], cwd=ROOT, capture_output=True, text=True)
    log = json.loads(run.stdout)
    findings = [d for d in log["diagnostics"] if d["severity"] != "note"]
    assert run.returncode == 0 and not findings, f"the stdlib's ranges do not all compile on cart01: {findings}"
    covered = {}
    for d in log["diagnostics"]:
        m = re.search(r"on 'cart01' over its range \((\d+) sections\)", d["message"])
        if d["id"] == "range-margin" and m:
            covered[d["file"]] = int(m.group(1))
    missing = [p for p in programs if covered.get(p, 0) < 4]
    assert not missing, f"no range samples compiled for {missing}"
    print("; ".join(f"{pathlib.Path(p).stem}: {n} sections" for p, n in sorted(covered.items())))


if __name__ == "__main__":
    main()
