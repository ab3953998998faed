# One-off generator of tests/stability/ (the files are committed; this is not needed to run).
import json, math, os
out = os.path.dirname(os.path.abspath(__file__))
cases = []
def scene(light, objects, radius=None, occlusion=None):
    lt = {"position": light}
    if radius is not None: lt["radius"] = radius
    sc = {"light": lt, "objects": objects}
    if occlusion is not None: sc["occlusion"] = occlusion
    return sc
def polygon(vs, R=1.0):
    o = {"type": "polygon", "vertices": vs}
    if R != 1.0: o["reflectance"] = R
    return o
def cylinder(c, axis, r, h, R=1.0, side=None):
    o = {"type": "cylinder", "center": c, "axis": axis, "radius": r, "height": h}
    if R != 1.0: o["reflectance"] = R
    if side: o["side"] = side
    return o
def cone(c, axis, radii, h, R=1.0, side=None):
    o = {"type": "cone", "center": c, "axis": axis, "height": h, "radii": radii}
    if R != 1.0: o["reflectance"] = R
    if side: o["side"] = side
    return o
def circle(c, r, R=1.0, n=None):
    o = {"type": "circle", "center": c, "radius": r}
    if R != 1.0: o["reflectance"] = R
    if n: o["normal"] = n
    return o
def sphere(c, r, R=1.0):
    o = {"type": "sphere", "center": c, "radius": r}
    if R != 1.0: o["reflectance"] = R
    return o
def add(name, what, sc, extent, size=(128, 128), bound=1e-3, why="float32 rounding only", point_bound=None,
        filter=False):
    fn = name + ".json"
    with open(os.path.join(out, fn), "w") as f:
        json.dump(sc, f); f.write("\n")
    cases.append({"name": name, "what": what, "scene": fn, "extent": extent, "size": list(size),
                  "bound": bound, "bound_why": why})
    if point_bound is not None: cases[-1]["point_bound"] = point_bound
    if filter: cases[-1]["filter"] = True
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
    [-12.0, -6.0, 6.0, 6.0])  # the lit disc's patch is about (-9.6, -0.4), r1 = 1.5 (box(0, 0, 6) missed it)
# 10. A tilted disc seen edge-on by the light: exactly in its plane, and nearly.
n = [1.0, -1.0, 0.0]  # plane y = x + 2 through (0, 2, 0); it meets the floor at x = -2
add("tilted_edge_on", "light exactly in a 45-degree disc's plane",
    scene([1.0, 3.0, 0.0], [circle([0, d, 0], r, n=n)]), box(-2, 0, 1.0))
for delta, tag in ((1e-2, "1e-2"), (1e-4, "1e-4")):
    # Move the light off the plane by delta along the unit normal. At 1e-4 the rays graze the disc
    # and land in a strip ~4e-4 wide beside the plane's floor line x = -2, which box(-2, 0, 1.0)'s
    # lattice missed (its map was all 0): the extent is that strip.
    u = 1 / math.sqrt(2)
    extent, bound, why = box(-2, 0, 1.0), 1e-3, "float32 rounding only"
    if delta == 1e-4:
        extent, bound = [-2.0, -1.8, -1.9993, 1.8], 5e-3
        why = ("known limit of float32: b = (F - P).n rounds by ~eps |F - P| ~ 1.7e-7 against a = (L - P).n = 1e-4, "
               "so s = b/(a + b) moves by ~2e-4 and Q0 = F + s v by ~8e-4 along the plane (|v| ~ 4), 1.6e-3 of the "
               "disc: its edge moves (measured 3.4e-3, rel-max 0.13)")
    add(f"tilted_near_edge_on_{tag}", f"light {tag} off a 45-degree disc's plane" +
        (": a strip 4e-4 wide" if delta == 1e-4 else ""),
        scene([1.0 + delta * u, 3.0 - delta * u, 0.0], [circle([0, d, 0], r, n=n)]), extent, bound=bound, why=why)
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
# 12. Lights with a size (issue 11; docs/physics.md "Lights with a size"). The GPU evaluates the
# disc's closed form (circle_irradiance_sized); the reference's exact map integrates the cone, so
# the GPU's error holds the closed form's model error (closed/exact) beside float32's rounding.
# Maps of 32^2: the exact cone quadrature costs ~1 ms a point (the catalog stays ~1 min on two cores).
SIZED = (32, 32)
# Inside the patch (r1 = 1.5 about (-0.6, -0.4)): at the rim the reference's cone quadrature at
# rho = 1e-7 costs ~4 ms a point (its tolerance, 1e-9 of pi sin^2(beta), is below rounding, so it
# runs to its depth limit: 2 min for a 16^2 map); the closed form at the rim is checked against the
# point light in tests/unit/test_stability_precise.cpp.
add("sized_radius_1e-7", "a light of radius 1e-7 under the disc, inside the patch: must equal the point light",
    scene([0.3, 1.0, 0.2], [circle([0, d, 0], r)], radius=1e-7), box(-0.6, -0.4, 1.0), size=SIZED,
    point_bound=1e-6)
