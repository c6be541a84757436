#!/usr/bin/env python3
"""Writes the toy corpus recipes (tests/corpus/*.json) that scripts/pattern-corpus replays.

Each toy is built the way a user builds one in EasyToy: outlines sketched in the front view (and in
side or top views where a part is best drawn there) and inflated, primitives, copies, merge strokes
whose two ends land on the two parts, symmetrize, the deformations, cuts, local smooth/refine, paint,
then seams (outline, hand-drawn strokes from several views, suggest_seams) and patterns. The curves
are typed as few, well-spaced points (the sketch op interpolates them exactly). Sizes in mm.

    python3 tests/corpus/make_recipes.py        # rewrites every recipe in this folder

The recipes are the corpus; this script is only how they were typed. Edit here, not in the JSON.
"""
import json, math, os

HERE = os.path.dirname(os.path.abspath(__file__))
MAX_STRAIN = 0.03


def r2(p):
    return [round(p[0], 2), round(p[1], 2)]


def ellipse(cx, cy, a, b, n=16, rot_deg=0.0):
    c, s = math.cos(math.radians(rot_deg)), math.sin(math.radians(rot_deg))
    pts = []
    for k in range(n):
        t = 2 * math.pi * k / n
        x, y = a * math.cos(t), b * math.sin(t)
        pts.append(r2((cx + c * x - s * y, cy + s * x + c * y)))
    return pts


def egg(cx, cy, a, b, k=0.1, n=18):
    """An egg: half-width a·(1 - k·sinθ), so k > 0 is wider at the bottom."""
    pts = []
    for i in range(n):
        t = 2 * math.pi * i / n
        pts.append(r2((cx + a * (1 - k * math.sin(t)) * math.cos(t), cy + b * math.sin(t))))
    return pts


def tube(center, widths, cap=3):
    """Closed outline around a polyline (a leg, a tail, a trunk): half-widths per point, round ends."""
    n = len(center)
    left, right = [], []
    for i in range(n):
        a = center[max(0, i - 1)]
        b = center[min(n - 1, i + 1)]
        dx, dy = b[0] - a[0], b[1] - a[1]
        L = math.hypot(dx, dy)
        nx, ny = -dy / L, dx / L
        w = widths[i] / 2
        left.append((center[i][0] + nx * w, center[i][1] + ny * w))
        right.append((center[i][0] - nx * w, center[i][1] - ny * w))

    def capped(p, q, end, w):  # half circle from left to right around an end
        dx, dy = q[0] - p[0], q[1] - p[1]
        L = math.hypot(dx, dy)
        tx, ty = dx / L, dy / L
        nx, ny = -ty, tx
        out = []
        for k in range(1, cap):
            t = math.pi * k / cap
            out.append((end[0] + w * (math.cos(t) * nx + math.sin(t) * tx), end[1] + w * (math.cos(t) * ny + math.sin(t) * ty)))
        return out

    pts = left + capped(center[-2], center[-1], center[-1], widths[-1] / 2) + right[::-1]
    # back around the root: reversed direction
    pts += capped(center[1], center[0], center[0], widths[0] / 2)
    return [r2(p) for p in pts]


def star_outline(cx, cy, R, r, n=5):
    pts = []
    for k in range(n):
        a_tip = math.radians(90 + 360 * k / n)
        a_in = math.radians(90 + 360 * k / n + 180 / n)
        a_prev = math.radians(90 + 360 * k / n - 180 / n)
        tip = (cx + R * math.cos(a_tip), cy + R * math.sin(a_tip))
        inn = (cx + r * math.cos(a_in), cy + r * math.sin(a_in))
        prv = (cx + r * math.cos(a_prev), cy + r * math.sin(a_prev))
        # two points near the tip round it without overshoot
        f = 0.32
        pts.append(r2((tip[0] + f * (prv[0] - tip[0]), tip[1] + f * (prv[1] - tip[1]))))
        pts.append(r2(tip))
        pts.append(r2((tip[0] + f * (inn[0] - tip[0]), tip[1] + f * (inn[1] - tip[1]))))
        pts.append(r2(inn))
    return pts


def bbox_center_x(pts):
    xs = [p[0] for p in pts]
    return (min(xs) + max(xs)) / 2


def rotate_about_y_axis(obj, cx, deg):
    """transform step that turns an object (whose bounding box is centred at (cx, *, 0)) by deg about
    the world y axis: the op rotates about the box centre, so translate by R·c − c."""
    t = math.radians(deg)
    return {"op": "transform", "object": obj, "rotate_deg": [0, deg, 0],
            "translate": [round(cx * (math.cos(t) - 1), 3), 0, round(-cx * math.sin(t), 3)]}


def view(preset, **kw):
    d = {"op": "view", "preset": preset}
    d.update(kw)
    return d


def sketch(cid, pts, closed=True):
    return {"op": "sketch", "id": cid, "closed": closed, "points": pts}


def inflate(oid, curve, thickness, color, edge=None, holes=None):
    d = {"op": "inflate", "id": oid, "thickness": thickness, "color": color}
    if holes:
        d["curves"] = [curve] + holes
    else:
        d["curve"] = curve
    if edge:
        d["edge_mm"] = edge
    return d


