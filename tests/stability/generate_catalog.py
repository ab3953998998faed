# One-off generator of tests/stability/ (the files are committed; this is not needed to run).
import json, math, os
out = os.path.dirname(os.path.abspath(__file__))
cases = []
def scene(light, objects):
    return {"light": {"position": light}, "objects": objects}
def circle(c, r, R=1.0, n=None):
    o = {"type": "circle", "center": c, "radius": r}
    if R != 1.0: o["reflectance"] = R
    if n: o["normal"] = n
    return o
def sphere(c, r, R=1.0):
    o = {"type": "sphere", "center": c, "radius": r}
    if R != 1.0: o["reflectance"] = R
    return o
def add(name, what, sc, extent, size=(128, 128), bound=1e-3, why="float32 rounding only"):
    fn = name + ".json"
    with open(os.path.join(out, fn), "w") as f:
        json.dump(sc, f); f.write("\n")
    cases.append({"name": name, "what": what, "scene": fn, "extent": extent, "size": list(size),
                  "bound": bound, "bound_why": why})
def box(cx, cz, half):
    return [cx - half, cz - half, cx + half, cz + half]

d, r = 2.0, 0.5
# 1. Light approaching the disc's plane: h = d - yl, h/d = 1e-2 ... 1e-7. Patch center
# xs = -d xl/h, radius r1 = r (2d - yl)/h; the "edge" extents hold the whole patch.
for k in range(2, 8):
    q = 10.0 ** -k
    yl = d * (1 - q); h = d - yl
    xl, zl = 0.2, 0.1
    xs, zs, r1 = -d * xl / h, -d * zl / h, r * (2 * d - yl) / h
    why = "float32 rounding only"
    if k >= 6:
        why = ("float32 rounding of yl and d moves the patch's far edge (r1 ~ r d/h: the light's height "
               "over the disc has under 7 bits in float32), so the lit masks' IoU drops (0.9 at 1e-6, 0.7 "
               "at 1e-7); the far edge carries E ~ 1/rho^3, so rel-L1 stays under 1e-3")
    add(f"circle_h1e-{k}_edge", f"light below the disc, h/d = 1e-{k}; the whole patch (r1 = {r1:.3g})",
        scene([xl, yl, zl], [circle([0, d, 0], r)]), box(xs, zs, 1.2 * r1), why=why)
add("circle_h1e-7_near", "light below the disc, h/d = 1e-7; the floor under the disc (all lit)",
    scene([0.2, d * (1 - 1e-7), 0.1], [circle([0, d, 0], r)]), box(0, 0, 4))
# Where float32 rounds yl and d to the same value (d = 1.05: float(1.05) == float(1.05 (1 - 1e-7))):
# without the host's guard (host/draw/float_guard.hpp) the GPU showed no reflection at all.
add("circle_h1e-7_tie", "h/d = 1e-7 with d = 1.05, where float32 rounds yl and d alike",
    scene([0.2, 1.05 * (1 - 1e-7), 0.1], [circle([0, 1.05, 0], r)]), box(0, 0, 4))
# 2. Light at floor level.
for yl, tag in ((1e-6, "1e-6"), (1e-30, "1e-30")):
    add(f"circle_floor_level_{tag}", f"light at yl = {tag} under the disc",
        scene([0.3, yl, 0.2], [circle([0, d, 0], r)]), box(-0.3, -0.2, 1.5))
    add(f"sphere_floor_level_{tag}", f"light at yl = {tag} under the sphere",
        scene([0.3, yl, 0.0], [sphere([0, d, 0], r)]), box(0, 0, 6))
# 3. Far from the origin: the base scenes moved by (o, 0, -o); extent around the object.
for o, tag in ((1e4, "1e4"), (1e5, "1e5"), (1e6, "1e6")):
    add(f"circle_offset_{tag}", f"disc and light moved by ({tag}, 0, -{tag})",
        scene([o + 0.3, 1.0, -o + 0.2], [circle([o, d, -o], r)]), box(o - 0.6, -o - 0.4, 2.0))
    add(f"sphere_offset_{tag}", f"sphere and light moved by ({tag}, 0, -{tag})",
        scene([o + 0.3, 0.8, -o + 0.2], [sphere([o, d, -o], r)]), box(o, -o, 6.0))
# 4. Tiny and huge scales: every length times s (r = 1e-4, 1e4); E scales as 1/s^2.
for s, tag in ((2e-4, "1e-4"), (2e4, "1e4")):
    add(f"circle_scale_{tag}", f"disc scene scaled so r = {tag}",
        scene([0.3 * s, 1.0 * s, 0.2 * s], [circle([0, d * s, 0], r * s)]), [v * s for v in box(-0.6, -0.4, 2.0)])
    add(f"sphere_scale_{tag}", f"sphere scene scaled so r = {tag}",
        scene([0.3 * s, 0.8 * s, 0.2 * s], [sphere([0, d * s, 0], r * s)]), [v * s for v in box(0, 0, 6.0)])
