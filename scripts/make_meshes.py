#!/usr/bin/env python3
"""Writes the project's mesh objects (assets/objects/meshes/*.obj, docs/objects.md).

Deterministic: no randomness, fixed formatting, so a rerun gives the same bytes (and the convex
decomposition caches beside the meshes, keyed by the files' content, stay valid).

    python3 scripts/make_meshes.py            # writes into assets/objects/meshes/
    python3 scripts/make_meshes.py --out DIR

Meshes are closed, outward-oriented triangle surfaces in metres, in the object frame of their
object file (x along the handle axis).
"""
import argparse
import math
import os


class Mesh:
    def __init__(self):
        self.groups = []  # (name, vertices, triangles)

    def group(self, name):
        self.groups.append((name, [], []))
        return self.groups[-1]

    def text(self, comment):
        out = ["# " + line for line in comment.splitlines()]
        base = 1
        for name, verts, tris in self.groups:
            out.append("o " + name)
            out += ["v %.6f %.6f %.6f" % v for v in verts]
            out += ["f %d %d %d" % (a + base, b + base, c + base) for a, b, c in tris]
            base += len(verts)
        return "\n".join(out) + "\n"


def revolve(group, profile, segments):
    """Surface of revolution about x of a profile [(x, r), ...] whose first and last points lie on
    the axis (r = 0): a closed surface. The profile runs from one pole to the other so that, seen
    from outside, the triangles are counter-clockwise."""
    _, verts, tris = group
    assert profile[0][1] == 0 and profile[-1][1] == 0
    first = len(verts)
    verts.append((profile[0][0], 0.0, 0.0))
    rings = []
    for x, r in profile[1:-1]:
        ring = []
        for k in range(segments):
            a = 2 * math.pi * k / segments
            ring.append(len(verts))
            verts.append((x, r * math.cos(a), r * math.sin(a)))
        rings.append(ring)
    last = len(verts)
    verts.append((profile[-1][0], 0.0, 0.0))
    n = segments
    for k in range(n):
        tris.append((first, rings[0][(k + 1) % n], rings[0][k]))
    for ra, rb in zip(rings, rings[1:]):
        for k in range(n):
            a0, a1, b0, b1 = ra[k], ra[(k + 1) % n], rb[k], rb[(k + 1) % n]
            tris.append((a0, a1, b1))
            tris.append((a0, b1, b0))
    for k in range(n):
        tris.append((last, rings[-1][k], rings[-1][(k + 1) % n]))


def sweep(group, rings_pts, close_ends=True):
    """Tube through rings of equal size (each a list of points, counter-clockwise seen from the
    start of the tube looking along it), closed by fans at both ends."""
    _, verts, tris = group
    idx = []
    for ring in rings_pts:
        idx.append(list(range(len(verts), len(verts) + len(ring))))
        verts.extend(ring)
    n = len(rings_pts[0])
    for ra, rb in zip(idx, idx[1:]):
        for k in range(n):
            a0, a1, b0, b1 = ra[k], ra[(k + 1) % n], rb[k], rb[(k + 1) % n]
            tris.append((a0, b1, a1))
            tris.append((a0, b0, b1))
    if close_ends:
        for ring, flip in ((idx[0], False), (idx[-1], True)):
            c = len(verts)
            pts = [verts[i] for i in ring]
            verts.append(tuple(sum(p[j] for p in pts) / len(pts) for j in range(3)))
            for k in range(n):
                a, b = ring[k], ring[(k + 1) % n]
                tris.append((c, a, b) if not flip else (c, b, a))


def ridged_handle(ridge_amplitude_m=0.0015, rings=209, segments=48):
    """Screwdriver handle along x from -0.12 m (butt) to 0 (ferrule): tapering 16.5 -> 14.5 mm
    radius, with circumferential ridges every 40 mm (2 taxels of the thesis's 20 mm matrix), so
    the 8 x 8 sensor resolves them. 209 rings x 48 segments: 20 064 triangles."""
    x0, x1, period = -0.12, 0.0, 0.040
    profile = [(x0, 0.0)]
    for i in range(rings):
        x = x0 + (x1 - x0) * i / (rings - 1)
        taper = 0.0165 + (0.0145 - 0.0165) * (x - x0) / (x1 - x0)
        r = taper + ridge_amplitude_m * math.cos(2 * math.pi * (x - x0 - 0.5 * period) / period)
        # Round the two ends off over 4 mm so the caps meet the ridges smoothly.
        edge = min(x - x0, x1 - x) / 0.004
        if edge < 1:
            r *= math.sqrt(max(0.0, edge * (2 - edge))) * 0.3 + 0.7
        profile.append((x, r))
    profile.append((x1, 0.0))
    m = Mesh()
    revolve(m.group("handle"), profile, segments)
    return m