# The light sphere's top 1e-6 of its radius under the disc's plane (|(L - P).n| = rho (1 + 1e-6)).
rho = 0.8
add("sized_touching_plane", "a light of radius 0.8 whose sphere comes within 8e-7 of the disc's plane",
    scene([0.2, d - rho * (1 + 1e-6), 0.1], [circle([0, d, 0], r)], radius=rho), box(-0.4, -0.2, 3.0), size=SIZED,
    bound=0.05, why="known limit, the closed form's model error at rho/|L - P| ~ 1 (closed/exact, measured 3.3e-2; "
    "sized_light.hpp measures it to rho/|L - P| = 0.3): the cone's trace is far from the circle the closed form "
    "takes; float32 adds ~1e-6")
# A light sphere 3.9 times the disc's radius, just under it (gap 1e-4).
rho = 1.9499
add("sized_huge_under", "a light of radius 1.95 (3.9 r) just under the disc (its top 1e-4 below the plane)",
    scene([0.1, 4.0 - 1.95, 0.0], [circle([0, 4.0, 0], r)], radius=rho), box(-0.2, 0, 4.0), size=SIZED,
    bound=0.2, why="known limit, the closed form's model error with the light far larger than the disc "
    "(closed/exact, measured 0.16): the patch is all penumbra; float32 adds ~1e-6")
# A plate lit by a light of a size: the reference's exact map integrates the cone through the
# outline; the long-double twin checks the closed form (polygon_irradiance_sized).
add("sized_polygon", "a square plate lit by a light of radius 0.05 (rho/|L - P| = 0.05)",
    scene([0.3, 1.0, 0.2], [polygon([[-0.5, 2, -0.5], [0.5, 2, -0.5], [0.5, 2, 0.5], [-0.5, 2, 0.5]])], radius=0.05),
    box(-0.6, -0.4, 2.0), size=SIZED, bound=2e-5,
    why=("the closed form's own error, not rounding: the GPU floor pass draws the plate by "
         "polygon_irradiance_sized (its closed form, which the long-double twin checks), measured 3.4e-6 "
         "against the reference's exact integral (closed/exact 5.9e-6; the point formula, vs point, 5.4e-2)"))
# 13. Polygons (issue 12; docs/physics.md "Polygon"): the GPU's exact map is the inverse test per
# fragment; the paper's map the vertices' floor images from L' computed in double on the host.
sq = lambda y, hw=0.5: [[-hw, y, -hw], [hw, y, -hw], [hw, y, hw], [-hw, y, hw]]
t = 1e-3  # nearly edge-on: the plate's normal 1e-3 rad from horizontal
add("polygon_nearly_edge_on", "a square plate whose normal is 1e-3 from horizontal (seen nearly edge-on)",
    scene([0.3, 1.0, 0.1], [polygon([[-0.5, 2 - t, -0.5], [0.5, 2 - t, -0.5], [0.5, 2 + t, 0.5], [-0.5, 2 + t, 0.5]])]),
    box(0, 0, 4.0))