def prim(oid, shape, size, center, color, edge=None):
    d = {"op": "primitive", "id": oid, "shape": shape, "size": size, "center": center, "color": color}
    if edge:
        d["edge_mm"] = edge
    return d


def merge(a, b, **kw):
    d = {"op": "merge", "stroke": [list(a), list(b)]}
    d.update(kw)
    return d


def fill(obj, lid, region, color):
    return {"op": "fill", "object": obj, "id": lid, "region": region, "color": color}


def curve(obj, lid, pts, color, width=2.0):
    return {"op": "paint_curve", "object": obj, "id": lid, "points": pts, "color": color, "width": width}


def suggest(obj):
    """suggest_seams on top of the seams drawn so far (they are kept): how a user gets a toy whose
    outline alone strains too much down to the target."""
    return [{"op": "suggest_seams", "object": obj, "max_strain": MAX_STRAIN}]


def finish(name, auto_darts=False):
    p = {"op": "patterns", "seam_allowance_mm": 6, "paper": "A4", "max_strain": MAX_STRAIN}
    if auto_darts:
        p["auto_darts"] = True
    return [p, {"op": "export", "path": name + ".json"}, {"op": "export", "path": name + ".png"}]


BLACK, WHITE, PINK = "#2b2b2b", "#f4f1ea", "#f2a7b5"
TOYS = {}


def toy(fn):
    TOYS[fn.__name__] = fn
    return fn


@toy
def bear():
    """Teddy bear, 200 mm: body and head inflated in the front view, legs sketched in the right view,
    nine parts merged, made symmetric, an arm raised (articulate), the tummy refined and smoothed,
    face painted; outline seam, suggest_seams on top of it, and patterns with auto_darts."""
    brown, light = "#9b6b43", "#e3c39d"
    s = [view("front"),
         sketch("c_body", egg(0, 0, 48, 58, 0.12)), inflate("bear", "c_body", 0.8, brown, 3),
         sketch("c_head", ellipse(0, 92, 40, 38)), inflate("head", "c_head", 0.85, brown, 2.5),
         prim("muzzle", "sphere", [34, 26, 24], [0, 80, 30], light, 2),
         prim("ear_r", "sphere", [26, 26, 12], [30, 122, -4], brown, 2),
         prim("ear_l", "sphere", [26, 26, 12], [-30, 122, -4], brown, 2),
         sketch("c_arm_r", ellipse(52, 18, 30, 12, 14, -40)), inflate("arm_r", "c_arm_r", 0.9, brown, 2.5),
         sketch("c_arm_l", ellipse(-52, 18, 30, 12, 14, 40)), inflate("arm_l", "c_arm_l", 0.9, brown, 2.5),
         view("right"),
         # u = -z: the foot points towards the viewer of the front view
         sketch("c_leg", [[14, -25], [14, -66], [9, -77], [-24, -78], [-33, -72], [-29, -62], [-14, -57], [-14, -25], [0, -18]]),
         inflate("leg_r", "c_leg", 0.8, brown, 2.5),
         {"op": "transform", "object": "leg_r", "translate": [22, 0, 0]},
         {"op": "copy", "object": "leg_r", "id": "leg_l", "translate": [-44, 0, 0]},
         view("front"),
         merge((0, 30), (0, 108)),        # head
         merge((15, 110), (32, 126)),     # ears
         merge((-15, 110), (-32, 126)),
         merge((22, 96), (0, 76)),        # muzzle
         merge((20, 20), (64, 8)),        # arms
         merge((-20, 20), (-64, 8)),
         merge((20, -30), (22, -72)),     # legs
         merge((-20, -30), (-22, -72)),
         {"op": "symmetrize", "line": [[0, -150], [0, 150]], "keep": [30, 0]},
         view("front"),
         {"op": "deform_articulate", "joint": [-44, 24], "bone_end": [-72, 2], "to": [-82, 34],
          "region": [[-42, 40], [-45, 12], [-60, -6], [-86, -14], [-92, 6], [-62, 36]], "through": True},
         {"op": "refine", "object": "bear", "region": [[-28, -30], [28, -30], [28, 20], [-28, 20]]},
         {"op": "smooth", "object": "bear", "iterations": 8, "region": [[-28, -30], [28, -30], [28, 20], [-28, 20]]},
         fill("bear", "tummy", ellipse(0, -8, 24, 28), light),
         fill("bear", "eye_l", ellipse(-14, 100, 4, 4.5, 12), BLACK),
         fill("bear", "eye_r", ellipse(14, 100, 4, 4.5, 12), BLACK),
         fill("bear", "nose", ellipse(0, 86, 6, 4, 12), BLACK),
         curve("bear", "mouth", [[-7, 75], [-3, 72.5], [0, 74], [3, 72.5], [7, 75]], BLACK, 1.2),
         {"op": "seam", "outline": "bear"}]
    return s + suggest("bear") + finish("bear", auto_darts=True)


