#!/usr/bin/env python3
"""make_tongue_model.py — builds glossa's 2D tongue model file from the GIPSA-lab 3D tongue.

    make_tongue_model.py SHARED_REFERENCE_DIR OUT.json

Reproducible conversion, standard library only (no hand edits of the output; see
docs/tongue-model.md). Source: ../shared/reference/gipsa-tongue3d/ (Buchaillard, Perrier &
Payan 2009; Gérard et al. 2006; ArtiSynth port), the mid-sagittal plane y = 0 of the 3D mesh:

  1. nodes with y = 0 and the hexahedron faces lying in that plane become the 2D mesh;
  2. the glossa head frame: x = 0.13 m − x_GIPSA (x grows towards the lips), y = z_GIPSA (up);
  3. muscles: one per base name (left side + SL); an element belongs to a muscle when a
     hexahedron of that muscle touches its face, or (lateral muscles: HG, VERT, IL, STY) when
     one of the muscle's projected fibre points lies in it; fibre points that are mid-sagittal nodes stay
     nodes, other points are projected onto the plane and embedded in the quad that contains
     them (natural coordinates), and fibre ends outside the tongue (styloid process, hyoid and
     mandible attachments) become fixed anchors (inner points never do); inner points closer than 2 mm to the previous
     kept one are dropped (projected lateral fibres zigzag in sub-millimetre steps);
  4. nodes attached to the mandible are fixed (jaw fixed); nodes attached to the hyoid hang on
     springs; the palate–velum–pharynx surface cut at y = 0 becomes the upper/posterior wall,
     one polyline from its front end to the pharynx (a short spur where the surface's front edge
     folds back is dropped);
  5. what the GIPSA data lacks, from Maeda's mean outline (../shared/reference/area-function/
     maeda_neutral_outline_cm.json) placed by the registration given in ../shared/reference/
     README.md, (x, z)_GIPSA[mm] = s·R(θ)·(10·(x, y)_Maeda[cm]) + t, s = 1.228, θ = 6.7°,
     t = (94.8, 83.1) mm: the upper incisor tip (the wall runs from it up the lingual face of the
     incisor into the palate) and the glottis (midpoint of Maeda's larynx points), raised by
     GLOTTIS_RAISE_M along the pharynx (below);
  6. the lower incisor and the floor of the mouth, which no data here has, from published
     occlusion (overjet and overbite 2.5 mm; Proffit, Contemporary Orthodontics) and a lingual
     crown face 10 mm long tilted 22° from vertical: assumptions, marked as such in the file;
  7. outlines for the vocal tract (not contact surfaces): the anterior laryngopharynx below the
     tongue (Maeda's inner contour below the GIPSA tongue's lowest node, then his larynx front
     point) and the larynx (front and rear points); the lip region as Maeda models it, a tube
     ahead of the incisors (length 10 mm, rest opening 10 mm × 45 mm: assumed neutral values);
  8. for the area function: Maeda's 31 semi-polar grid lines, registered the same way, with his
     α, β for speaker PB and his ×1.4 area factor (area-function/alpha_beta_maeda_pb.tsv); for
     the laryngeal tube (20 mm above the glottis, assumed) Soquet et al.'s larynx law.
"""
import csv, json, math, os, sys

X_REF = 0.13  # m: glossa x = X_REF − x_GIPSA
# The glottis at the registered Maeda larynx makes the neutral tract 18.5 cm long, its schwa
# 451/1486/2595 Hz: longer than the adult male range, 16.5–18 cm (../shared/reference/README.md),
# because the registration scales Maeda's mean speaker by 1.228, his pharynx with the rest. A
# deliberate placement: the glottis 10 mm higher, on the anterior and posterior pharynx
# contours, gives a 17.4-cm neutral tract and a schwa near 490/1550/2750 Hz.
GLOTTIS_RAISE_M = 0.010
MAEDA_TO_GIPSA = (1.228, math.radians(6.7), (94.8, 83.1))  # s, θ, t [mm] (../shared/reference/README.md)

def maeda_to_2d(p):
    s, th, (tx, tz) = MAEDA_TO_GIPSA
    x, y = 10 * p[0], 10 * p[1]
    X = s * (math.cos(th) * x - math.sin(th) * y) + tx
    Z = s * (math.sin(th) * x + math.cos(th) * y) + tz
    return (round(X_REF - X / 1000, 9), round(Z / 1000, 9))

