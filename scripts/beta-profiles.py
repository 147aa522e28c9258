#!/usr/bin/env python3
"""Known against hidden betas when the true betas are drawn from the agent's own prior.

`hublab experiment SCENARIO --hide-betas ...` measures one world: the scenario's own
betas, hidden among candidates. An agent whose prior over the betas is uniform is
Bayes-optimal only on average over *every* profile of true betas that prior allows,
so that average (and where the loss sits within it) says whether a gap comes from
the planner or from the one world measured. This script runs, for every profile of
the candidates (each teacher's true beta one of them), the experiment with the betas
known and with them hidden among the candidates, on the same tasks and seeds
(`-t prior:N`, master seed SEED + profile index), and prints the paired differences
grouped by how many teachers are informative (beta >= --informative). With
--distinct the agent's prior is prior.betas "distinct" (no two teachers alike), so
only the profiles of distinct betas are run; each keeps its index (folder and seed)
from the full enumeration, so its known experiment is the independent run's.

Usage: scripts/beta-profiles.py SCENARIO --candidates 0 0.01 1 50 [--tasks 3] [--steps N]
         [--policy ats-posterior ...] [--seed 100] [--distinct] [--out DIR] [--hublab PATH]
Every profile's two experiments go to DIR/profile-NN-{known,hidden}; a folder that
holds a summary.json is kept, so an interrupted run resumes where it stopped (each
experiment itself also resumes its episodes). Prints a Markdown table; writes it
and the per-task rows (JSON) to DIR too.
"""
import argparse
import itertools
import json
import math
import os
import subprocess
import sys


def run(cmd):
    result = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if result.returncode != 0:
        sys.exit("beta-profiles: " + " ".join(cmd) + " failed:\n" + result.stderr)
    return result.stdout


