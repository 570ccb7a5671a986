#!/usr/bin/env python3
"""Our validator against VAL on the corpus reference plans and two mutations of each.

Used by bench/val_agreement.sh. VAL reads only its own plan dialect, so every plan is
first read by our validator (its --json report lists the steps), then written in VAL's
dialect (`t: (action args) [d]`, times printed exactly as read, steps naming a process
or an event of the domain left out) and both validators read that same file:

  as-written  the plan's own times
  shifted     every step 0.001 s later (acting just after an instant instead of at it)
  spread      steps that share a timestamp spread 0.001 s apart, in their order
              (how ENHSP/Nyx plans become VAL plans); only where some steps share one

VAL is run as `validate-val DOMAIN PROBLEM PLAN` (../shared/peers/val, `-t 0.001`), and
its verdict is read from its text ("Plan valid", "Plan failed to execute", "Goal not
satisfied", "Bad plan", ...), not its exit code (VAL-NOTES.md). Ours is run with its
defaults (VAL's reading, exact comparisons) and once more with --val-slack, VAL's fixed
1e-4 comparison slack, to tell where VAL's verdict rests on that slack.
"""
import argparse
import json
import os
import re
import subprocess
import sys
import tempfile
from concurrent.futures import ThreadPoolExecutor

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from validate_corpus import listed_plans, plan_task  # noqa: E402


def run(cmd, timeout):
    try:
        p = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout)
        return p.returncode, p.stdout + p.stderr
    except subprocess.TimeoutExpired:
        return 124, ""


def ours(exe, task, plan, timeout, extra=()):
    """(verdict, report) of our validator."""
    fd, jpath = tempfile.mkstemp(suffix=".json")
    os.close(fd)
    code, _ = run(["timeout", str(timeout), exe, task[0], task[1], plan, "--json", jpath, *extra],
                  timeout + 5)
    report = {}
    if code in (0, 7) and os.path.getsize(jpath) > 0:
        report = json.load(open(jpath))
    os.unlink(jpath)
    return {0: "valid", 7: "invalid", 3: "bad-input", 124: "timeout"}.get(code, f"exit-{code}"), report


def val(exe, task, plan, timeout):
    code, text = run(["timeout", str(timeout), exe, task[0], task[1], plan], timeout + 5)
    if code == 124:
        return "timeout"
    if "Plan valid" in text:
        return "valid"
    if "validator failed" in text:
        return "failed"
    if "Bad plan" in text or "Bad operator" in text:
        return "bad-plan"
    if "Plan failed" in text or "Goal not satisfied" in text or "Plan invalid" in text:
        return "invalid"
    return f"crash-{code}" if code not in (0, 1) else "unknown"


def happenings_of_nature(domain):
    text = open(domain, errors="replace").read().lower()
    return set(re.findall(r"\(:(?:process|event)\s+([^\s()]+)", text))


def render(steps, path):
    with open(path, "w") as f:
        for s in steps:
            d = f" [{s['duration']!r}]" if s.get("duration") is not None else ""
            f.write(f"{s['time']!r}: ({s['action']}){d}\n")


def mutations(steps):
    out = [("as-written", steps)]
    out.append(("shifted", [dict(s, time=round(s["time"] + 0.001, 9)) for s in steps]))
    times = [s["time"] for s in steps]
    if len(set(times)) < len(times):
        spread, last = [], None
        for s in sorted(steps, key=lambda s: s["time"]):  # stable: keeps the order within a time
            t = s["time"] if last is None or s["time"] > last + 1e-9 else round(last + 0.001, 9)
            spread.append(dict(s, time=t))
            last = t
        out.append(("spread", spread))
    return out


def check_one(args, name, plan):
    task = plan_task(args.benchmarks, name, plan)
    if task is None:
        return []
    verdict, report = ours(args.validate, task, os.path.join(args.benchmarks, name, plan), args.timeout)
    if not report.get("steps"):
        return [{"plan": f"{name}/{plan}", "variant": "-", "val": "-", "ours": verdict, "slack": "-",
                 "why": "our validator could not read the plan or the task"}]
    skip = happenings_of_nature(task[0])
    steps = [s for s in report["steps"] if s["action"].split(" ")[0] not in skip]
    rows = []
    for variant, st in mutations(steps):
        fd, path = tempfile.mkstemp(suffix=".plan")
        os.close(fd)
        render(st, path)
        v = val(args.val, task, path, args.timeout)
        o, rep = ours(args.validate, task, path, args.timeout)
        s = ours(args.validate, task, path, args.timeout, ["--val-slack"])[0] if o != v else "-"
        fv = rep.get("first_violation") or {}
        why = f"{fv.get('kind')} @{fv.get('time', 0):.6g}: {fv.get('detail') or fv.get('what', '')}" if fv else ""
        rows.append({"plan": f"{name}/{plan}", "variant": variant, "val": v, "ours": o, "slack": s, "why": why})
        os.unlink(path)
    return rows


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("validate")
    ap.add_argument("val")
    ap.add_argument("benchmarks")
    ap.add_argument("--timeout", type=int, default=20)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--only", default="", help="regex on the plan path")
    a = ap.parse_args()
    work = []
    for name in sorted(os.listdir(a.benchmarks)):
        if os.path.exists(os.path.join(a.benchmarks, name, "SOURCE.md")):
            work += [(name, p) for p in listed_plans(os.path.join(a.benchmarks, name))
                     if re.search(a.only, f"{name}/{p}")]
    with ThreadPoolExecutor(max_workers=a.jobs) as pool:
        rows = [r for rs in pool.map(lambda w: check_one(a, *w), work) for r in rs]
    print(f"{'plan':<66} {'variant':<10} {'VAL':<9} {'ours':<9} {'slack':<8} first violation (ours)")
    counts = {}
    for r in rows:
        decided = r["val"] in ("valid", "invalid")
        tag = ("agree" if r["val"] == r["ours"] else
               "VAL-undecided" if not decided else
               "VAL-valid-ours-invalid" if r["val"] == "valid" else "VAL-invalid-ours-valid")
        # Does VAL's fixed 1e-4 slack explain VAL's verdict? (VAL-NOTES.md)
        if tag == "VAL-valid-ours-invalid" and r["slack"] == "valid":
            tag += " (valid with --val-slack)"
        if tag == "VAL-invalid-ours-valid" and r["slack"] == "invalid":
            tag += " (invalid with --val-slack)"
        counts[tag] = counts.get(tag, 0) + 1
        mark = "" if tag == "agree" else f"[{tag}] "
        print(f"{r['plan'][:66]:<66} {r['variant']:<10} {r['val']:<9} {r['ours']:<9} {r['slack']:<8} "
              f"{mark}{r['why'][:120]}")
    print()
    print(f"plans x variants: {len(rows)}; " + "; ".join(f"{k}: {v}" for k, v in sorted(counts.items())))
    return 0


if __name__ == "__main__":
    sys.exit(main())