# The whole patch is 1e4 / 1e6 wide: the guard of polygon_grazing_1e4 takes these from their
# characteristic points too (h1e-6: 1.5e-4 rel-L1 by the per-fragment test, 1e-5 with the guard).
for k in (4, 6):
    q = 10.0 ** -k
    yl = d - q * d; h = d - yl
    xl, zl = 0.2, 0.1
    r1 = 0.7 * (2 * d - yl) / h
    add(f"polygon_h1e-{k}_edge", f"light 1e-{k} d under a quadrilateral's plane; the whole patch (~{r1:.3g})",
        scene([xl, yl, zl], [polygon([[-0.5, 2, -0.4], [0.6, 2, -0.5], [0.4, 2, 0.6], [-0.5, 2, 0.5]])]),
        box(-d * xl / h, -d * zl / h, 1.2 * r1))
add("polygon_h1e-6_near", "light 1e-6 d under a quadrilateral's plane; the floor under it (all lit)",
    scene([0.2, d * (1 - 1e-6), 0.1], [polygon([[-0.5, 2, -0.4], [0.6, 2, -0.5], [0.4, 2, 0.6], [-0.5, 2, 0.5]])]),
    box(0, 0, 4.0))
# Slivers: the patch is the sliver magnified (2 d - yl)/(d - yl) = 3 times; the extent holds it.
add("polygon_sliver_20", "a sliver triangle 20:1", scene([0.1, 1.0, 0.0], [polygon([[-1, 2, 0], [1, 2, 0.05], [1, 2, 0.15]])]),
    [-3.5, -0.5, 3.5, 1.0])
add("polygon_sliver_1e3", "a sliver triangle 1000:1 (2e-3 wide: its patch a few pixels)",
    scene([0.1, 1.0, 0.0], [polygon([[-1, 2, 0], [1, 2, 0.001], [1, 2, 0.003]])]), [-3.5, -0.05, 3.5, 0.05], size=(128, 32))
add("polygon_nearly_degenerate", "a triangle with a 1e-4 rad corner (one vertex 1e-4 off the opposite side's line)",
    scene([0.1, 1.0, 0.0], [polygon([[-1, 2, 0], [1, 2, 0], [0.9, 2, 1e-4]])]), [-3.5, -0.02, 3.5, 0.02], size=(128, 32))
c16 = [[0.5 * math.cos(2 * math.pi * i / 16), 2.0, 0.5 * math.sin(2 * math.pi * i / 16)] for i in range(16)]
add("polygon_16gon", "a regular 16-gon (the most vertices a polygon has)", scene([0.3, 1.0, 0.2], [polygon(c16)]),
    box(-0.6, -0.4, 2.0))
add("polygon_16gon_tilted", "a 16-gon tilted 30 degrees, light beside",
    scene([0.9, 1.2, 0.2], [polygon([[v[0] * math.cos(0.5236), 2.0 + v[0] * math.sin(0.5236), v[2]] for v in c16])]),
    box(-1.5, 0, 3.0))
for o, tag in ((1e4, "1e4"), (1e6, "1e6")):
    add(f"polygon_offset_{tag}", f"square plate and light moved by ({tag}, 0, -{tag})",
        scene([o + 0.3, 1.0, -o + 0.2], [polygon([[o + v[0], v[1], -o + v[2]] for v in sq(2.0)])]),
        box(o - 0.6, -o - 0.4, 2.0))
xl = -20000.37; yl = 1.0; h = d - yl
add("polygon_grazing_1e4", f"light at xl = {xl:g} beside a square plate; patch at xs = {-d * xl / h:.7g}",
    scene([xl, yl, 0.0], [polygon(sq(2.0))]), box(-d * xl / h, 0, 1.3 * 0.5 * 1.5 * (2 * d - yl) / h),
    why=("float32 rounding only, since the host's guard (host/draw/float_guard.hpp, polygons_need_host_patches) "
         "takes the plate from its characteristic points computed in double: the per-fragment inverse test in "
         "float32, with plate and light 4e4 and 6e4 from the map's center, moved the patch's edge by ~4e-3 of its "
         "size (5.2e-3 rel-L1 before the guard)"))