def paired(rows, policy, base="known"):
    """Mean of the base, mean hidden, mean and standard error of hidden - base over tasks. The base
    is the known-beta reference, or ("independent") the same policy under the independent prior."""
    of = (lambda r: r["known"]) if base == "known" else (lambda r: r["independent"][policy])
    d = [r["hidden"][policy] - of(r) for r in rows]
    n = len(d)
    mean = sum(d) / n
    se = math.sqrt(sum((x - mean) ** 2 for x in d) / (n - 1) / n) if n > 1 else float("nan")
    return sum(of(r) for r in rows) / n, sum(r["hidden"][policy] for r in rows) / n, mean, se


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("scenario", help="preset name or scenario file")
    ap.add_argument("--candidates", type=float, nargs="+", required=True, help="every teacher's candidate betas")
    ap.add_argument("--tasks", type=int, default=3, help="tasks drawn from the prior per profile (default 3)")
    ap.add_argument("--policy", nargs="+", default=["ats-posterior"],
                    help="policies run with the betas hidden; the first is also run with them known (the reference)")
    ap.add_argument("--steps", type=int, default=0, help="steps per episode (default: the scenario's)")
    ap.add_argument("--seed", type=int, default=100, help="master seed of profile 0 (profile n: SEED + n)")
    ap.add_argument("--informative", type=float, default=1.0, help="a teacher is informative when its beta is at least this")
    ap.add_argument("--distinct", action="store_true",
                    help='the hidden betas\' prior is prior.betas "distinct": only profiles with no two teachers alike')
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    ap.add_argument("--out", default="results/beta-profiles")
    ap.add_argument("--hublab", default=os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "build", "native", "native", "hublab"))
    a = ap.parse_args()
    if a.tasks < 2:
        ap.error("--tasks: at least 2 (a standard error needs two tasks per profile group)")
    if len(set(a.candidates)) != len(a.candidates) or any(not math.isfinite(c) or c < 0 for c in a.candidates):
        ap.error("--candidates: distinct finite betas >= 0")

    base = json.loads(run([a.hublab, "show", a.scenario]))
    teachers = base["teachers"]
    profiles = [(n, p) for n, p in enumerate(itertools.product(a.candidates, repeat=len(teachers)))
                if not a.distinct or len(set(p)) == len(p)]
    if not profiles:
        ap.error("--distinct: %d teachers cannot have distinct betas among %d candidates" % (len(teachers), len(a.candidates)))
    os.makedirs(a.out, exist_ok=True)
    reference = a.policy[0]
    rows = []
    for done, (n, profile) in enumerate(profiles):
        results = {}
        for condition in ("known", "hidden"):
            scenario = json.loads(json.dumps(base))
            scenario["name"] = "%s-profile-%02d-%s" % (base["name"], n, condition)
            for teacher, beta in zip(scenario["teachers"], profile):
                teacher["beta"] = beta
                teacher.pop("beta_candidates", None)
                teacher.pop("beta_prior", None)
                if condition == "hidden":
                    teacher["beta_candidates"] = a.candidates
            scenario.setdefault("prior", {}).pop("betas", None)
            label = condition
            if condition == "hidden" and a.distinct:
                scenario["prior"]["betas"] = "distinct"
                label = "hidden-distinct"  # beside the independent run's folders, sharing the known one
                scenario["name"] += "-distinct"
            folder = os.path.join(a.out, "profile-%02d-%s" % (n, label))
            summary = os.path.join(folder, "summary.json")
            if not os.path.exists(summary):
                path = os.path.join(a.out, scenario["name"] + ".json")
                with open(path, "w") as f:
                    json.dump(scenario, f)
                policies = [reference] if condition == "known" else a.policy
                cmd = [a.hublab, "experiment", path, "-t", "prior:%d" % a.tasks, "-r", "1", "-s", str(a.seed + n),
                       "-j", str(a.jobs), "-q", "-o", folder, "--resume"]
                for p in policies:
                    cmd += ["-p", p]
                if a.steps:
                    cmd += ["-n", str(a.steps)]
                run(cmd)
            with open(summary) as f:
                results[condition] = json.load(f)["policies"]
        print("profile %d/%d done: betas %s" % (done + 1, len(profiles), list(profile)), file=sys.stderr)
        # Under --distinct, the independent prior's run of this profile when one was made (same tasks, seeds).
        independent = os.path.join(a.out, "profile-%02d-hidden" % n, "summary.json")
        if a.distinct and os.path.exists(independent):
            with open(independent) as f:
                results["independent"] = json.load(f)["policies"]
        known = results["known"][reference]["task_discounted_return"]
        for task, value in known.items():
            row = {"profile": list(profile), "task": task, "known": value,
                   "hidden": {p: results["hidden"][p]["task_discounted_return"][task] for p in a.policy},
                   "informative": sum(1 for b in profile if b >= a.informative)}
            if "independent" in results and all(p in results["independent"] for p in a.policy):
                row["independent"] = {p: results["independent"][p]["task_discounted_return"][task] for p in a.policy}
            rows.append(row)

    lines = ["Discounted return with the betas known (%s) and hidden among %s%s, %d tasks per profile; "
             "hidden - known paired by task, +- its SE." % (reference, a.candidates, " (no two teachers alike)" if a.distinct else "", a.tasks), "",
             "| true betas | tasks | known | " + " | ".join("%s hidden (share), paired" % p for p in a.policy) + " |",
             "|---|---|---|" + "---|" * len(a.policy)]
    groups = [("every profile (the agent's prior)", rows)]
    for c in range(len(teachers) + 1):
        groups.append(("%d informative teacher%s" % (c, "" if c == 1 else "s"), [r for r in rows if r["informative"] == c]))
    for label, sel in groups:
        if len(sel) < 2:
            continue
        cells = []
        for p in a.policy:
            known, hidden, mean, se = paired(sel, p)
            cells.append("%.1f (%.3f), %+.1f +- %.1f" % (hidden, hidden / known if known else float("nan"), mean, se))
        lines.append("| %s | %d | %.1f | %s |" % (label, len(sel), paired(sel, reference)[0], " | ".join(cells)))
    if a.distinct and all("independent" in r for r in rows):
        lines += ["", "The same policies under the independent prior (each profile's profile-NN-hidden run) against the "
                  "distinct one; distinct - independent paired by task, +- its SE.", "",
                  "| true betas | tasks | " + " | ".join("%s independent, distinct, paired" % p for p in a.policy) + " |",
                  "|---|---|" + "---|" * len(a.policy)]
        for label, sel in groups:
            if len(sel) < 2:
                continue
            cells = ["%.1f, %.1f, %+.1f +- %.1f" % paired(sel, p, "independent") for p in a.policy]
            lines.append("| %s | %d | %s |" % (label, len(sel), " | ".join(cells)))
    table = "\n".join(lines) + "\n"
    with open(os.path.join(a.out, "table.md"), "w") as f:
        f.write(table)
    with open(os.path.join(a.out, "tasks.json"), "w") as f:
        json.dump(rows, f, indent=1)
    sys.stdout.write(table)


if __name__ == "__main__":
    main()