@toy
def bunny():
    """Bunny, 230 mm: body, head and long ears inflated, feet, arms and tail primitives; nine parts
    merged (the tail from the back view), symmetric, the right ear bent down with articulate,
    painted; outline seam (the issue's failing case) and seams where the parts join (session 25:
    with the outline alone, a foot piece crossed itself round the saddle where the foot meets the
    body, and taking those seams out left 4.1 %), suggest_seams on top of them, patterns with
    auto_darts."""
    fur, pink = "#ece6dc", PINK
    s = [view("front"),
         sketch("c_body", egg(0, 0, 45, 55, 0.15)), inflate("bunny", "c_body", 0.85, fur, 3),
         sketch("c_head", ellipse(0, 80, 36, 32)), inflate("head", "c_head", 0.9, fur, 2.5),
         sketch("c_ear_r", ellipse(16, 140, 12, 40, 16, -10)), inflate("ear_r", "c_ear_r", 0.45, fur, 2),
         sketch("c_ear_l", ellipse(-16, 140, 12, 40, 16, 10)), inflate("ear_l", "c_ear_l", 0.45, fur, 2),
         prim("foot_r", "sphere", [30, 18, 44], [22, -52, 14], fur, 2),
         {"op": "copy", "object": "foot_r", "id": "foot_l", "translate": [-44, 0, 0]},
         prim("arm_r", "sphere", [18, 36, 18], [38, 12, 18], fur, 2),
         {"op": "transform", "object": "arm_r", "rotate_deg": [0, 0, 30]},
         prim("arm_l", "sphere", [18, 36, 18], [-38, 12, 18], fur, 2),
         {"op": "transform", "object": "arm_l", "rotate_deg": [0, 0, -30]},
         prim("tail", "sphere", [28, 28, 28], [0, -20, -42], fur, 2),
         merge((0, 20), (0, 90)),          # head
         merge((10, 95), (19, 150)),       # ears
         merge((-10, 95), (-19, 150)),
         merge((15, -30), (22, -58)),      # feet
         merge((-15, -30), (-22, -58)),
         merge((0, 20), (44, 0)),          # arms
         merge((0, 20), (-44, 0)),
         view("back"),
         merge((20, 10), (0, -22)),        # tail, from behind
         view("front"),
         {"op": "symmetrize", "line": [[0, -150], [0, 200]], "keep": [20, 0]},
         {"op": "deform_articulate", "joint": [19, 124], "bone_end": [23, 175], "to": [65, 146], "band": 10},
         fill("bunny", "eye_l", ellipse(-13, 86, 3.5, 4.5, 12), BLACK),
         fill("bunny", "eye_r", ellipse(13, 86, 3.5, 4.5, 12), BLACK),
         fill("bunny", "nose", ellipse(0, 76, 4, 3, 12), pink),
         curve("bunny", "mouth", [[-5, 66], [-2, 64], [0, 66], [2, 64], [5, 66]], BLACK, 1.0),
         fill("bunny", "inner_ear", ellipse(-19, 145, 6, 28, 14, 10), pink),
         fill("bunny", "belly", ellipse(0, -10, 24, 30), WHITE),
         {"op": "seam", "outline": "bunny"}, {"op": "seam", "joins": "bunny"}]
    return s + suggest("bunny") + finish("bunny", auto_darts=True)


@toy
def cat():
    """Sitting cat, 200 mm: body and head inflated, cone ears, merged and made symmetric, the bottom
    cut flat, a muzzle pushed out (disk), a curled tail inflated beside it and merged; eyes, nose,
    whiskers and stripes painted. Seams drawn by hand down the middle from the front and the back
    (a left and a right half), suggest_seams on top of them, patterns with auto_darts."""
    orange, dark = "#e8a25a", "#b86b2a"
    tail = tube([(32, -36), (58, -40), (78, -30), (88, -8), (84, 14), (72, 26)], [16, 15, 14, 13, 12, 11])
    s = [view("front"),
         sketch("c_body", egg(0, 0, 50, 60, 0.2)), inflate("cat", "c_body", 0.8, orange, 3),
         sketch("c_head", ellipse(0, 88, 42, 35)), inflate("head", "c_head", 0.85, orange, 2.5),
         prim("ear_r", "cone", [26, 30, 14], [26, 124, 0], orange, 1.5),
         {"op": "transform", "object": "ear_r", "rotate_deg": [0, 0, -15]},
         prim("ear_l", "cone", [26, 30, 14], [-26, 124, 0], orange, 1.5),
         {"op": "transform", "object": "ear_l", "rotate_deg": [0, 0, 15]},
         merge((0, 20), (0, 95)),
         merge((10, 110), (28, 128)),
         merge((-10, 110), (-28, 128)),
         {"op": "symmetrize", "line": [[0, -150], [0, 200]], "keep": [20, 0]},
         {"op": "cut", "stroke": [[-120, -46], [120, -46]], "keep": "left"},
         {"op": "deform_disk", "center": [0, 76], "radius": 15, "drag": [0, 6]},
         sketch("c_tail", tail), inflate("tail", "c_tail", 0.8, orange, 2.5),
         {"op": "transform", "object": "tail", "translate": [0, 0, -12]},
         merge((20, -20), (86, -5)),
         fill("cat", "eye_l", ellipse(-15, 94, 6, 7, 12), "#7dbb4c"),
         fill("cat", "eye_r", ellipse(15, 94, 6, 7, 12), "#7dbb4c"),
         fill("cat", "pupil_l", ellipse(-15, 94, 2, 5.5, 12), BLACK),
         fill("cat", "pupil_r", ellipse(15, 94, 2, 5.5, 12), BLACK),
         fill("cat", "nose", [[-4, 82], [4, 82], [0, 77]], PINK),
         curve("cat", "whisker_1", [[-10, 76], [-24, 79], [-38, 80]], BLACK, 0.8),
         curve("cat", "whisker_2", [[-10, 73], [-24, 72], [-38, 70]], BLACK, 0.8),
         curve("cat", "whisker_3", [[10, 76], [24, 79], [38, 80]], BLACK, 0.8),
         curve("cat", "whisker_4", [[10, 73], [24, 72], [38, 70]], BLACK, 0.8),
         curve("cat", "stripe_1", [[-8, 118], [-6, 110], [-8, 104]], dark, 3),
         curve("cat", "stripe_2", [[8, 118], [6, 110], [8, 104]], dark, 3),
         curve("cat", "stripe_3", [[0, 121], [0, 108]], dark, 3),
         {"op": "seam", "points": [[0, 140], [0, 60], [0, -60]]},
         view("back"),
         {"op": "seam", "points": [[0, 140], [0, 60], [0, -60]]}]
    return s + suggest("cat") + finish("cat", auto_darts=True)


