#!/usr/bin/env python3
"""Decompose every mesh in one or more folders with the native CLI and print a table.

usage: scripts/decompose-folder.py [--toricut build/toricut] [--timeout 900] FOLDER...

Columns: mesh, input triangles, genus, parts, certified, output / input triangles
(above 1 when the mesh had to be refined), seed source (seeds made round terminal
tunnels / round shortest loops, summed over components), border length / bounding-box
diagonal, total time (ms), and the warnings or the message for meshes that cannot be
decomposed (genus 0, non-manifold, ...). With --length-only, each mesh is decomposed
again with alpha = beta = 0 (eq. (1) reduced to edge length) and that border length
is shown too, with the ratio of the two.
Exit status 1 if a mesh of genus >= 1 was not certified.
"""
import argparse
import json
import os
import subprocess
import sys

EXTS = (".obj", ".off", ".ply", ".stl", ".gltf", ".glb")


def run(args, path, extra):
    try:
        proc = subprocess.run([args.toricut, "decompose", path, "--json", "-"] + extra, capture_output=True,
                              text=True, timeout=args.timeout)
        return json.loads(proc.stdout) if proc.stdout.strip() else {"ok": False, "message": proc.stderr.strip()}
    except subprocess.TimeoutExpired:
        return {"ok": False, "code": "timeout", "message": "no result within %.0f s" % args.timeout}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--toricut", default=os.path.join(os.path.dirname(__file__), "..", "build", "toricut"))
    ap.add_argument("--timeout", type=float, default=900)
    ap.add_argument("--length-only", action="store_true", help="also decompose with alpha = beta = 0")
    ap.add_argument("folders", nargs="+")
    args = ap.parse_args()
    files = []
    for folder in args.folders:
        for name in sorted(os.listdir(folder)):
            if name.lower().endswith(EXTS):
                files.append(os.path.join(folder, name))
    header = "| mesh | #tri | g | parts | certified | out/in tri | seeds T/L | border/diag |"
    if args.length_only:
        header += " border/diag (a=b=0) | ratio |"
    print(header + " t_total (ms) | note |")
    print("|---|---:|---:|---:|---|---:|---:|---:|" + ("---:|---:|" if args.length_only else "") + "---:|---|")
    bad = 0
    for path in files:
        label = os.path.join(os.path.basename(os.path.dirname(path)), os.path.basename(path))
        doc = run(args, path, [])
        if doc.get("ok"):
            cert = doc["certificate"]["ok"]
            note = "; ".join(doc.get("warnings", []))
            inputTris = doc["input"]["triangles"]
            outTris = len(doc["labels"])
            terminals = sum(c.get("seedSource", {}).get("terminals", 0) for c in doc["components"])
            loops = sum(c.get("seedSource", {}).get("loops", 0) for c in doc["components"])
            m = doc.get("measures", {})
            border = m.get("cutLength", 0) / m["bboxDiagonal"] if m.get("bboxDiagonal") else 0
            row = "| %s | %d | %d | %d | %s | %.2f | %d/%d | %.2f |" % (
                label, inputTris, doc["genus"], doc["numParts"], "yes" if cert else "NO", outTris / max(1, inputTris),
                terminals, loops, border)
            if args.length_only:
                ref = run(args, path, ["--alpha", "0", "--beta", "0"])
                rm = ref.get("measures", {}) if ref.get("ok") else {}
                refBorder = rm.get("cutLength", 0) / rm["bboxDiagonal"] if rm.get("bboxDiagonal") else 0
                row += " %s | %s |" % ("%.2f" % refBorder if refBorder else "-",
                                       "%.2f" % (border / refBorder) if refBorder else "-")
            print(row + " %.0f | %s |" % (doc["timings"]["total"], note))
            bad += 0 if cert else 1
        else:
            code = doc.get("code", "error")
            cols = 5 if args.length_only else 3
            print("| %s | | | | %s | %s | %s: %s |" % (label, "n/a" if code == "genus_zero" else "NO",
                                                       " | ".join([""] * (cols + 1)), code, doc.get("message", "")))
            # Genus 0 is a documented refusal; so are broken inputs (non-manifold, non-orientable, parse errors).
            bad += 1 if code in ("split_failed", "verify_failed", "timeout", "out_of_memory") else 0
        sys.stdout.flush()
    print("\n%d meshes, %d failures" % (len(files), bad))
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