def at_height(poly, y):
    """The first point of the polyline at height y (linear between its vertices)."""
    for a, b in zip(poly, poly[1:]):
        if (a[1] - y) * (b[1] - y) <= 0 and a[1] != b[1]:
            t = (y - a[1]) / (b[1] - a[1])
            return (round(a[0] + t * (b[0] - a[0]), 9), round(y, 9))
    raise ValueError(f"no point of the contour at y = {y} m")

def lower_incisor_and_floor(upper_tip):
    """Lingual face of the lower incisor and the floor of the mouth behind it (assumed, see 6.)."""
    tip = (upper_tip[0] - 0.0025, upper_tip[1] - 0.0025)
    tilt = math.radians(22)
    base = (tip[0] - 0.010 * math.sin(tilt), tip[1] - 0.010 * math.cos(tilt))
    floor = (base[0] - 0.021, base[1] - 0.003)
    return [[round(c, 9) for c in q] for q in (floor, base, tip)]

def maeda_grid(ref):
    """Maeda's semi-polar grid lines (inner → outer end), registered like the rest of his outline,
    with his α, β for speaker PB (area-function/alpha_beta_maeda_pb.tsv)."""
    maeda = json.load(open(os.path.join(ref, "area-function", "maeda_neutral_outline_cm.json")))
    with open(os.path.join(ref, "area-function", "alpha_beta_maeda_pb.tsv")) as fh:
        rows = [r for r in csv.reader((l for l in fh if not l.startswith("#")), delimiter="\t")][1:]
    ab = {int(r[0]): (float(r[1]), float(r[2])) for r in rows}
    return [{"inner": list(maeda_to_2d(a)), "outer": list(maeda_to_2d(b)), "alpha": ab[k + 1][0], "beta": ab[k + 1][1]}
            for k, (a, b) in enumerate(zip(maeda["grid_inner_cm"], maeda["grid_outer_cm"]))]

def to2d(p):
    return (round(X_REF - p[0], 9), round(p[2], 9))

def read(ref):
    g = os.path.join(ref, "gipsa-tongue3d")
    nodes = {int(r["id"]): (float(r["x_m"]), float(r["y_m"]), float(r["z_m"])) for r in csv.DictReader(open(os.path.join(g, "nodes.csv")))}
    hexes = {int(r["id"]): [int(r[f"n{i}"]) for i in range(1, 9)] for r in csv.DictReader(open(os.path.join(g, "hexes.csv")))}
    muscles = json.load(open(os.path.join(g, "muscles.json")))
    verts, faces = [], []
    for line in open(os.path.join(g, "palate.obj")):
        t = line.split()
        if t and t[0] == "v": verts.append(tuple(float(v) for v in t[1:4]))
        if t and t[0] == "f": faces.append([int(v.split("/")[0]) - 1 for v in t[1:]])
    return nodes, hexes, muscles, verts, faces

HEX_FACES = [(0, 1, 2, 3), (4, 5, 6, 7), (0, 1, 5, 4), (1, 2, 6, 5), (2, 3, 7, 6), (3, 0, 4, 7)]

def midsagittal_mesh(nodes, hexes):
    mid = sorted(i for i, p in nodes.items() if p[1] == 0.0)
    index = {n: k for k, n in enumerate(mid)}
    pts = [to2d(nodes[n]) for n in mid]
    quads, owners = {}, {}
    for h, ns in sorted(hexes.items()):
        for f in HEX_FACES:
            q = [ns[i] for i in f]
            if all(n in index for n in q):
                key = tuple(sorted(q))
                owners.setdefault(key, []).append(h)
                if key not in quads:
                    local = [index[n] for n in q]
                    if signed_area([pts[i] for i in local]) < 0: local.reverse()  # counter-clockwise
                    quads[key] = local
    keys = sorted(quads, key=lambda k: quads[k])
    return mid, index, pts, [quads[k] for k in keys], [owners[k] for k in keys]

def signed_area(poly):
    return 0.5 * sum(poly[i][0] * poly[(i + 1) % len(poly)][1] - poly[(i + 1) % len(poly)][0] * poly[i][1] for i in range(len(poly)))

