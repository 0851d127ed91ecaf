#!/usr/bin/env python3
"""Decompose every mesh in one or more folders with the native CLI and print a table.

usage: scripts/decompose-folder.py [--toricut build/toricut] [--timeout 900] FOLDER...

Columns: mesh, triangles, genus, parts, certified, total time (ms), and the
message for meshes that cannot be decomposed (genus 0, non-manifold, ...).
Exit status 1 if a mesh of genus >= 1 was not certified.
"""
import argparse
import json
import os
import subprocess
import sys

EXTS = (".obj", ".off", ".ply", ".stl", ".gltf", ".glb")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--toricut", default=os.path.join(os.path.dirname(__file__), "..", "build", "toricut"))
    ap.add_argument("--timeout", type=float, default=900)
    ap.add_argument("folders", nargs="+")
    args = ap.parse_args()
    files = []
    for folder in args.folders:
        for name in sorted(os.listdir(folder)):
            if name.lower().endswith(EXTS):
                files.append(os.path.join(folder, name))
    print("| mesh | #tri | g | parts | certified | t_total (ms) | note |")
    print("|---|---:|---:|---:|---|---:|---|")
    bad = 0
    for path in files:
        label = os.path.join(os.path.basename(os.path.dirname(path)), os.path.basename(path))
        try:
            run = subprocess.run([args.toricut, "decompose", path, "--json", "-"], capture_output=True, text=True,
                                 timeout=args.timeout)
            doc = json.loads(run.stdout) if run.stdout.strip() else {"ok": False, "message": run.stderr.strip()}
        except subprocess.TimeoutExpired:
            doc = {"ok": False, "code": "timeout", "message": "no result within %.0f s" % args.timeout}
        if doc.get("ok"):
            cert = doc["certificate"]["ok"]
            note = "; ".join(doc.get("warnings", []))
            # Labels refer to the refined mesh when the input had to be subdivided: count input triangles.
            triangles = len(doc["labels"]) // (4 ** doc.get("refinementLevels", 0))
            print("| %s | %d | %d | %d | %s | %.0f | %s |" % (label, triangles, doc["genus"], doc["numParts"],
                                                           "yes" if cert else "NO", doc["timings"]["total"], note))
            bad += 0 if cert else 1
        else:
            code = doc.get("code", "error")
            print("| %s | | | | %s | | %s: %s |" % (label, "n/a" if code == "genus_zero" else "NO", code,
                                                   doc.get("message", "")))
            # Genus 0 is a documented refusal; so are broken inputs (non-manifold, non-orientable, parse errors).
            bad += 1 if code in ("split_failed", "verify_failed", "timeout", "out_of_memory") else 0
    print("\n%d meshes, %d failures" % (len(files), bad))
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
