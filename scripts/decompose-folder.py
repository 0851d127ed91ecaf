#!/usr/bin/env python3
"""Decompose every mesh in one or more folders with the native CLI and print a table.

usage: scripts/decompose-folder.py [--toricut build/toricut] [--timeout 900] [--alpha A] [--beta B]
                                   [--length-only] [--min-genus G] FOLDER_OR_FILE...

Columns: mesh, input triangles, genus, parts, certified, output / input triangles
(above 1 when the mesh had to be refined), seed source (seeds made round terminal
tunnels / round shortest loops, summed over components), border length / bounding-box
diagonal, total time (ms), and the warnings or the message for meshes that cannot be
decomposed (genus 0, non-manifold, ...). With --length-only, each mesh is decomposed
again with alpha = beta = 0 (eq. (1) reduced to edge length) and that border length
is shown too, with the ratio of the two.

Border placement (issue 18, docs/algorithm.md §6.8), computed here from the result JSON
(labels, `terminalVertices`, and the mesh, which --include-mesh makes toricut write)
independently of the core, which reports the same figures in `measures`:
  balance   for every border edge between parts A and B, dA and dB are the edge-graph
            (Dijkstra, edge lengths) distances from the edge's midpoint to the terminal
            loop inside A and inside B; balance = length-weighted mean of min/max
            (1: borders midway between tunnels, 0: hugging one);
  area      largest part area / mean part area;
  crease    fraction of the border length on concave creases (the surface, oriented
            consistently and outward, turns inward by more than 20 degrees there).
The last line gives the means over the certified meshes shown (--min-genus G: only
meshes of genus >= G are shown).
Exit status 1 if a mesh of genus >= 1 was not certified.
"""
import argparse
import heapq
import json
import math
import os
import subprocess
import sys

EXTS = (".obj", ".off", ".ply", ".stl", ".gltf", ".glb")


CREASE_DEGREES = 20.0


