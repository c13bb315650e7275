#!/usr/bin/env python3
"""weldc lint's SARIF, read back and validated by Microsoft's own SARIF validator
(@microsoft/sarif-multitool's Sarif.Multitool, called directly, with SARIF's rules and GitHub code
scanning's): usage  sarif_check.py WELDC SARIF_MULTITOOL.

Lints the lint cases (findings of every rule, related locations), a reference job with the
margins' notes, and the standard library (none), checks the log's shape as docs/lint.md promises it, then runs `sarif-multitool validate`
on each log and fails on any error or warning it reports."""
import json
import os
import pathlib
import subprocess
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parent.parent.parent


def lint(weldc, files, expect_code):
    run = subprocess.run([weldc, "lint", "--format=sarif", "--stdlib", "stdlib", *files], cwd=ROOT,
                         capture_output=True, text=True)
    if run.returncode != expect_code:
        sys.exit(f"weldc lint {' '.join(files)}: exit {run.returncode}, expected {expect_code}\n{run.stderr}")
    return run.stdout


def check_shape(log, want_rules):
    assert log["version"] == "2.1.0", log["version"]
    assert len(log["runs"]) == 1
    driver = log["runs"][0]["tool"]["driver"]
    assert driver["name"] == "weldc"
    rules = {r["id"]: r for r in driver["rules"]}
    for rule in want_rules:
        assert rule in rules, f"rule {rule} not described"
        assert rules[rule]["shortDescription"]["text"]
    # What GitHub code scanning requires of every rule; a help URI only where the docs are
    # published (WELDC_DOCS_URL), never a path into a build tree.
    for r in driver["rules"]:
        assert r["fullDescription"]["text"] and r["help"]["text"] and r["help"]["markdown"], r["id"]
        assert "helpUri" not in r or r["helpUri"].startswith("http"), r["helpUri"]
    run = log["runs"][0]
    assert run["originalUriBaseIds"]["%SRCROOT%"]["uri"].startswith("file:///")
    if (ROOT / ".git").exists():
        provenance = run["versionControlProvenance"][0]
        assert provenance["mappedTo"]["uriBaseId"] == "%SRCROOT%" and len(provenance["revisionId"]) == 40, provenance
    for result in log["runs"][0]["results"]:
        rule = driver["rules"][result["ruleIndex"]]
        assert rule["id"] == result["ruleId"], (rule["id"], result["ruleId"])
        assert result["level"] in ("error", "warning", "note")
        region = result["locations"][0]["physicalLocation"]["region"]
        assert region["startLine"] >= 1 and region["startColumn"] >= 1
        # The repository's files relative to %SRCROOT% (the folder lint ran in), as a code host
        # finds them in its checkout.
        where = result["locations"][0]["physicalLocation"]["artifactLocation"]
        assert where.get("uriBaseId") == "%SRCROOT%" and not where["uri"].startswith("/"), where
    return log["runs"][0]["results"]


def validate(tool, log_text, name):
    with tempfile.TemporaryDirectory() as tmp:
        log_path = pathlib.Path(tmp) / f"{name}.sarif"
        log_path.write_text(log_text)
        out = pathlib.Path(tmp) / "validation.sarif"
        env = dict(os.environ, DOTNET_SYSTEM_GLOBALIZATION_INVARIANT="1")
        # SARIF's own rules and GitHub code scanning's (what a code host accepts).
        run = subprocess.run([tool, "validate", str(log_path), "-o", str(out), "--quiet", "--rule-kind", "Sarif;Gh"],
                             capture_output=True, text=True, env=env, timeout=600)
        if run.returncode != 0 or not out.exists():
            sys.exit(f"Sarif.Multitool validate {name}: exit {run.returncode}\n{run.stdout}\n{run.stderr}")
        found = json.loads(out.read_text())["runs"][0].get("results", [])
        log = json.loads(log_text)
        # The one warning a log may carry: no informationUri, where weldc's docs are published
        # nowhere (WELDC_DOCS_URL not set): a path into a build tree would help nobody.
        unpublished = "informationUri" not in log["runs"][0]["tool"]["driver"]
        return [f"{name}: {r['ruleId']}: {json.dumps(r['message'])}" for r in found
                if r.get("level", "warning") in ("error", "warning") and not (unpublished and r["ruleId"] == "SARIF2005")]


def valid(tool, log_text, name):
    problems = validate(tool, log_text, name)
    for p in problems:
        print(p, file=sys.stderr)
    if problems:
        sys.exit(f"{name}: the SARIF validator found {len(problems)} problem(s)")


def main():
    weldc, tool = sys.argv[1], sys.argv[2]
    cases = sorted(str(p.relative_to(ROOT)) for p in (ROOT / "tests/cases/lint").glob("*.weld"))
    every_rule = ["unused-point", "unused-condition", "untaught", "arc-on-air-move", "weld-without-touch",
                  "degenerate-arc", "speed", "wrist-swing", "lint-allow", "range-reach", "range-limit",
                  "range-singular", "range-touch", "range-path"]
    found = lint(weldc, cases, 1)
    results = check_shape(json.loads(found), every_rule)
    seen = {r["ruleId"] for r in results}
    missing = set(every_rule) - seen
    assert not missing, f"no finding of {missing} in the lint cases"
    assert any("relatedLocations" in r for r in results), "no related location"
    valid(tool, found, "cases")
    # The validator validates: a result without its message (required) is caught.
    broken = json.loads(found)
    del broken["runs"][0]["results"][-1]["message"]
    assert validate(tool, json.dumps(broken), "broken"), "the SARIF validator let a result without a message pass"
    # A reference job's findings, and the notes of --margins (level "note").
    job = lint(weldc, ["stdlib/programs/vertical_fillet.weld", "tests/cases/lint/lib/pendant.job", "--robots", "cart01",
                       "--margins"], 1)
    job_results = check_shape(json.loads(job), ["range-margin", "speed"])
    assert any(r["level"] == "note" and r["ruleId"] == "range-margin" for r in job_results), "no range-margin note"
    assert any(r["locations"][0]["physicalLocation"]["artifactLocation"]["uri"].endswith("pendant.job")
               for r in job_results), "no finding in the job"
    valid(tool, job, "job")
    stdlib = sorted(str(p.relative_to(ROOT)) for p in (ROOT / "stdlib/programs").glob("*.weld"))
    clean = lint(weldc, stdlib, 0)
    assert check_shape(json.loads(clean), every_rule) == [], "the standard library does not lint clean"
    valid(tool, clean, "stdlib")
    # --sarif-root: the files named relative to the folder given.
    rooted = json.loads(subprocess.run([weldc, "lint", "--format=sarif", "--sarif-root", "tests", "--stdlib", "stdlib",
                                        *cases], cwd=ROOT, capture_output=True, text=True).stdout)
    first = rooted["runs"][0]["results"][0]["locations"][0]["physicalLocation"]["artifactLocation"]
    assert first["uri"].startswith("cases/lint/") and first["uriBaseId"] == "%SRCROOT%", first
    assert rooted["runs"][0]["originalUriBaseIds"]["%SRCROOT%"]["uri"] == (ROOT / "tests").as_uri() + "/"
    assert "versionControlProvenance" not in rooted["runs"][0], "tests/ is not the top of a repository"
    print(f"SARIF of {len(results)} findings, of a job's {len(job_results)} and of the clean stdlib: valid")


if __name__ == "__main__":
    main()
