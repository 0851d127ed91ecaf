#!/usr/bin/env python3
"""Compare `toricut info --json` with the reference counts in stats.json.

usage: scripts/compare-stats.py [--toricut PATH] [--meshes DIR] [--verbose]

For every file of DIR/{closed,boundary,broken} (default /work/shared/meshes)
runs the CLI (default $TORICUT, else build/toricut) and compares each field
that stats.json and the info JSON both define. Prints one row per file and a
final "N agree, M differ" line; exits 1 if any file differs.

Conventions that differ on purpose (the comparison maps them, it never hides a
difference):
  * stats.json's F and E count polygons of polygon files; toricut fan-
    triangulates, so its faces are compared with stats' T, and E, F and the
    per-component F only for files without n-gons (ngons == 0).
  * stats.json writes (2 - chi - b) / 2 even where it is not an integer (a
    non-orientable or non-manifold component); toricut reports such a genus as
    null ("undefined"), so a non-integer stats genus is expected as null.
"""
import argparse
import json
import os
import subprocess
import sys


def fields(stats, info):
    """(name, expected, actual) pairs for one file."""
    out = [
        ("raw_V", stats["raw_V"], info["input"]["fileVertices"]),
        ("raw_F", stats["raw_F"], info["input"]["fileFaces"]),
        ("V", stats["V"], info["vertices"]),
        ("T", stats["T"], info["faces"]),
        ("unreferenced_V", stats["unreferenced_V"], info["unreferencedVertices"]),
        ("degenerate_faces", stats["degenerate_faces"], info["degenerateFaces"]),
        ("duplicate_faces", stats["duplicate_faces"], info["duplicateFaces"]),
        ("components", stats["components"], info["componentCount"]),
        ("boundary_edges", stats["boundary_edges"], info["boundaryEdges"]),
        ("boundary_loops", stats["boundary_loops"], info["boundaryLoops"]),
        ("nonmanifold_edges", stats["nonmanifold_edges"], info["nonManifoldEdges"]["count"]),
        ("nonmanifold_vertices", stats["nonmanifold_vertices"], info["nonManifoldVertices"]["count"]),
        ("edge_manifold", stats["edge_manifold"], info["nonManifoldEdges"]["count"] == 0),
        ("vertex_manifold", stats["vertex_manifold"], info["nonManifoldVertices"]["count"] == 0),
        ("orientable", stats["orientable"], info["orientable"]),
        ("consistently_oriented", stats["consistently_oriented"], info["consistentlyOriented"]),
        ("chi", stats["chi"], info["euler"]),
        ("genus_total", genus(stats["genus_total"]), info["genus"]),
    ]
    if stats.get("ngons", 0) == 0:
        out.append(("E", stats["E"], info["edges"]))
        out.append(("F", stats["F"], info["faces"]))
    polygons = stats.get("ngons", 0) > 0
    expected = sorted(stats["per_component"], key=lambda c: (c["V"], c["F"]))
    actual = sorted(info["components"], key=lambda c: (c["vertices"], c["faces"]))
    out.append(("per_component (F V b chi g)",
                [(None if polygons else c["F"], c["V"], c["b"], c["chi"], genus(c["g"])) for c in expected],
                [(None if polygons else c["faces"], c["vertices"], c["boundaryLoops"], c["euler"], c["genus"])
                 for c in actual]))
    return out


def genus(g):
    """stats.json's genus, None where its formula gives no integer."""
    return int(g) if float(g).is_integer() else None


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    parser.add_argument("--toricut", default=os.environ.get("TORICUT", os.path.join(root, "build", "toricut")))
    parser.add_argument("--meshes", default="/work/shared/meshes")
    parser.add_argument("--verbose", action="store_true", help="print every compared field")
    args = parser.parse_args()

    with open(os.path.join(args.meshes, "stats.json")) as f:
        stats = {entry["file"]: entry for entry in json.load(f)}
    files = []
    for folder in ("closed", "boundary", "broken"):
        d = os.path.join(args.meshes, folder)
        files += sorted(folder + "/" + n for n in os.listdir(d) if os.path.isfile(os.path.join(d, n)))

    agree = differ = 0
    print(f"{'file':58} {'result':7} {'genus':>7} {'comp':>4} {'loops':>5}  differences")
    for rel in files:
        path = os.path.join(args.meshes, rel)
        run = subprocess.run([args.toricut, "info", path, "--json"], capture_output=True, text=True)
        try:
            info = json.loads(run.stdout)
        except json.JSONDecodeError:
            info = {"ok": False, "message": run.stderr.strip() or "no JSON output"}
        ref = stats.get(rel)
        if ref is None:
            diffs = ["not in stats.json"]
        elif not info.get("ok"):
            diffs = [f"info failed: {info.get('code')}: {info.get('message')}"]
        else:
            diffs = [f"{name} {exp}!={act}" for name, exp, act in fields(ref, info) if exp != act]
            if args.verbose:
                for name, exp, act in fields(ref, info):
                    print(f"    {name:22} stats {exp!s:30} toricut {act!s}")
        ok = not diffs
        agree += ok
        differ += not ok
        genus = info.get("genus") if info.get("ok") else "-"
        comps = info.get("componentCount", "-")
        loops = info.get("boundaryLoops", "-")
        print(f"{rel:58} {'agree' if ok else 'DIFFER':7} {genus!s:>7} {comps!s:>4} {loops!s:>5}  {'; '.join(diffs)}")
    print(f"{agree} agree, {differ} differ")
    return 1 if differ else 0


if __name__ == "__main__":
    sys.exit(main())