@toy
def snowman():
    """Snowman, 150 mm: two spheres (100 and 70 mm, centres 70 mm apart: the issue's case) merged, the
    bottom cut flat, the neck smoothed locally, face, buttons and a scarf painted; outline seam, then
    suggest_seams on top of it."""
    s = [view("front"),
         prim("snowman", "sphere", [100, 100, 100], [0, 0, 0], "#fbfbf8", 2.5),
         prim("head", "sphere", [70, 70, 70], [0, 70, 0], "#fbfbf8", 2.0),
         merge((0, 0), (0, 80)),
         {"op": "cut", "stroke": [[-80, -42], [80, -42]], "keep": "left"},
         {"op": "smooth", "object": "snowman", "iterations": 10, "region": [[-45, 30], [45, 30], [45, 52], [-45, 52]],
          "through": True},
         fill("snowman", "eye_l", ellipse(-11, 80, 3, 3, 10), BLACK),
         fill("snowman", "eye_r", ellipse(11, 80, 3, 3, 10), BLACK),
         fill("snowman", "nose", [[-2, 72], [2, 72], [14, 68]], "#f08a24"),
         curve("snowman", "mouth", [[-10, 60], [-4, 56], [4, 56], [10, 60]], BLACK, 1.5),
         fill("snowman", "button_1", ellipse(0, 22, 4, 4, 10), BLACK),
         fill("snowman", "button_2", ellipse(0, 6, 4, 4, 10), BLACK),
         fill("snowman", "button_3", ellipse(0, -10, 4, 4, 10), BLACK),
         fill("snowman", "scarf", [[-34, 47], [34, 47], [32, 36], [-32, 36]], "#c8323c"),
         {"op": "seam", "outline": "snowman"}]
    return s + suggest("snowman") + finish("snowman")


@toy
def octopus():
    """Octopus, 140 mm tall, 220 mm across: a mantle inflated in the front view and one tentacle
    sketched beside it, copied seven times and turned by 45° steps about the vertical axis; the eight
    legs merged from the top view (nine parts), one tip curled with articulate; eyes and suckers
    painted. Seams by suggest_seams."""
    purple, lilac = "#8a5fb8", "#d7b8ee"
    leg = tube([(8, -4), (34, -24), (60, -34), (86, -31), (101, -20), (105, -7)], [20, 18, 15, 12, 9, 7])
    cx = bbox_center_x(leg)
    s = [view("front"),
         sketch("c_mantle", egg(0, 40, 46, 56, -0.12)), inflate("octopus", "c_mantle", 1.0, purple, 3),
         sketch("c_leg", leg), inflate("leg0", "c_leg", 0.8, purple, 2.5)]
    for k in range(1, 8):
        s.append({"op": "copy", "object": "leg0", "id": "leg%d" % k})
        s.append(rotate_about_y_axis("leg%d" % k, cx, 45 * k))
    s.append(view("top"))
    for k in range(8):
        a = math.radians(45 * k)
        # leg k points along (cos a, 0, -sin a); top view (u, v) = (x, -z)
        s.append(merge((0, 0), (round(72 * math.cos(a), 2), round(72 * math.sin(a), 2))))
    s += [view("front"),
          {"op": "deform_articulate", "joint": [72, -33], "bone_end": [104, -10], "to": [96, 16], "band": 16},
          fill("octopus", "eye_l", ellipse(-16, 44, 7, 9, 12), WHITE),
          fill("octopus", "eye_r", ellipse(16, 44, 7, 9, 12), WHITE),
          fill("octopus", "pupil_l", ellipse(-15, 42, 3.5, 4.5, 12), BLACK),
          fill("octopus", "pupil_r", ellipse(17, 42, 3.5, 4.5, 12), BLACK),
          curve("octopus", "smile", [[-10, 24], [0, 18], [10, 24]], BLACK, 1.5)]
    for i, (x, y) in enumerate([(-40, -31), (-56, -37), (-72, -37), (40, -31), (56, -37)]):
        s.append(fill("octopus", "sucker_%d" % i, ellipse(x, y, 3, 3, 10), lilac))
    s += [{"op": "suggest_seams", "object": "octopus", "max_strain": MAX_STRAIN}]
    return s + finish("octopus")