add("polygon_light_in_plane", "light exactly in a tilted plate's plane (no reflection)",
    scene([1.0, 3.0, 0.0], [polygon([[-0.35, 1.65, -0.5], [0.35, 2.35, -0.5], [0.35, 2.35, 0.5], [-0.35, 1.65, 0.5]])]),
    box(-2, 0, 1.0))
# Where float32 rounds yl and the plate's height alike (d = 1.05, as circle_h1e-7_tie): without the
# host's guard (host/draw/float_guard.hpp, float_plane_point) the GPU showed no reflection at all.
add("polygon_h1e-7_tie", "light 1e-7 d under a square plate at d = 1.05, where float32 rounds yl and d alike",
    scene([0.2, 1.05 * (1 - 1e-7), 0.1], [polygon(sq(1.05))]), box(0, 0, 4))
# 14. Cylinders (issue 12; docs/physics.md "Cylinder"): the exact form under both methods, the
# in-plane solver of the sphere per fragment in float32.
add("cylinder_axis_horizontal", "a horizontal can under a light below it",
    scene([0.3, 1.0, 0.2], [cylinder([0, 2, 0], [1, 0, 0], 0.4, 2.0)]), box(0, 0, 6.0))
add("cylinder_axis_vertical", "a vertical can, light beside it",
    scene([1.0, 1.5, 0.2], [cylinder([0, 1.5, 0], [0, 1, 0], 0.4, 1.5)]), box(0, 0, 6.0))
add("cylinder_axis_oblique", "an oblique can (axis (1, 1, 0.5)), light below",
    scene([0.2, 0.8, 0.9], [cylinder([0, 2, 0], [1, 1, 0.5], 0.3, 1.5)]), box(0, 0, 6.0))
add("cylinder_axis_almost_vertical", "a can whose axis is 1e-6 rad from vertical",
    scene([0.8, 1.0, 0.0], [cylinder([0, 1.5, 0], [1e-6, 1, 0], 0.4, 2.0)]), box(0, 0, 6.0))
add("cylinder_light_touching_below", "light 1e-7 under a horizontal can's surface",
    scene([0.0, 1.6 - 1e-7, 0.0], [cylinder([0, 2, 0], [1, 0, 0], 0.4, 2.0)]), box(0, 0, 6.0))
add("cylinder_light_touching_side", "light 1e-7 beside a horizontal can's surface (at its height)",
    scene([0.0, 2.0, 0.4 + 1e-7], [cylinder([0, 2, 0], [1, 0, 0], 0.4, 2.0)]), box(0, 1.0, 6.0))
# Where float32 rounds the light's distance from the axis to the radius (1e-8 r outside): without
# the host's guard (float_cylinder_radius) the shader saw the light on the surface, no reflection.
add("cylinder_light_touching_1e-8", "light 1e-8 r under a horizontal can's surface: float32 rounds its distance to r",
    scene([0.0, 1.6 - 0.4e-8, 0.0], [cylinder([0, 2, 0], [1, 0, 0], 0.4, 2.0)]), box(0, 0, 6.0))
# F far out: a low light beside a horizontal can throws its light along the floor, the extent
# 100 to 300 from the can.
add("cylinder_far_out", "floor points 100 to 300 from the can (a low light beside it)",
    scene([0.0, 0.5, -1.0], [cylinder([0, 2, 0], [1, 0, 0], 0.4, 2.0)]), [-100, 100, 100, 300])
for o, tag in ((1e4, "1e4"), (1e6, "1e6")):
    add(f"cylinder_offset_{tag}", f"horizontal can and light moved by ({tag}, 0, -{tag})",
        scene([o + 0.3, 1.0, -o + 0.2], [cylinder([o, 2, -o], [1, 0, 0], 0.4, 2.0)]), box(o, -o, 6.0))