def sub(a, b):
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def crossp(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def dotp(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def border_measures(doc):
    """Balance, border length, largest/mean part area, concave-crease fraction (see the docstring)."""
    pos = doc["mesh"]["positions"]
    tri = doc["mesh"]["triangles"]
    labels = doc["labels"]
    P = [(pos[3 * i], pos[3 * i + 1], pos[3 * i + 2]) for i in range(len(pos) // 3)]
    F = [(tri[3 * i], tri[3 * i + 1], tri[3 * i + 2]) for i in range(len(tri) // 3)]
    kept = [f for f in range(len(F)) if labels[f] != -2]
    edge_faces = {}
    for f in kept:
        a, b, c = F[f]
        for u, v in ((a, b), (b, c), (c, a)):
            edge_faces.setdefault((min(u, v), max(u, v)), []).append(f)

    def length(e):
        d = sub(P[e[0]], P[e[1]])
        return math.sqrt(dotp(d, d))

    # Orientation: consistent per face component, then outward by enclosed volume.
    def runs(f, a, b):
        x, y, z = F[f]
        return 1 if (x, y) == (a, b) or (y, z) == (a, b) or (z, x) == (a, b) else -1

    face_edges = {}
    for e, fs in edge_faces.items():
        if len(fs) == 2:
            for f in fs:
                face_edges.setdefault(f, []).append(e)
    sigma = {}
    for root in kept:
        if root in sigma:
            continue
        sigma[root] = 1
        comp = [root]
        q = 0
        while q < len(comp):
            f = comp[q]
            q += 1
            for e in face_edges.get(f, []):
                g = edge_faces[e][1] if edge_faces[e][0] == f else edge_faces[e][0]
                if g not in sigma:
                    sigma[g] = -runs(f, e[0], e[1]) * sigma[f] * runs(g, e[0], e[1])
                    comp.append(g)
        vol = sum(sigma[f] * dotp(P[F[f][0]], crossp(P[F[f][1]], P[F[f][2]])) for f in comp)
        if vol < 0:
            for f in comp:
                sigma[f] = -sigma[f]

    def unit_normal(f):
        a, b, c = F[f]
        n = crossp(sub(P[b], P[a]), sub(P[c], P[a]))
        ln = math.sqrt(dotp(n, n)) or 1.0
        return (sigma[f] * n[0] / ln, sigma[f] * n[1] / ln, sigma[f] * n[2] / ln)

    area = {}
    for f in kept:
        if labels[f] >= 0:
            a, b, c = F[f]
            n = crossp(sub(P[b], P[a]), sub(P[c], P[a]))
            area[labels[f]] = area.get(labels[f], 0.0) + 0.5 * math.sqrt(dotp(n, n))
    area_ratio = max(area.values()) / (sum(area.values()) / len(area)) if area else 0.0

    border = []
    total = crease = 0.0
    cos_limit = math.cos(math.radians(CREASE_DEGREES))
    for e, fs in edge_faces.items():
        if len(fs) != 2 or labels[fs[0]] < 0 or labels[fs[1]] < 0 or labels[fs[0]] == labels[fs[1]]:
            continue
        border.append(e)
        l = length(e)
        total += l
        n0, n1 = unit_normal(fs[0]), unit_normal(fs[1])
        w = [v for v in F[fs[1]] if v not in e][0]
        if dotp(n0, sub(P[w], P[e[0]])) > 0 and dotp(n0, n1) < cos_limit:
            crease += l

    # Terminal of each part: the label of the faces along its edges.
    terminal_of = {}
    for loop in doc.get("terminalVertices", []):
        for j in range(len(loop)):
            fs = edge_faces.get((min(loop[j], loop[(j + 1) % len(loop)]), max(loop[j], loop[(j + 1) % len(loop)])))
            if fs and labels[fs[0]] >= 0 and all(labels[f] == labels[fs[0]] for f in fs):
                terminal_of.setdefault(labels[fs[0]], loop)
                break

    adj = {}
    for e in edge_faces:
        l = length(e)
        adj.setdefault(e[0], []).append((e[1], l))
        adj.setdefault(e[1], []).append((e[0], l))
    dist = {}  # part -> {vertex: distance} for the vertices of its border edges
    for part, loop in terminal_of.items():
        want = set()
        for e in border:
            fs = edge_faces[e]
            if part in (labels[fs[0]], labels[fs[1]]):
                want.update(e)
        d = {v: 0.0 for v in loop}
        heap = [(0.0, v) for v in loop]
        heapq.heapify(heap)
        done, found = set(), {}
        while heap and len(found) < len(want):
            dv, v = heapq.heappop(heap)
            if v in done:
                continue
            done.add(v)
            if v in want:
                found[v] = dv
            for u, l in adj.get(v, []):
                if dv + l < d.get(u, math.inf):
                    d[u] = dv + l
                    heapq.heappush(heap, (dv + l, u))
        dist[part] = found
    num = den = 0.0
    for e in border:
        fs = edge_faces[e]
        pa, pb = labels[fs[0]], labels[fs[1]]
        if pa not in dist or pb not in dist:
            continue
        l = length(e)
        da = 0.5 * l + min(dist[pa].get(e[0], math.inf), dist[pa].get(e[1], math.inf))
        db = 0.5 * l + min(dist[pb].get(e[0], math.inf), dist[pb].get(e[1], math.inf))
        if math.isinf(da) or math.isinf(db):
            continue
        num += l * (min(da, db) / max(da, db) if max(da, db) > 0 else 1.0)
        den += l
    lo = [min(p[k] for p in P) for k in range(3)] if P else [0, 0, 0]
    hi = [max(p[k] for p in P) for k in range(3)] if P else [0, 0, 0]
    diag = math.sqrt(sum((hi[k] - lo[k]) ** 2 for k in range(3)))
    return {"balance": num / den if den else None, "border": total / diag if diag else 0.0,
            "area": area_ratio, "crease": crease / total if total else 0.0}


def run(args, path, extra):
    try:
        proc = subprocess.run([args.toricut, "decompose", path, "--json", "-", "--include-mesh"] + extra,
                              capture_output=True,
                              text=True, timeout=args.timeout)
        return json.loads(proc.stdout) if proc.stdout.strip() else {"ok": False, "message": proc.stderr.strip()}
    except subprocess.TimeoutExpired:
        return {"ok": False, "code": "timeout", "message": "no result within %.0f s" % args.timeout}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--toricut", default=os.path.join(os.path.dirname(__file__), "..", "build", "toricut"))
    ap.add_argument("--timeout", type=float, default=900)
    ap.add_argument("--length-only", action="store_true", help="also decompose with alpha = beta = 0")
    ap.add_argument("--alpha", type=float, help="eq. (1) alpha (default: toricut's)")
    ap.add_argument("--beta", type=float, help="eq. (1) beta (default: toricut's)")
    ap.add_argument("--min-genus", type=int, default=0, help="show only meshes of genus >= G")
    ap.add_argument("folders", nargs="+")
    args = ap.parse_args()
    files = []
    for folder in args.folders:
        if os.path.isfile(folder):
            files.append(folder)
            continue
        for name in sorted(os.listdir(folder)):
            if name.lower().endswith(EXTS):
                files.append(os.path.join(folder, name))
    options = (["--alpha", str(args.alpha)] if args.alpha is not None else []) + \
              (["--beta", str(args.beta)] if args.beta is not None else [])
    header = "| mesh | #tri | g | parts | certified | out/in tri | seeds T/L | border/diag | balance | area | crease |"
    if args.length_only:
        header += " border/diag (a=b=0) | ratio | balance (a=b=0) |"
    print(header + " t_total (ms) | note |")
    print("|---|---:|---:|---:|---|---:|---:|---:|---:|---:|---:|" + ("---:|---:|---:|" if args.length_only else "") +
          "---:|---|")
    bad = 0
    sums = {}
    for path in files:
        label = os.path.join(os.path.basename(os.path.dirname(path)), os.path.basename(path))
        doc = run(args, path, options)
        if doc.get("ok") and doc["genus"] < args.min_genus:
            continue
        if doc.get("ok"):
            cert = doc["certificate"]["ok"]
            note = "; ".join(doc.get("warnings", []))
            inputTris = doc["input"]["triangles"]
            outTris = len(doc["labels"])
            terminals = sum(c.get("seedSource", {}).get("terminals", 0) for c in doc["components"])
            loops = sum(c.get("seedSource", {}).get("loops", 0) for c in doc["components"])
            m = doc.get("measures", {})
            border = m.get("cutLength", 0) / m["bboxDiagonal"] if m.get("bboxDiagonal") else 0
            bm = border_measures(doc)
            # A mesh whose parts are whole components has no border: no balance, left out of the means.
            row = "| %s | %d | %d | %d | %s | %.2f | %d/%d | %.2f | %s | %.2f | %.3f |" % (
                label, inputTris, doc["genus"], doc["numParts"], "yes" if cert else "NO", outTris / max(1, inputTris),
                terminals, loops, border, "-" if bm["balance"] is None else "%.3f" % bm["balance"], bm["area"],
                bm["crease"])
            if cert and bm["balance"] is not None:
                for key, value in (("n", 1), ("balance", bm["balance"]), ("area", bm["area"]), ("crease", bm["crease"])):
                    sums[key] = sums.get(key, 0) + value
            if args.length_only:
                ref = run(args, path, ["--alpha", "0", "--beta", "0"])
                rm = ref.get("measures", {}) if ref.get("ok") else {}
                refBorder = rm.get("cutLength", 0) / rm["bboxDiagonal"] if rm.get("bboxDiagonal") else 0
                refBalance = border_measures(ref)["balance"] if ref.get("ok") else None
                row += " %s | %s | %s |" % ("%.2f" % refBorder if refBorder else "-",
                                            "%.2f" % (border / refBorder) if refBorder else "-",
                                            "%.3f" % refBalance if refBalance is not None else "-")
                if cert and refBorder and refBalance is not None and bm["balance"] is not None:
                    sums["ratio"] = max(sums.get("ratio", 0), border / refBorder)
                    sums["refBalance"] = sums.get("refBalance", 0) + refBalance
            print(row + " %.0f | %s |" % (doc["timings"]["total"], note))
            bad += 0 if cert else 1
        else:
            code = doc.get("code", "error")
            cols = 9 if args.length_only else 6
            print("| %s | | | | %s | %s | %s: %s |" % (label, "n/a" if code == "genus_zero" else "NO",
                                                       " | ".join([""] * (cols + 1)), code, doc.get("message", "")))
            # Genus 0 is a documented refusal; so are broken inputs (non-manifold, non-orientable, parse errors).
            bad += 1 if code in ("split_failed", "verify_failed", "timeout", "out_of_memory") else 0
        sys.stdout.flush()
    if sums.get("n"):
        n = sums["n"]
        line = "\nmeans over %d certified meshes with borders: balance %.3f, largest/mean area %.2f, crease fraction %.3f" % (
            n, sums["balance"] / n, sums["area"] / n, sums["crease"] / n)
        if "refBalance" in sums:
            line += "; a=b=0: balance %.3f; largest border ratio %.2f" % (sums["refBalance"] / n, sums["ratio"])
        print(line)
    print("\n%d meshes, %d failures" % (len(files), bad))
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
