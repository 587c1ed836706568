#!/usr/bin/env python3
"""`osvp plan` of two builds side by side: for every public mesh x alpha, the old binary's plan and
then the new one's, interleaved so that a machine's drifting load falls on both alike.

Prints a Markdown table per alpha (median and max wall time end to end, median CPU time, the
median per-row ratio old / new) and checks that beta and the view count agree on every row.

Usage: plan_before_after.py OLD_OSVP NEW_OSVP [--meshes DIR] [--filter NAME,NAME] [--alphas 1-7]
                            [--rows FILE.tsv]
  OLD_OSVP, NEW_OSVP  the two `osvp` executables (e.g. a worktree of the old commit, built)
  --meshes DIR        the mesh cache of scripts/fetch-meshes.sh (default $OSVP_MESH_CACHE, else
                      ${XDG_CACHE_HOME:-$HOME/.cache}/osvp/meshes)
  --rows FILE         also write every row as TSV (appends)
Plans are written to a temporary folder that is removed at the end.
"""
import argparse
import json
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))


def mesh_names():
    names = []
    for table in ("meshes.tsv", "meshes-hard.tsv"):
        with open(os.path.join(HERE, table)) as f:
            for line in f.read().splitlines()[1:]:
                if line.strip():
                    names.append(line.split("\t")[0])
    return names


def plan(binary, mesh, alpha, out):
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.monotonic()
    p = subprocess.run([binary, "plan", mesh, "--alpha", str(alpha), "-o", out, "--json"],
                       capture_output=True, text=True)
    wall = time.monotonic() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    if p.returncode != 0:
        sys.exit(f"{binary} plan {mesh} --alpha {alpha} failed: {p.stderr.strip()}")
    j = json.loads(p.stdout)
    return {"wall": wall, "cpu": cpu, "beta": j["beta"], "views": len(j["views"]),
            "decided": j["beta_search"]["decided"]}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("old")
    ap.add_argument("new")
    cache = os.environ.get("OSVP_MESH_CACHE") or os.path.join(
        os.environ.get("XDG_CACHE_HOME") or os.path.expanduser("~/.cache"), "osvp", "meshes")
    ap.add_argument("--meshes", default=cache)
    ap.add_argument("--filter", default="")
    ap.add_argument("--alphas", default="1-7")
    ap.add_argument("--rows", default="")
    args = ap.parse_args()
    lo, hi = (int(x) for x in args.alphas.split("-"))
    wanted = set(args.filter.split(",")) if args.filter else None
    files = {os.path.splitext(f)[0]: os.path.join(args.meshes, f) for f in os.listdir(args.meshes)}
    rows = []
    with tempfile.TemporaryDirectory(prefix="osvp-before-after-") as tmp:
        for name in mesh_names():
            if wanted and name not in wanted:
                continue
            if name not in files:
                sys.exit(f"{args.meshes}: no mesh {name} (run scripts/fetch-meshes.sh)")
            for alpha in range(lo, hi + 1):
                old = plan(args.old, files[name], alpha, os.path.join(tmp, f"old-{name}-{alpha}"))
                new = plan(args.new, files[name], alpha, os.path.join(tmp, f"new-{name}-{alpha}"))
                rows.append((name, alpha, old, new))
                if args.rows:
                    with open(args.rows, "a") as f:
                        f.write("\t".join(str(x) for x in (
                            name, alpha, old["wall"], old["cpu"], old["beta"], old["views"],
                            new["wall"], new["cpu"], new["beta"], new["views"])) + "\n")
    differ = [(n, a) for n, a, o, w in rows if (o["beta"], o["views"]) != (w["beta"], w["views"])]
    print(f"{len(rows)} rows; beta and view count equal on {len(rows) - len(differ)}")
    for n, a in differ:
        print(f"  differ: {n} alpha {a}")
    print("\n| alpha | objects | old median s | old max s | new median s | new max s | "
          "old cpu median s | new cpu median s | median ratio old/new |")
    print("|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    groups = [(str(a), [r for r in rows if r[1] == a]) for a in range(lo, hi + 1)]
    groups.append(("all", rows))
    for label, group in groups:
        if not group:
            continue
        old_wall = [r[2]["wall"] for r in group]
        new_wall = [r[3]["wall"] for r in group]
        worst_old = group[old_wall.index(max(old_wall))][0]
        worst_new = group[new_wall.index(max(new_wall))][0]
        print(f"| {label} | {len(group)} | {statistics.median(old_wall):.3f} | "
              f"{max(old_wall):.3f} ({worst_old}) | {statistics.median(new_wall):.3f} | "
              f"{max(new_wall):.3f} ({worst_new}) | "
              f"{statistics.median(r[2]['cpu'] for r in group):.3f} | "
              f"{statistics.median(r[3]['cpu'] for r in group):.3f} | "
              f"{statistics.median(r[2]['wall'] / r[3]['wall'] for r in group):.2f} |")
    total_old = sum(r[2]["wall"] for r in rows)
    total_new = sum(r[3]["wall"] for r in rows)
    print(f"\ntotal wall {total_old:.1f} s -> {total_new:.1f} s; rows within 1 s: "
          f"{sum(r[2]['wall'] <= 1 for r in rows)} -> {sum(r[3]['wall'] <= 1 for r in rows)} "
          f"of {len(rows)}")
    return 1 if differ else 0


if __name__ == "__main__":
    sys.exit(main())