# 15. Blockers that graze paths (issue 13; docs/physics.md "Occlusion"). The long-double twin
# occludes with its own segment tests (ld); the GPU floor pass occludes with its float32 ones.
# A sphere whose silhouette cuts the disc's beam: the shadow edge is the paths tangent to it.
add("occlusion_sphere_shadow_edge", "a sphere half in a disc's reflected beam (paths tangent to it at the shadow's edge)",
    scene([0.0, 1.0, 0.0], [circle([0, d, 0], r), sphere([0.45, 1.2, 0.0], 0.2)]), box(0, 0, 2.5))
# A horizontal disc whose rim crosses a disc's beam: paths through its edge.
add("occlusion_disc_blocker_rim", "a disc whose rim crosses a disc's reflected beam (paths through the edge)",
    scene([0.0, 1.0, 0.0], [circle([0, d, 0], r), circle([0.6, 0.8, 0.0], 0.4, n=[0, 1, 0])]), box(0, 0, 2.5))
# The tangent sphere of occlusion_sphere_tangent moved 1e-9 into the beam: a sliver of paths, 1e-9
# wide, enters it; double and long double must agree that (almost) nothing is blocked.
g2 = [g[0] + (0.2 - 1e-9) * 2 / s5, g[1] + (0.2 - 1e-9) / s5]
add("occlusion_sphere_tangent_1e-9", "a sphere 1e-9 inside a disc's reflected beam (grazing by rounding's size)",
    scene([0.0, 1.0, 0.0], [circle([0, d, 0], r), sphere([g2[0], g2[1], 0.0], 0.2)]), box(0, 0, 2.5))
# A sphere mirror whose incoming light grazes a small sphere between it and the light.
add("occlusion_sphere_mirror_grazed", "a small sphere between a light and a sphere mirror, grazing the light's paths",
    scene([0.0, 0.8, 0.0], [sphere([0, d, 0], r), sphere([0.35, 1.25, 0.0], 0.1)]), box(0, 0, 6.0))
# A plate over a horizontal can, its edge across the can's reflected light.
add("occlusion_polygon_over_cylinder", "a plate under a horizontal can, its edge across the can's light",
    scene([0.2, 0.9, 0.0], [cylinder([0, 2, 0], [0, 0, 1], 0.4, 2.0),
                            polygon([[0.5, 1.1, -0.6], [1.5, 1.1, -0.6], [1.5, 1.1, 0.6], [0.5, 1.1, 0.6]])]),
    box(0, 0, 6.0))
# 16. The real-time pass's filtered edges (issue 11 item 3; docs/physics.md "Filtered edges"):
# "filter" cases run the map pass at one evaluation a pixel with the flat mirrors' edges filtered
# over the grid cell, against its double twin at the pixel centers (host/stability/filtered_map.hpp).
# The footprint on the mirror's plane is h ~ (1 - s) dx / sqrt(3), s = b/(a + b) (a, b: the light's
# and the floor point's distances to the plane); under r/50 the rim is taken as straight.
# A fine grid over the whole patch (r1 = 1.5): h / r ~ 6e-4, the half-plane path at every rim pixel.
add("filter_fine_2048", "filtered edge, 2048^2 over the whole patch: footprint 6e-4 r on the disc (half-plane path)",
    scene([0.3, 1.0, 0.2], [circle([0, d, 0], r)]), box(-0.6, -0.4, 1.6), size=(2048, 2048), filter=True,
    why="float32 rounding only (measured 2.3e-7): the half-plane path takes the rim as straight, no lens, no acos")
# The patch's rim at x = 0.9 seen through pixels of 1e-5 (h / r ~ 4e-6): the edge's offset r - |Q0 - P|
# is a difference of near-equal lengths, its float32 rounding ~ eps |P - o| against h.
add("filter_fine_edge_1e-5", "filtered edge zoomed to pixels of 1e-5 on the patch's rim (footprint 4e-6 r)",
    scene([0.3, 1.0, 0.2], [circle([0, d, 0], r)]), box(0.9, -0.4, 64e-5), filter=True,
    why=("float32 positions, not the filter: the rim's offset r - |Q0 - P| carries ~eps |P - o| ~ 1.3e-7 of "
         "rounding (o the map's center, 2.2 from P), which the projection from L' moves to ~0.06 of a 1e-5 pixel on the "
         "floor: ~1e-3 of the 64 lit columns at most (measured 3.6e-4, rel-max 1.7e-2 at the edge pixels)"))
