#!/usr/bin/env python3
"""Runs docs/authoring.md as a user would: in an empty folder, writes each ```weld file=PATH
block to PATH and runs each `$ ` line of the ```console blocks with bash, in order, with weldc
on the PATH; the lines shown after a command are its output (stdout, then stderr) and an
`[exit N]` line its exit status (0 when there is none). At the end, the library folder holds the
standard library's own files of the type the page writes.
Usage: walkthrough_check.py WELDC [DOC]"""
import os
import pathlib
import re
import subprocess
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parents[2]


def blocks(text):
    """(info, body) of each fenced block, in order."""
    return re.findall(r"^```([^\n]*)\n(.*?)^```$", text, flags=re.M | re.S)


def commands(body):
    """(command, expected output lines, expected exit status) of a console block."""
    out = []
    for line in body.splitlines():
        if line.startswith("$ "):
            out.append([line[2:], [], 0])
        elif m := re.fullmatch(r"\[exit (\d+)\]", line):
            out[-1][2] = int(m.group(1))
        else:
            out[-1][1].append(line)
    return out


def main():
    weldc = pathlib.Path(sys.argv[1]).resolve()
    doc = pathlib.Path(sys.argv[2]) if len(sys.argv) > 2 else ROOT / "docs/authoring.md"
    env = dict(os.environ, PATH=f"{weldc.parent}{os.pathsep}{os.environ['PATH']}")
    env.pop("WELDC_STDLIB", None)
    ran, written = 0, []
    with tempfile.TemporaryDirectory() as work:
        work = pathlib.Path(work)
        for info, body in blocks(doc.read_text()):
            if m := re.fullmatch(r"weld file=(\S+)", info):
                path = work / m.group(1)
                path.parent.mkdir(parents=True, exist_ok=True)
                path.write_text(body)
                written.append(m.group(1))
            elif info == "console":
                for command, want, status in commands(body):
                    if m := re.fullmatch(r"export (\w+)=(\S+)", command):
                        env[m.group(1)] = m.group(2)
                        continue
                    run = subprocess.run(["bash", "-c", command], cwd=work, env=env, capture_output=True, text=True)
                    got = (run.stdout + run.stderr).splitlines()
                    assert got == want and run.returncode == status, (
                        f"{doc.name}: `{command}` exited {run.returncode} (the page says {status}) and printed:\n"
                        + "\n".join(got) + "\n--- the page shows:\n" + "\n".join(want))
                    ran += 1
        # The type the page writes is the standard library's: the same files, byte for byte.
        for rel in written:
            if not rel.startswith("mylib/"):
                continue
            mine, stdlib = (work / rel).read_text(), (ROOT / "stdlib" / rel[len("mylib/"):]).read_text()
            assert mine == stdlib, f"{rel} is not stdlib/{rel[len('mylib/'):]} at the end of the page"
    assert ran >= 10, f"only {ran} commands ran: is the page still in the form this test reads?"
    print(f"{doc.name}: {ran} commands and {len(written)} files as the page shows them")


if __name__ == "__main__":
    main()