@toy
def fish():
    """Fish, 280 mm long: body, tail fin and dorsal fin inflated in the front view and merged, the
    body bent into a swimming curve with the box deformation, lips pushed out (disk), the tail joint
    smoothed locally; eye, gill and stripes painted; outline seam (front and back pieces)."""
    blue, fin, stripe = "#3d8fd1", "#f0a03c", "#f6d04d"
    body = [[112, 0], [96, 24], [60, 44], [20, 50], [-30, 40], [-72, 20], [-98, 6], [-98, -6], [-72, -18], [-30, -36],
            [20, -44], [60, -38], [96, -20]]
    tail = [[-88, 0], [-124, 44], [-142, 42], [-130, 0], [-142, -42], [-124, -44]]
    dorsal = [[-20, 36], [4, 72], [28, 70], [46, 42]]
    s = [view("front"),
         sketch("c_body", body), inflate("fish", "c_body", 0.7, blue, 3),
         sketch("c_tail", tail), inflate("tail", "c_tail", 0.3, fin, 2),
         sketch("c_dorsal", dorsal), inflate("dorsal", "c_dorsal", 0.3, fin, 2),
         merge((-60, 0), (-128, 28)),
         merge((10, 30), (18, 64)),
         {"op": "deform_box", "object": "fish", "axis": [[-150, 0], [120, 0]],
          "drags": [{"from": [-154, -53], "to": [-154, -33]}, {"from": [-154, 78], "to": [-154, 98]}]},
         {"op": "deform_disk", "center": [110, 2], "radius": 9, "drag": [5, 0]},
         {"op": "smooth", "object": "fish", "iterations": 10, "through": True,
          "region": [[-110, -30], [-80, -30], [-80, 60], [-110, 60]]},
         fill("fish", "eye", ellipse(74, 14, 8, 8, 12), WHITE),
         fill("fish", "pupil", ellipse(76, 14, 4, 4, 12), BLACK),
         curve("fish", "gill", [[48, 30], [40, 12], [44, -12]], "#1f5f96", 2.0),
         curve("fish", "stripe_1", [[10, 40], [2, 10], [10, -30]], stripe, 6),
         curve("fish", "stripe_2", [[-34, 30], [-40, 4], [-34, -24]], stripe, 6),
         {"op": "seam", "outline": "fish"}]
    return s + finish("fish")


@toy
def dinosaur():
    """Long-necked dinosaur with a tail, 270 mm long, 175 mm tall: body, neck, head and tail as one
    outline inflated in the front view, two legs inflated and copied behind (merged from the front and
    the back view: five parts), made exactly symmetric from the top view, the tail raised with
    articulate, a bump pulled on the back (disk); eye, smile and spots painted. Seams drawn by hand
    along the spine in the top view and along the belly in the bottom view (a left and a right half),
    suggest_seams on top of them, patterns with auto_darts."""
    green, spot = "#6bb45a", "#3f7f34"
    body = [[-150, 12], [-110, 22], [-60, 42], [-20, 58], [20, 60], [48, 74], [60, 98], [76, 112], [100, 112],
            [114, 102], [108, 92], [86, 88], [72, 78], [62, 52], [44, 18], [10, 6], [-30, 4], [-80, 6], [-120, 6]]
    leg_back = [[-52, 22], [-53, -50], [-48, -58], [-30, -58], [-25, -50], [-26, 20]]
    leg_front = [[22, 24], [22, -50], [27, -58], [45, -58], [50, -50], [48, 22]]
    s = [view("front"),
         sketch("c_body", body), inflate("dino", "c_body", 0.95, green, 3),
         sketch("c_leg_b", leg_back), inflate("leg_bn", "c_leg_b", 0.75, green, 2.5),
         {"op": "transform", "object": "leg_bn", "translate": [0, 0, 22]},
         {"op": "copy", "object": "leg_bn", "id": "leg_bf", "translate": [0, 0, -44]},
         sketch("c_leg_f", leg_front), inflate("leg_fn", "c_leg_f", 0.75, green, 2.5),
         {"op": "transform", "object": "leg_fn", "translate": [0, 0, 22]},
         {"op": "copy", "object": "leg_fn", "id": "leg_ff", "translate": [0, 0, -44]},
         merge((-39, 34), (-39, -36)),
         merge((35, 36), (35, -36)),
         view("back"),                      # u = -x
         merge((39, 34), (39, -36)),
         merge((-35, 36), (-35, -36)),
         view("top"),                       # (u, v) = (x, -z)
         {"op": "symmetrize", "line": [[-200, 0], [200, 0]], "keep": [-20, -20]},
         view("front"),
         {"op": "deform_articulate", "joint": [-84, 20], "bone_end": [-148, 12], "to": [-145, 40]},
         {"op": "deform_disk", "center": [-4, 58], "radius": 12, "drag": [0, 8]},
         fill("dino", "eye", ellipse(96, 102, 3.5, 3.5, 10), BLACK),
         curve("dino", "smile", [[112, 96], [104, 93], [96, 94]], BLACK, 1.2)]
    for i, (x, y) in enumerate([(-30, 30), (0, 40), (-60, 26), (20, 44)]):
        s.append(fill("dino", "spot_%d" % i, ellipse(x, y, 6, 5, 12), spot))
    s += [view("top"), {"op": "seam", "points": [[-170, 0], [140, 0]]},
          view("bottom"), {"op": "seam", "points": [[-170, 0], [140, 0]]}]
    return s + suggest("dino") + finish("dinosaur", auto_darts=True)