# A disc of radius 2e-3 at height 10: its patch (r1 = 4e-3) is a fraction of a pixel (0.031), the
# footprint on the mirror's plane (h ~ 8e-3) four times the disc: the lens of two very unequal circles.
add("filter_footprint_over_disc", "filtered edge of a disc (r = 2e-3, 10 up) smaller than the pixel's footprint (4 r)",
    scene([0.3, 1.0, 0.2], [circle([0, 10.0, 0], 2e-3)]), box(-0.333, -0.222, 2.0), filter=True,
    why=("float32 rounding of the few lit pixels' lens areas, each the whole disc inside a footprint 4 times its "
         "radius (measured 1.6e-4)"))
# The light 1e-4 off a 45-degree disc's plane (the scene of tilted_near_edge_on_1e-4): the rays graze
# the disc and land in a strip ~4e-4 wide beside the plane's floor line x = -2, mapped through pixels
# of 5.5e-6 by 0.028 (a footprint 5000:1); a = (L - P).n = 1e-4, s -> 1.
u = 1 / math.sqrt(2)
add("filter_tilted_near_edge_on_1e-4", "filtered edge, light 1e-4 off a 45-degree disc's plane: a strip 4e-4 wide",
    scene([1.0 + 1e-4 * u, 3.0 - 1e-4 * u, 0.0], [circle([0, d, 0], r, n=[1.0, -1.0, 0.0])]),
    [-2.0, -1.8, -1.9993, 1.8], filter=True, bound=5e-3,
    why=("known limit of float32, not of the filter: as tilted_near_edge_on_1e-4 (the same scene and extent, pixel "
         "means: 3.4e-3), Q0 moves by ~8e-4 along the plane (measured 3.5e-3, rel-max 0.15)"))
# A disc whose normal is 1e-3 from horizontal (nearly vertical), the light beside it above its lower
# rim: the floor's pixel carried onto that plane is stretched along the normal (dF.n ~ dx).
add("filter_disc_nearly_vertical", "filtered edge of a disc whose normal is 1e-3 from horizontal, light beside it",
    scene([0.5, 2.2, 0.1], [circle([0, d, 0], r, n=[1.0, -1e-3, 0.0])]), [0.5, -2.0, 4.5, 2.0], filter=True,
    why="float32 rounding only (measured 2.3e-7)")
# A light of radius 1e-7 with the filter: its trace (1e-7) vanishes beside the footprint; must equal the
# point light's filtered map (vs point), the rim included.
add("filter_sized_radius_1e-7", "filtered edge with a light of radius 1e-7: must equal the point light's",
    scene([0.3, 1.0, 0.2], [circle([0, d, 0], r)], radius=1e-7), box(-0.6, -0.4, 1.8), size=(64, 64),
    point_bound=1e-6, filter=True,
    why="float32 rounding only (measured 3.0e-7); vs point 0: the light's trace, 1e-7, is nothing beside the footprint's")
for o, tag in ((1e4, "1e4"), (1e6, "1e6")):
    add(f"filter_offset_{tag}", f"filtered edge, disc and light moved by ({tag}, 0, -{tag})",
        scene([o + 0.3, 1.0, -o + 0.2], [circle([o, d, -o], r)]), box(o - 0.6, -o - 0.4, 1.8), filter=True,
        why="float32 rounding only (measured 2.8e-7): positions relative to the map's center in double, as unfiltered")
# 17. Concave faces (docs/physics.md "Concave faces"): a ring on the floor lit over its rim. The
# reference is the double solver (its roots bisected to the last bit); E is infinite on the caustic,
# so float32 and double disagree in the pixels the fold crosses: the bound is what they cost.
ring = lambda **k: cylinder([0, 0.25, 0], [0, 1, 0], 1.0, 0.5, side="inner", **k)
fold_why = ("the GPU's fold pixels take the 32 x 32 midpoint grid, the reference integrates the 1/sqrt singularity "
            "row by row (measured 2.0e-2); float32 alone: 3.5e-7 (CylinderInner_GL)")