def natural_coords(quad_pts, p):
    """(ξ, η) of p in a bilinear quad by Newton's method; None when it does not converge."""
    xi = eta = 0.0
    for _ in range(30):
        N = [0.25 * (1 + xi * a) * (1 + eta * b) for a, b in ((-1, -1), (1, -1), (1, 1), (-1, 1))]
        dxi = [0.25 * a * (1 + eta * b) for a, b in ((-1, -1), (1, -1), (1, 1), (-1, 1))]
        deta = [0.25 * b * (1 + xi * a) for a, b in ((-1, -1), (1, -1), (1, 1), (-1, 1))]
        x = sum(N[k] * quad_pts[k][0] for k in range(4)) - p[0]
        y = sum(N[k] * quad_pts[k][1] for k in range(4)) - p[1]
        j11 = sum(dxi[k] * quad_pts[k][0] for k in range(4)); j12 = sum(deta[k] * quad_pts[k][0] for k in range(4))
        j21 = sum(dxi[k] * quad_pts[k][1] for k in range(4)); j22 = sum(deta[k] * quad_pts[k][1] for k in range(4))
        det = j11 * j22 - j12 * j21
        if abs(det) < 1e-18: return None
        dx = (j22 * x - j12 * y) / det; dy = (-j21 * x + j11 * y) / det
        xi -= dx; eta -= dy
        if abs(dx) + abs(dy) < 1e-12: return (xi, eta)
    return None

def embed(pts, quads, p, tol=1e-6):
    best = None
    for e, q in enumerate(quads):
        nc = natural_coords([pts[i] for i in q], p)
        if nc is None: continue
        out = max(abs(nc[0]), abs(nc[1])) - 1
        if out <= tol: return e, nc
        if best is None or out < best[0]: best = (out, e, nc)
    return None if best is None else (best[1], best[2], best[0])

def fibre_point(n, nodes, index, pts, quads, bones, styloid, is_end=True):
    """A fibre point; bone anchors only at a fibre's ends (an inner bone-attached node is a tongue
    point on the bone's surface: pinning it would make a pulley around a fixed point)."""
    if n in index: return {"node": index[n]}
    p3 = nodes.get(n)
    if p3 is None:  # the styloid process, outside the tongue
        s = styloid[str(n)]
        return {"fixed": list(to2d(s))}
    p = to2d(p3)
    hit = embed(pts, quads, p)
    if hit is not None and len(hit) == 2:
        e, (xi, eta) = hit
        return {"element": e, "xi": round(xi, 9), "eta": round(eta, 9)}
    if n in bones and is_end: return {"fixed": list(p)}  # a bone attachment off the mid-sagittal mesh
    e, (xi, eta), _ = hit  # a lateral tongue point projected just outside: nearest element, clamped
    return {"element": e, "xi": max(-1.0, min(1.0, round(xi, 9))), "eta": max(-1.0, min(1.0, round(eta, 9)))}

MIN_SEGMENT_M = 0.002

def point_position(p, pts, quads):
    if "node" in p: return pts[p["node"]]
    if "fixed" in p: return p["fixed"]
    q = quads[p["element"]]
    N = [0.25 * (1 + p["xi"] * a) * (1 + p["eta"] * b) for a, b in ((-1, -1), (1, -1), (1, 1), (-1, 1))]
    return (sum(N[k] * pts[q[k]][0] for k in range(4)), sum(N[k] * pts[q[k]][1] for k in range(4)))

def simplify(fibre, pts, quads):
    """Drops inner points closer than 2 mm to the last kept one. Lateral 3D fibres projected onto
    the plane zigzag in sub-millimetre steps (the mylohyoid runs across the mid-line); a segment
    that short flips direction as soon as its ends pass each other, making the force non-smooth."""
    kept = [fibre[0]]
    for p in fibre[1:-1]:
        if math.dist(point_position(p, pts, quads), point_position(kept[-1], pts, quads)) >= MIN_SEGMENT_M:
            kept.append(p)
    if len(kept) > 1 and math.dist(point_position(fibre[-1], pts, quads), point_position(kept[-1], pts, quads)) < MIN_SEGMENT_M:
        kept.pop()  # keep the true end rather than a point just before it
    kept.append(fibre[-1])
    return kept