def mug(segments=64):
    """Mug lying along x (its opening towards +x), 8 cm across, 9.5 cm tall, 4 mm wall, 6 mm
    bottom, with a D-shaped handle in the x-y plane on the +y side (so the jaws close on the
    body along z)."""
    x0, x1 = -0.0475, 0.0475
    ro, ri, bottom = 0.040, 0.036, 0.006
    profile = [(x0, 0.0), (x0, ro - 0.002), (x0 + 0.002, ro), (x1, ro), (x1, ri), (x0 + bottom, ri), (x0 + bottom, 0.0)]
    m = Mesh()
    revolve(m.group("body"), profile, segments)
    # Handle: a tube of 5 mm radius along a half-ellipse from the wall out to y = 0.068; its ends sit
    # inside the wall (y = 0.038, mid-wall), so the two closed surfaces overlap there.
    tube_r, n_ring, n_arc = 0.005, 16, 40
    cy, ay, ax = 0.038, 0.030, 0.030
    rings = []
    for i in range(n_arc + 1):
        t = math.pi * i / n_arc  # 0 .. pi from the +x end to the -x end
        c = (ax * math.cos(t), cy + ay * math.sin(t), 0.0)
        tangent = (-ax * math.sin(t), ay * math.cos(t), 0.0)
        tl = math.hypot(tangent[0], tangent[1])
        tangent = (tangent[0] / tl, tangent[1] / tl, 0.0)
        normal = (tangent[1], -tangent[0], 0.0)  # in-plane, perpendicular to the tangent
        ring = []
        for k in range(n_ring):
            a = 2 * math.pi * k / n_ring
            # (normal, z) spans the ring plane; (normal x z) = -tangent keeps rings consistent.
            ring.append(tuple(c[j] + tube_r * (math.cos(a) * normal[j] + math.sin(a) * (1.0 if j == 2 else 0.0)) for j in range(3)))
        rings.append(ring)
    sweep(m.group("handle"), rings)
    return m


def hex_key(across_flats_m=0.005, long_m=0.075, short_m=0.025):
    """L-shaped hex key in the x-y plane: the long arm along x from -long_m to the bend at the
    origin, the short arm along +y; flats face +-z (where the pads press)."""
    rc = 0.5 * across_flats_m / math.cos(math.pi / 6)  # circumradius
    hexagon = [(rc * math.cos(math.pi * k / 3), rc * math.sin(math.pi * k / 3)) for k in range(6)]  # (a, z)
    # Offsets a lie along +y on the long arm, along -x on the short arm; the mitre joins them.
    start = [(-long_m, a, z) for a, z in hexagon]
    bend = [(-a, a, z) for a, z in hexagon]
    end = [(-a, short_m, z) for a, z in hexagon]
    m = Mesh()
    sweep(m.group("hex_key"), [start, bend, end])
    return m


def orient_outward(mesh):
    """Flips a group whose signed volume is negative (the sweep's winding depends on its path)."""
    for gi, (name, verts, tris) in enumerate(mesh.groups):
        vol = 0.0
        for a, b, c in tris:
            (ax, ay, az), (bx, by, bz), (cx, cy, cz) = verts[a], verts[b], verts[c]
            vol += ax * (by * cz - bz * cy) - ay * (bx * cz - bz * cx) + az * (bx * cy - by * cx)
        if vol < 0:
            mesh.groups[gi] = (name, verts, [(a, c, b) for a, b, c in tris])
    return mesh


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default=os.path.join(here, "..", "assets", "objects", "meshes"))
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)
    items = {
        "ridged_handle.obj": (ridged_handle(), "Ridged screwdriver handle (scripts/make_meshes.py), metres, object frame."),
        "mug.obj": (mug(), "Mug lying along x with its handle towards +y (scripts/make_meshes.py), metres."),
        "hex_key.obj": (hex_key(), "5 mm L-shaped hex key in the x-y plane (scripts/make_meshes.py), metres."),
    }
    for name, (mesh, comment) in items.items():
        path = os.path.join(args.out, name)
        text = orient_outward(mesh).text(comment)
        with open(path + ".tmp", "w", newline="\n") as f:
            f.write(text)
        os.replace(path + ".tmp", path)
        tris = sum(len(g[2]) for g in mesh.groups)
        print("%s: %d triangles" % (os.path.relpath(path), tris))


if __name__ == "__main__":
    main()