@toy
def bird():
    """Bird with spread wings, 130 mm tall, 230 mm wingspan: body, head and tail fan inflated in the
    front view (the bird's side), a cone beak, one wing sketched in the top view; five parts merged,
    mirrored across the body's middle plane in the top view, the chest puffed out (disk); eye, belly
    and wing bars painted. Seams by suggest_seams."""
    red, belly, dark = "#d9473b", "#f2c07a", "#8c2a22"
    wing = [[-34, -16], [-2, -22], [18, -40], [10, -80], [-12, -112], [-34, -104], [-44, -70], [-46, -36]]
    s = [view("front"),
         sketch("c_body", ellipse(0, 0, 62, 42, 18, 15)), inflate("bird", "c_body", 0.85, red, 2.5),
         sketch("c_head", ellipse(52, 50, 28, 27, 14)), inflate("head", "c_head", 0.95, red, 2.5),
         prim("beak", "cone", [12, 24, 12], [86, 48, 0], "#f0b323", 1.2),
         {"op": "transform", "object": "beak", "rotate_deg": [0, 0, -90]},
         sketch("c_tail", [[-48, -2], [-100, 24], [-116, 12], [-112, -4], [-54, -22]]),
         inflate("tail", "c_tail", 0.35, red, 2),
         view("top"),                        # (u, v) = (x, -z): the wing spreads towards +z
         sketch("c_wing", wing), inflate("wing", "c_wing", 0.3, red, 2.5),
         {"op": "transform", "object": "wing", "translate": [0, 14, 0]},
         view("front"),
         merge((-10, -4), (50, 60)),
         merge((60, 48), (94, 48)),
         merge((-30, -6), (-104, 10)),
         view("top"),
         merge((-20, 0), (-14, -80)),
         {"op": "symmetrize", "line": [[-200, 0], [200, 0]], "keep": [-14, -60]},
         view("front"),
         {"op": "deform_disk", "center": [36, -18], "radius": 22, "drag": [6, -6]},
         fill("bird", "eye", ellipse(62, 58, 3.5, 3.5, 10), BLACK),
         fill("bird", "belly", ellipse(24, -18, 26, 16, 14, 20), belly)]
    s += [view("top"),
          curve("bird", "bar_1", [[-30, -40], [-10, -50], [6, -44]], dark, 3),
          curve("bird", "bar_2", [[-34, -66], [-14, -78], [4, -72]], dark, 3),
          {"op": "suggest_seams", "object": "bird", "max_strain": MAX_STRAIN}]
    return s + finish("bird")


@toy
def elephant():
    """Elephant with a trunk, 185 mm tall: head and big ears inflated in the front view, body and a
    trunk sketched in the right view, four cylinder legs; nine parts merged (from the right, front and
    back views), made symmetric, the trunk tip curled with articulate; eyes, inner ears and toenails
    painted. Seams where the parts join (each leg, ear, the trunk and the head its own piece, as a
    plush maker sews limbs on; session 25: the outline seam from the front left one piece, trunk,
    belly and the legs' tops, whose outline crossed itself laid flat), suggest_seams on top of
    them, patterns with auto_darts."""
    grey, pink, nail = "#9aa3ad", "#f0b8c0", "#f1ead8"
    trunk = tube([(-20, 64), (-40, 42), (-50, 16), (-52, -6), (-60, -22), (-74, -22)], [28, 26, 22, 18, 15, 13])
    s = [view("front"),
         sketch("c_head", ellipse(0, 72, 48, 42)), inflate("elephant", "c_head", 0.9, grey, 3),
         sketch("c_ear_r", egg(64, 76, 36, 44, 0.1)), inflate("ear_r", "c_ear_r", 0.25, grey, 2.5),
         {"op": "transform", "object": "ear_r", "translate": [0, 0, -10]},
         sketch("c_ear_l", egg(-64, 76, 36, 44, 0.1)), inflate("ear_l", "c_ear_l", 0.25, grey, 2.5),
         {"op": "transform", "object": "ear_l", "translate": [0, 0, -10]},
         view("right"),                      # (u, v) = (-z, y)
         sketch("c_body", ellipse(84, 22, 70, 46, 18)), inflate("body", "c_body", 1.0, grey, 3.5),
         sketch("c_trunk", trunk), inflate("trunk", "c_trunk", 0.9, grey, 2.5),
         prim("leg_fr", "cylinder", [34, 56, 34], [24, -32, -36], grey, 2.5),
         {"op": "copy", "object": "leg_fr", "id": "leg_fl", "translate": [-48, 0, 0]},
         {"op": "copy", "object": "leg_fr", "id": "leg_br", "translate": [0, 0, -90]},
         {"op": "copy", "object": "leg_fr", "id": "leg_bl", "translate": [-48, 0, -90]},
         merge((-20, 84), (110, 30)),        # head + body
         merge((-12, 46), (-52, 0)),         # trunk
         view("front"),
         merge((20, 84), (88, 80)),          # ears
         merge((-20, 84), (-88, 80)),
         merge((20, 50), (24, -50)),         # front legs
         merge((-20, 50), (-24, -50)),
         view("back"),                       # u = -x
         merge((0, 30), (-24, -50)),         # back legs
         merge((0, 30), (24, -50)),
         view("front"),
         {"op": "symmetrize", "line": [[0, -150], [0, 200]], "keep": [20, 60]},
         view("right"),
         {"op": "deform_articulate", "joint": [-53, 2], "bone_end": [-76, -22], "to": [-84, 4], "band": 14},
         view("front"),
         fill("elephant", "eye_l", ellipse(-20, 84, 3.5, 4.5, 10), BLACK),
         fill("elephant", "eye_r", ellipse(20, 84, 3.5, 4.5, 10), BLACK),
         fill("elephant", "inner_ear_l", egg(-70, 76, 22, 30, 0.1), pink),
         fill("elephant", "inner_ear_r", egg(70, 76, 22, 30, 0.1), pink)]
    for i, x in enumerate([-38, -32, -26, 26, 32, 38]):
        s.append(fill("elephant", "nail_%d" % i, ellipse(x, -60, 2.5, 3, 8), nail))
    s += [{"op": "seam", "joins": "elephant"}]
    return s + suggest("elephant") + finish("elephant", auto_darts=True)