def slice_palate(verts, faces):
    segs = []
    for f in faces:
        ring = [verts[i] for i in f]
        cut = []
        for a, b in zip(ring, ring[1:] + ring[:1]):
            if (a[1] < 0) != (b[1] < 0):
                t = a[1] / (a[1] - b[1])
                cut.append((a[0] + t * (b[0] - a[0]), a[2] + t * (b[2] - a[2])))
        if len(cut) == 2: segs.append(cut)
    # Chain the segments into polylines: a graph on the cut points (merged at 0.1 µm), walked
    # from an end; the longest piece is the wall, oriented front (incisors) → back (pharynx).
    key = lambda p: (round(p[0], 7), round(p[1], 7))
    adj, coord = {}, {}
    for a, b in segs:
        ka, kb = key(a), key(b)
        if ka == kb: continue
        coord[ka], coord[kb] = a, b
        adj.setdefault(ka, set()).add(kb); adj.setdefault(kb, set()).add(ka)
    seen, pieces = set(), []
    for start in sorted(adj, key=lambda k: (len(adj[k]) != 1, k)):
        if start in seen: continue
        piece, prev, cur = [start], None, start
        seen.add(start)
        while True:
            nxt = [k for k in adj[cur] if k != prev and k not in seen]
            if not nxt: break
            prev, cur = cur, nxt[0]
            seen.add(cur); piece.append(cur)
        pieces.append(piece)
    piece = max(pieces, key=len)
    pts = [to2d((coord[k][0], 0, coord[k][1])) for k in piece]
    if pts[0][0] < pts[-1][0]: pts.reverse()  # start at the front
    # The surface's front edge folds back on itself: the cut starts with a spur of a few points
    # that doubles back (a turn of more than 90°); drop it so the wall starts at its fold.
    for i in range(1, min(6, len(pts) - 1)):
        d1 = (pts[i][0] - pts[i - 1][0], pts[i][1] - pts[i - 1][1])
        d2 = (pts[i + 1][0] - pts[i][0], pts[i + 1][1] - pts[i][1])
        if d1[0] * d2[0] + d1[1] * d2[1] < 0:
            pts = pts[i:]
            break
    return [[round(x, 9), round(y, 9)] for x, y in pts]