add("concave_ring", "a ring on the floor lit from outside over its rim: its caustic inside",
    scene([1.6, 1.1, 0.3], [ring()]), box(0, 0, 1.1), size=(16, 16), bound=3e-2, why=fold_why)
# The cusp: a light far along +x makes the nephroid's cusp at x = -r/2 on the axis line.
add("concave_ring_cusp", "floor points around the caustic's cusp (light 50 away: the nephroid's cusp)",
    scene([50.0, 30.0, 0.0], [ring()]), box(-0.5, 0.0, 0.05), size=(16, 16), bound=2e-2,
    why="a cusp: three roots meet; the fold pixels' grids (measured 8.5e-3)")
add("concave_light_near_rim_plane", "the light 1e-4 over the rim's plane, outside the ring",
    scene([1.6, 0.5 + 1e-4, 0.3], [ring()]), box(0, 0, 1.1), size=(16, 16), bound=2e-3,
    why="grazing paths over the rim: both maps dark (measured 0)")
add("concave_radius_1e6_offset", "a ring of radius 1e6 moved by (1e6, 0, -1e6), the light over its rim",
    scene([1e6 + 1.6e6, 1.1e6, -1e6 + 0.3e6], [cylinder([1e6, 0.25e6, -1e6], [0, 1, 0], 1e6, 0.5e6, side="inner")]),
    box(1e6, -1e6, 1.1e6), size=(16, 16), bound=3e-2, why="concave_ring's scaled by 1e6: the same figure (2.0e-2), " + fold_why)
add("concave_bulb_inside", "a bulb inside a reflector (a light inside the cylinder, both faces)",
    scene([0.1, 1.0, 0.05], [cylinder([0, 1.0, 0], [0, 1, 0], 0.6, 1.2, side="both")]), box(0, 0, 3.0), size=(16, 16), bound=4e-3,
    why="float32 root finding against double's, fold pixels included (measured 2.1e-3)")
# 18. (The catalog's Fresnel and colour cases follow concave_bulb_inside there, written by hand.)
# A cone's inner face at its half-angle's limits (docs/physics.md "Concave faces"). No GPU pass
# draws it yet: the GPU column is the double reference, as floor takes it, so these cases hold its
# maps finite; the limits themselves are measured against the cylinder and the flat ring
# (ConeFaces.HalfAngleLimits, tests/unit/test_cone_faces.cpp); 4 x 4 pixels keep the four double maps
# of each case (Stability_GL) near a second.
cone_why = ("no GPU pass draws a cone's inner face: the GPU column is the double reference, as floor takes it "
            "(measured 0); the reference against the limit, rel-L1 over 900 floor points (ConeFaces.HalfAngleLimits): ")
add("concave_cone_near_cylinder", "a ring-like cone of half-angle 1e-6 rad (a cylinder), inner face, lit over its rim",
    scene([1.6, 1.1, 0.3], [cone([0, 0.25, 0], [0, 1, 0], [1.0, 1.0 + 0.5e-6], 0.5, side="inner")]), box(0, 0, 1.1),
    size=(4, 4), bound=1e-3, why=cone_why + "1.0e-5 against the cylinder of the mean radius")
add("concave_cone_near_annulus", "a cone of half-angle 90 degrees - 1e-6 rad (a flat ring facing down), inner face, lit from below",
    scene([0.2, 0.5, 0.1], [cone([0, 1.0, 0], [0, 1, 0], [1.5, 0.3], 1.2e-6, side="inner")]), box(0, 0, 4.0),
    size=(4, 4), bound=1e-3, why=cone_why + "1.8e-6 against the flat ring (the disc of radius 1.5 less that of 0.3)")
with open(os.path.join(out, "catalog.json"), "w") as f:
    json.dump({"cases": cases}, f, indent=1); f.write("\n")
print(len(cases), "cases")