@toy
def owl():
    """Owl, 165 mm: egg body inflated, cone ear tufts, wings inflated at the sides, ball feet; seven
    parts merged, made symmetric, the face refined and a beak pulled out (disk), the belly smoothed
    locally; eyes, beak and feathers painted. Outline seam, a closed face seam drawn in the front view,
    then suggest_seams completes them."""
    brown, tan, wing_c = "#8b6b4a", "#e9d5b5", "#6b4f35"
    s = [view("front"),
         sketch("c_body", egg(0, 0, 55, 70, 0.1)), inflate("owl", "c_body", 0.8, brown, 3),
         prim("tuft_r", "cone", [20, 28, 12], [30, 64, 0], brown, 1.5),
         {"op": "transform", "object": "tuft_r", "rotate_deg": [0, 0, -20]},
         prim("tuft_l", "cone", [20, 28, 12], [-30, 64, 0], brown, 1.5),
         {"op": "transform", "object": "tuft_l", "rotate_deg": [0, 0, 20]},
         sketch("c_wing_r", egg(54, -6, 17, 40, -0.2)), inflate("wing_r", "c_wing_r", 0.5, wing_c, 2.5),
         {"op": "transform", "object": "wing_r", "translate": [0, 0, 5]},
         sketch("c_wing_l", egg(-54, -6, 17, 40, -0.2)), inflate("wing_l", "c_wing_l", 0.5, wing_c, 2.5),
         {"op": "transform", "object": "wing_l", "translate": [0, 0, 5]},
         prim("foot_r", "sphere", [22, 10, 18], [18, -66, 16], "#f0a030", 1.5),
         {"op": "copy", "object": "foot_r", "id": "foot_l", "translate": [-36, 0, 0]},
         merge((10, 40), (32, 68)),
         merge((-10, 40), (-32, 68)),
         merge((20, 0), (62, -10)),
         merge((-20, 0), (-62, -10)),
         merge((10, -50), (18, -69)),
         merge((-10, -50), (-18, -69)),
         {"op": "symmetrize", "line": [[0, -150], [0, 150]], "keep": [20, 0]},
         view("front"),
         {"op": "refine", "object": "owl", "region": ellipse(0, 22, 44, 24, 16)},
         {"op": "deform_disk", "center": [0, 10], "radius": 9, "drag": [0, 7]},
         {"op": "smooth", "object": "owl", "iterations": 6, "region": ellipse(0, -30, 30, 22, 14)},
         fill("owl", "eye_disc_l", ellipse(-19, 24, 15, 15, 16), tan),
         fill("owl", "eye_disc_r", ellipse(19, 24, 15, 15, 16), tan),
         fill("owl", "eye_l", ellipse(-19, 24, 7, 7, 12), BLACK),
         fill("owl", "eye_r", ellipse(19, 24, 7, 7, 12), BLACK),
         fill("owl", "beak", [[-4, 14], [4, 14], [0, 4]], "#f0a030")]
    for i, (x, y) in enumerate([(-12, -20), (12, -20), (0, -32), (-12, -44), (12, -44)]):
        s.append(curve("owl", "feather_%d" % i, [[x - 6, y + 3], [x, y - 2], [x + 6, y + 3]], tan, 2))
    s += [{"op": "seam", "outline": "owl"},
          {"op": "seam", "closed": True, "points": egg(0, 22, 40, 22, 0.0, 16)},
          {"op": "suggest_seams", "object": "owl", "max_strain": MAX_STRAIN}]
    return s + finish("owl")