def velum_landmarks(palate):
    """The velum on the palate–pharynx wall (front → back): from the posterior end of the hard
    palate, the last wall point within 1 mm of the palatal vault's top (where the flat roof turns
    down: 69 mm behind the upper incisor tip, 56 mm at Maeda's scale, an adult hard palate), to the
    uvula, the most anterior wall point below it before the wall recedes to the pharynx."""
    top = max(p[1] for p in palate)
    i = max(k for k, p in enumerate(palate) if p[1] >= top - 0.001 and k < len(palate) // 2)
    below = [k for k in range(i + 1, len(palate)) if palate[k][1] < palate[i][1] - 0.010]
    j = max(below[:next((n for n, k in enumerate(below) if palate[k][0] < palate[below[0]][0] - 0.005), len(below))],
            key=lambda k: palate[k][0])
    return list(palate[i]), list(palate[j])

def main():
    if len(sys.argv) != 3: sys.exit(__doc__)
    ref, out = sys.argv[1], sys.argv[2]
    nodes, hexes, mus, verts, faces = read(ref)
    mid, index, pts, quads, owners = midsagittal_mesh(nodes, hexes)
    jaw = set(mus["jaw_attachment_nodes"]); hyoid = set(mus["hyoid_attachment_nodes"])
    bones = jaw | hyoid
    muscles = []
    for m in mus["muscles"]:
        name = m["name"]
        if not (name.endswith("_L") or name == "SL"): continue
        base = name[:-2] if name.endswith("_L") else name
        if base == "TRANS": continue  # no 2D counterpart (tongue2d.md)
        hexset = set(m["elements"])
        elems = [e for e, hs in enumerate(owners) if hexset.intersection(hs)]
        fibres = []
        for f in m["fibers"]:
            fp = simplify([fibre_point(n, nodes, index, pts, quads, bones, mus["styloid_nodes"], i in (0, len(f) - 1))
                           for i, n in enumerate(f)], pts, quads)
            if fp not in fibres: fibres.append(fp)  # in-plane fibres appear on both sides
        embedded = {p["element"] for f in fibres for p in f if "element" in p}
        elems = sorted(set(elems) | embedded)
        # The mid-sagittal slice stands for the whole tongue (its thickness is the tongue's
        # width), so both sides of a paired muscle pull on it: the 2D muscle's maximal force is
        # the sum of the 3D model's left and right ones (SL is unpaired).
        sides = sum(1 for o in mus["muscles"] if o["name"] in (base + "_L", base + "_R")) or 1
        muscles.append({"name": base, "max_force_n": sides * m["max_force_N"], "elements": elems, "fibers": fibres})
    maeda = json.load(open(os.path.join(ref, "area-function", "maeda_neutral_outline_cm.json")))
    incisor = maeda_to_2d(maeda["upper_incisor_cm"])
    front, rear = maeda_to_2d(maeda["larynx_front_cm"]), maeda_to_2d(maeda["larynx_rear_cm"])
    palate = slice_palate(verts, faces)
    # The anterior laryngopharynx (top → down) ends at the glottis, GLOTTIS_RAISE_M above
    # Maeda's larynx; its rear point lies on the pharynx wall at the same height.
    anterior = [maeda_to_2d(p) for p in reversed(maeda["tongue_cm"]) if maeda_to_2d(p)[1] < min(q[1] for q in pts)] + [front]
    y_glottis = round(0.5 * (front[1] + rear[1]) + GLOTTIS_RAISE_M, 9)
    front, rear = at_height(anterior, y_glottis), at_height(list(reversed(palate)), y_glottis)
    anterior = [p for p in anterior if p[1] > y_glottis] + [front]
    glottis = [round(0.5 * (front[0] + rear[0]), 9), y_glottis]
    palate_end, velum_end = velum_landmarks(palate)
    model = {
        "format": "glossa-tongue-2d", "version": 1,
        "source": "GIPSA-lab 3D tongue (Buchaillard, Perrier & Payan 2009), mid-sagittal plane; biomech/data/make_tongue_model.py",
        "frame": "metres; x = 0.13 - x_GIPSA (towards the lips), y = z_GIPSA (up)",
        "nodes": [list(p) for p in pts],
        "elements": quads,
        "fixed_nodes": sorted(index[n] for n in jaw if n in index),
        "hyoid_nodes": sorted(index[n] for n in hyoid if n in index),
        "muscles": muscles,
        "walls": [
            {"name": "incisor_palate_velum_pharynx", "source": "upper incisor tip: Maeda registered; the rest: GIPSA palate.obj at y = 0",
             "points": [list(incisor)] + palate},
            {"name": "lower_incisor_floor", "source": "assumed from published occlusion (see biomech/data/make_tongue_model.py)",
             "points": lower_incisor_and_floor(incisor)},
        ],
        "landmarks": {"upper_incisor_tip": list(incisor), "glottis": glottis,
                      "hard_palate_end": palate_end, "velum_end": velum_end},
        "outlines": [
            {"name": "anterior_laryngopharynx", "source": "Maeda inner contour below the GIPSA tongue, down to the glottis "
                                                          "(10 mm above Maeda's larynx, see biomech/data/make_tongue_model.py)",
             "points": [list(p) for p in anterior]},
            {"name": "larynx", "source": "the glottis: front on the anterior laryngopharynx, rear on the pharynx wall, "
                                         "10 mm above Maeda's larynx points", "points": [list(front), list(rear)]},
        ],
        "lips": {"source": "assumed neutral values for the lip tube of Maeda's model (Maeda 1990)", "length_m": 0.010,
                 "opening_height_m": 0.010, "opening_width_m": 0.045},
        "area_function": {"source": "Maeda's semi-polar grid and alpha-beta for speaker PB (Maeda 1990; VTCalcs pb1_spec.dat), "
                          "registered with the outline; A[cm2] = area_scale * alpha * w[cm]^beta",
                          "area_scale": 1.4, "grid": maeda_grid(ref),
                          "larynx": {"source": "Soquet et al. 2002 region 1 (larynx), male row (alpha_beta_soquet2002.tsv); "
                                               "length: the epilarynx tube above the glottis, assumed 20 mm",
                                     "length_m": 0.020, "alpha": 0.78, "beta": 0.70}},
        "thickness_m": 0.035,
        "material": {"law": "yeoh", "c10_pa": 1037, "c20_pa": 486, "poisson": 0.49, "density_kg_m3": 1040,
                     "rayleigh_mass_per_s": 40, "rayleigh_stiffness_s": 0.03},
        "hyoid_stiffness_n_m": 400,
    }
    tmp = out + ".tmp"
    with open(tmp, "w") as fh: json.dump(model, fh, indent=1)
    os.replace(tmp, out)
    print(f"{out}: {len(pts)} nodes, {len(quads)} elements, {len(muscles)} muscles, "
          f"{len(model['fixed_nodes'])} fixed, {len(model['hyoid_nodes'])} hyoid, walls {[len(w['points']) for w in model['walls']]} points")

main()