# 5. Grazing light far to the side (|xl| >> d): the patch lands far from the disc.
for xl, tag in ((-200.37, "1e2"), (-20000.37, "1e4")):
    yl = 1.0; h = d - yl
    xs, r1 = -d * xl / h, r * (2 * d - yl) / h
    bound, why = 1e-3, "float32 rounding only"
    if tag == "1e4":
        why = ("float32 rounding only, since the host computes each light x disc pair's patch circle in "
               "double (glsl/floor/circle_patches.glsl); the per-fragment forms in float32 (fwd32 / inv32) "
               "cannot hold the scene: disc and light round by 2e-3 at 4e4 from the map, 3.8e-3 / 6.9e-3 "
               "of the lit area")
    add(f"circle_grazing_{tag}", f"light at xl = {xl:g} (|xl|/d = {abs(xl)/d:.3g}); patch at xs = {xs:.7g}",
        scene([xl, yl, 0.0], [circle([0, d, 0], r)]), box(xs, 0, 1.3 * r1), bound=bound, why=why)
    add(f"sphere_grazing_{tag}", f"light at xl = {xl:g} beside the sphere",
        scene([xl, yl, 0.0], [sphere([0, d, 0], r)]), box(0, 0, 6.0))
# 6. Sphere, light almost touching: D = r (1 + 1e-6), below and beside.
add("sphere_touching_below", "light under the sphere at D = r (1 + 1e-6)",
    scene([0, d - r * (1 + 1e-6), 0], [sphere([0, d, 0], r)]), box(0, 0, 6.0))
add("sphere_touching_side", "light beside the sphere at D = r (1 + 1e-6)",
    scene([r * (1 + 1e-6), d, 0], [sphere([0, d, 0], r)]), box(0, 0, 6.0))
add("sphere_touching_1e-7", "light under the sphere at D = r (1 + 1e-7): float32 rounds D to r",
    scene([0, d - r * (1 + 1e-7), 0], [sphere([0, d, 0], r)]), box(0, 0, 6.0))
# 7. |xl| = r exactly: the paper's singular case (a vertical tangent).
add("sphere_xl_eq_r", "|xl - xc| = r exactly (the slope form's vertical tangent)",
    scene([r, 1.0, 0.0], [sphere([0, d, 0], r)]), box(0, 0, 6.0))
add("sphere_xl_eq_r_unit", "the paper's setting r = 1, xl = 1",
    scene([1.0, 1.0, 0.0], [sphere([0, 3.0, 0], 1.0)]), box(0, 0, 8.0))
# 8. Light, sphere center and a floor sample point collinear (the extent puts a sample at x = z = 0).
e = 0.125 / 32
add("sphere_collinear", "light, center and a floor sample on one vertical line",
    scene([0, 1.0, 0], [sphere([0, d, 0], r)]), [-2 - e, -2 - e, 2 - e, 2 - e])
add("circle_collinear", "light, disc center and a floor sample on one vertical line",
    scene([0, 1.0, 0], [circle([0, d, 0], r)]), [-2 - e, -2 - e, 2 - e, 2 - e])
# 9. Reflectance 0.
add("reflectance_0", "a disc and a sphere of reflectance 0 (and a lit disc beside them)",
    scene([0.3, 1.0, 0.2], [circle([0, d, 0], r, R=0.0), sphere([3, d, 0], r, R=0.0), circle([-3, d, 0], r)]),
    box(0, 0, 6.0))
# 10. A tilted disc seen edge-on by the light: exactly in its plane, and nearly.
n = [1.0, -1.0, 0.0]  # plane y = x + 2 through (0, 2, 0); it meets the floor at x = -2
add("tilted_edge_on", "light exactly in a 45-degree disc's plane",
    scene([1.0, 3.0, 0.0], [circle([0, d, 0], r, n=n)]), box(-2, 0, 1.0))
for delta, tag in ((1e-2, "1e-2"), (1e-4, "1e-4")):
    # Move the light off the plane by delta along the unit normal.
    u = 1 / math.sqrt(2)
    add(f"tilted_near_edge_on_{tag}", f"light {tag} off a 45-degree disc's plane",
        scene([1.0 + delta * u, 3.0 - delta * u, 0.0], [circle([0, d, 0], r, n=n)]), box(-2, 0, 1.0))
# 11. A blocker that grazes a path (docs/physics.md "Occlusion"): touching does not block, so the
# map is the disc's alone (the GPU floor pass, which occludes too, must match it). The disc's
# beam leaves its rim point (r, d, 0) along (1, -2, 0)/sqrt(5), from L' = (0, 3, 0).
s5 = math.sqrt(5.0)
g = [r + 0.8 / s5, d - 1.6 / s5]  # a point of that edge ray, 0.8 below the rim
# A sphere of radius 0.2 tangent to the beam's surface from outside, at g.
add("occlusion_sphere_tangent", "a sphere tangent to the outside of a disc's reflected beam (touching: no block)",
    scene([0.0, 1.0, 0.0], [circle([0, d, 0], r), sphere([g[0] + 0.2 * 2 / s5, g[1] + 0.2 / s5, 0.0], 0.2)]),
    box(0, 0, 2.5))
# A horizontal disc in the plane through g whose rim touches the beam's cross-section at g.
add("occlusion_disc_edge", "a disc whose rim touches a disc's reflected beam from outside (no block)",
    scene([0.0, 1.0, 0.0], [circle([0, d, 0], r), circle([g[0] + 0.3, g[1], 0.0], 0.3, n=[0, 1, 0])]),
    box(0, 0, 2.5))
with open(os.path.join(out, "catalog.json"), "w") as f:
    json.dump({"cases": cases}, f, indent=1); f.write("\n")
print(len(cases), "cases")