@toy
def star():
    """Five-pointed star, 190 mm: outline sketched, the top point pulled longer by a control-point
    drag (the part follows), inflated flat; a face painted. Outline seam: a front and a back piece,
    with auto_darts (the outline alone gives 3.7 %, over the target, and the warning says to add
    darts)."""
    yellow = "#f5c842"
    s = [view("front"),
         sketch("c_star", star_outline(0, 0, 86, 46)),
         inflate("star", "c_star", 0.9, yellow, 2.5),
         {"op": "curve_edit", "curve": "c_star", "move": 1, "to": [0, 96]},
         fill("star", "eye_l", ellipse(-11, 10, 3.5, 5, 10), BLACK),
         fill("star", "eye_r", ellipse(11, 10, 3.5, 5, 10), BLACK),
         fill("star", "cheek_l", ellipse(-20, -2, 5, 3.5, 10), PINK),
         fill("star", "cheek_r", ellipse(20, -2, 5, 3.5, 10), PINK),
         curve("star", "smile", [[-8, -4], [0, -10], [8, -4]], BLACK, 1.5),
         {"op": "seam", "outline": "star"}]
    return s + finish("star", auto_darts=True)


@toy
def ring():
    """Ring (a doughnut, genus 1), 150 mm: an outline and a hole inflated together; pink icing and
    sprinkles painted. Seams: the outline from the front (the outer rim), a closed seam drawn around
    the hole (two annuli), then a stroke across the top of the ring in the front view and another in
    the back view, so each annulus is cut open into a disk; suggest_seams on top of them."""
    dough, icing = "#d9a066", "#f29ac0"
    wavy = []
    for k in range(24):
        t = 2 * math.pi * k / 24
        r = 64 + 4 * math.sin(6 * t)
        wavy.append(r2((r * math.cos(t), r * math.sin(t))))
    s = [view("front"),
         sketch("c_out", ellipse(0, 0, 75, 75, 16)),
         sketch("c_hole", ellipse(0, 0, 28, 28, 12)),
         inflate("ring", "c_out", 0.9, dough, 2.5, holes=["c_hole"]),
         fill("ring", "icing", wavy, icing)]
    for i, (x, y, a) in enumerate([(40, 30, 30), (-44, 22, -20), (10, -48, 80), (-20, 46, 10), (50, -20, -50), (-40, -34, 40)]):
        dx, dy = 5 * math.cos(math.radians(a)), 5 * math.sin(math.radians(a))
        s.append(curve("ring", "sprinkle_%d" % i, [r2((x - dx, y - dy)), r2((x + dx, y + dy))],
                       ["#ffffff", "#5bc0eb", "#fde74c", "#9bc53d", "#e55934", "#fa7921"][i], 2.5))
    # The outline seam keeps the longest silhouette loop only (the outer rim), so the hole's rim is
    # drawn as a closed seam just outside the hole, on the front.
    s += [{"op": "seam", "outline": "ring"},
          {"op": "seam", "closed": True, "points": ellipse(0, 0, 31, 31, 16)},
          {"op": "seam", "points": [[0, 86], [0, 16]]},
          view("back"),
          {"op": "seam", "points": [[0, 86], [0, 16]]}]
    return s + suggest("ring") + finish("ring")


@toy
def spot():
    """spot.obj (the shared test cow, 5,856 triangles) imported at 150 mm, seams by suggest_seams."""
    return [{"op": "import", "id": "spot", "path": "data/spot.obj", "scale_to_mm": 150, "color": "#f2f2f2"},
            {"op": "suggest_seams", "object": "spot", "max_strain": MAX_STRAIN}] + finish("spot")


@toy
def bear_mesh():
    """A scanned-style bear (CGAL's data/meshes/bear_bis.off from Debian's libcgal-demo: closed, 20,188
    triangles) imported at 200 mm, seams by suggest_seams: the issue's 20k-triangle speed case."""
    return [{"op": "import", "id": "bear", "path": "data/bear_bis.off", "scale_to_mm": 200, "color": "#b07840"},
            {"op": "suggest_seams", "object": "bear", "max_strain": MAX_STRAIN}] + finish("bear_mesh")


@toy
def dino_mesh():
    """CGAL's dino.off (Debian libcgal-demo: closed, 7,828 triangles, thin claws) imported at 250 mm,
    seams by suggest_seams."""
    return [{"op": "import", "id": "dino", "path": "data/dino.off", "scale_to_mm": 250, "color": "#6bb45a"},
            {"op": "suggest_seams", "object": "dino", "max_strain": MAX_STRAIN}] + finish("dino_mesh")


def main():
    for name, fn in TOYS.items():
        recipe = {"easytoy_recipe": 1, "description": " ".join(fn.__doc__.split()), "steps": fn()}
        with open(os.path.join(HERE, name + ".json"), "w") as f:
            json.dump(recipe, f, indent=1)
            f.write("\n")
    print("wrote %d recipes" % len(TOYS))


if __name__ == "__main__":
    main()
