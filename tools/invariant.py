#!/usr/bin/env python3
"""The refactor invariant (issue 20): a refactor keeps every output of build/srefl bit for bit.

Usage:
  tools/invariant.py write BUILD_DIR OUTDIR [-j N] [--no-stability]
      writes every output of BUILD_DIR/srefl for every scene under scenes/ and tests/scenes/
      (recursively) into OUTDIR (created; must be empty or missing).
  tools/invariant.py compare DIR_A DIR_B
      lists every file that differs byte for byte (or is in one folder only); for floor maps
      and probe values it also prints how far apart they are (differing values, max ulp in
      float32, rel-L1), so a change in the last bits can be sized; for a shader text, whether
      the program differs once preprocessed (glslangValidator -E, float literals as float32).
      Exit 1 if any file differs.

What is written, per scene (NAME = the scene's path, '/' as '__'):
  points/NAME.json          `points`
  floor/NAME.{exact,paper,cpu_exact}.pfm    `floor`, GPU exact and GPU paper at 64x64, --cpu exact
                            at 32x32, over the extent the characteristic points give (extent_of)
  probe/NAME.{exact,paper,cpu_exact,cpu_paper}.txt   `probe` on OUTDIR/receivers.txt
  render/NAME.{exact,paper}.png             `render`, 96x54
  shader/NAME.{gl330,es300,vk450}.{exact,paper}.glsl and NAME.TARGET.vert.glsl   `shader`
and stability/CASE.md: `stability --only CASE` for a subset of the catalog (STABILITY_CASES: one
case of each kind; the whole catalog takes minutes). Its report holds no timings. Every command's
exit code and stderr go beside its output (*.rc), so a scene that is refused is compared too.
No output holds a timing: two runs of one build compare equal (1697 files). A run takes 2 to 10
minutes on two cores with llvmpipe (the spheres under a sized light's --cpu maps are the most).
"""
import json
import math
import os
import re
import shutil
import struct
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SIZE = ("64", "64")
# The --cpu maps are smaller: the double exact integral of a sphere under a light with a size costs
# about 15 ms a pixel (a 64x64 map: over a minute).
CPU_SIZE = ("32", "32")
RENDER_SIZE = ("96", "54")
TARGETS = ("gl330", "es300", "vk450")
# One case of each kind of the stability catalog (tests/stability/catalog.json): disc, sphere,
# polygon, cylinder, tilted disc, occlusion, light with a size, filtered edges.
STABILITY_CASES = (
    "circle_h1e-5_edge", "sphere_offset_1e4", "sphere_xl_eq_r", "polygon_16gon_tilted",
    "cylinder_axis_oblique", "tilted_near_edge_on_1e-2", "occlusion_sphere_shadow_edge",
    "occlusion_polygon_over_cylinder", "sized_polygon", "sized_touching_plane",
    "filter_footprint_over_disc", "filter_tilted_near_edge_on_1e-4",
)


def scenes():
    found = []
    for top in ("scenes", "tests/scenes"):
        for dirpath, _, files in os.walk(os.path.join(ROOT, top)):
            found += [os.path.relpath(os.path.join(dirpath, f), ROOT) for f in files if f.endswith(".json")]
    return sorted(found)


def receivers():
    """A fixed set of receivers: the floor on a grid, then points above it facing every way.
    Written from formulas (no random numbers) so the file is the same on every machine."""
    lines = ["# tools/invariant.py's receivers: x y z nx ny nz"]
    for i in range(9):
        for k in range(9):
            lines.append("%g 0 %g 0 1 0" % (-4 + i, -4 + k))
    for j in range(40):
        t = 0.7 * j
        x, y, z = 3.0 * math.cos(t), 0.1 + 0.05 * j, 3.0 * math.sin(1.3 * t)
        nx, ny, nz = math.cos(2.1 * t), 0.5 + math.sin(t), math.sin(1.7 * t)
        lines.append("%.6f %.6f %.6f %.6f %.6f %.6f" % (x, y, z, nx, ny, nz))
    return "\n".join(lines) + "\n"


def floor_points(value, out):
    """Collects every [x, 0, z] triple of a `points` answer (patch centers, vertices' images)."""
    if isinstance(value, dict):
        for v in value.values():
            floor_points(v, out)
    elif isinstance(value, list):
        if len(value) == 3 and all(isinstance(v, (int, float)) for v in value) and abs(value[1]) < 1e-9:
            out.append((value[0], value[2]))
        else:
            for v in value:
                floor_points(v, out)


def extent_of(points_json):
    """The floor map's extent: the box of the characteristic floor points (a disc's patch circle
    with its radius), grown by a quarter, at least [-2, 2]^2 and at most [-20, 20]^2, so the
    maps hold the patch's edges. A scene `points` refuses: the default [-4, 4]^2."""
    try:
        entries = json.loads(points_json)
    except ValueError:
        return ("-4", "-4", "4", "4")
    xs, zs = [-2.0, 2.0], [-2.0, 2.0]
    for e in entries:
        pts = []
        floor_points(e, pts)
        r = e.get("radius", 0.0) if isinstance(e.get("radius"), (int, float)) else 0.0
        for x, z in pts:
            if math.isfinite(x) and math.isfinite(z):
                xs += [x - r, x + r]
                zs += [z - r, z + r]
    x0, x1, z0, z1 = max(min(xs), -20), min(max(xs), 20), max(min(zs), -20), min(max(zs), 20)
    gx, gz = 0.25 * (x1 - x0) / 2, 0.25 * (z1 - z0) / 2
    return tuple("%.3f" % v for v in (x0 - gx, z0 - gz, x1 + gx, z1 + gz))


def run(args, rc_path, stdout_path=None):
    p = subprocess.run(args, cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    if stdout_path:
        with open(stdout_path, "wb") as f:
            f.write(p.stdout)
    with open(rc_path, "wb") as f:
        f.write(b"rc %d\n" % p.returncode + p.stderr)
    return p.stdout


def write(build, out, jobs, stability):
    srefl = os.path.abspath(os.path.join(build, "srefl"))
    out = os.path.abspath(out)
    if os.path.isdir(out) and os.listdir(out):
        sys.exit("invariant: %s is not empty" % out)
    for d in ("points", "floor", "probe", "render", "shader", "stability"):
        os.makedirs(os.path.join(out, d), exist_ok=True)
    rec = os.path.join(out, "receivers.txt")
    with open(rec, "w") as f:
        f.write(receivers())

    def one_scene(scene):
        name = scene[:-len(".json")].replace("/", "__")
        o = lambda d, suffix: os.path.join(out, d, name + suffix)
        pts = run([srefl, "points", scene], o("points", ".rc"), o("points", ".json"))
        ext = extent_of(pts.decode())
        for label, extra in (("exact", ["--method", "exact"]), ("paper", ["--method", "paper"]),
                             ("cpu_exact", ["--method", "exact", "--cpu"])):
            run([srefl, "floor", scene, "-o", o("floor", "." + label + ".pfm"), "--extent", *ext,
                 "--size", *(CPU_SIZE if "--cpu" in extra else SIZE), *extra], o("floor", "." + label + ".rc"))
        for label, extra in (("exact", ["--method", "exact"]), ("paper", ["--method", "paper"]),
                             ("cpu_exact", ["--method", "exact", "--cpu"]),
                             ("cpu_paper", ["--method", "paper", "--cpu"])):
            run([srefl, "probe", scene, "--points", rec, *extra], o("probe", "." + label + ".rc"),
                o("probe", "." + label + ".txt"))
        for method in ("exact", "paper"):
            run([srefl, "render", scene, "-o", o("render", "." + method + ".png"), "--size", *RENDER_SIZE,
                 "--method", method], o("render", "." + method + ".rc"))
        for target in TARGETS:
            for method in ("exact", "paper"):
                run([srefl, "shader", scene, "--target", target, "--method", method],
                    o("shader", ".%s.%s.rc" % (target, method)), o("shader", ".%s.%s.glsl" % (target, method)))
            run([srefl, "shader", scene, "--target", target, "--vertex"],
                o("shader", ".%s.vert.rc" % target), o("shader", ".%s.vert.glsl" % target))
        return scene

    def one_case(case):
        run([srefl, "stability", "--only", case], os.path.join(out, "stability", case + ".rc"),
            os.path.join(out, "stability", case + ".md"))
        return case

    with ThreadPoolExecutor(max_workers=jobs) as pool:
        work = [pool.submit(one_scene, s) for s in scenes()]
        if stability:
            work += [pool.submit(one_case, c) for c in STABILITY_CASES]
        for w in work:
            print("invariant: wrote", w.result(), flush=True)


def pfm_values(path):
    with open(path, "rb") as f:
        data = f.read()
    parts = data.split(b"\n", 3)  # "Pf", "W H", scale, then the floats
    w, h = map(int, parts[1].split())
    fmt = ("<" if float(parts[2]) < 0 else ">") + "%df" % (w * h)
    return list(struct.unpack(fmt, parts[3][:4 * w * h]))


def text_values(path):
    with open(path) as f:
        return [float(v) for v in f.read().split()]


def ulp_distance(a, b):
    """Float32 units in the last place between a and b (both rounded to float32)."""
    def key(x):
        i = struct.unpack("<i", struct.pack("<f", x))[0]
        return i if i >= 0 else -(i & 0x7FFFFFFF)
    return abs(key(a) - key(b))


def how_far(a, b):
    """One line: how many values differ, their max float32 ulp distance and rel-L1 (of b to a)."""
    try:
        va, vb = (pfm_values(a), pfm_values(b)) if a.endswith(".pfm") else (text_values(a), text_values(b))
    except (ValueError, IndexError, struct.error):
        return ""
    if len(va) != len(vb):
        return " (%d values against %d)" % (len(va), len(vb))
    diff = [(x, y) for x, y in zip(va, vb) if x != y and not (math.isnan(x) and math.isnan(y))]
    if not diff:
        return ""
    finite = [(x, y) for x, y in diff if math.isfinite(x) and math.isfinite(y)]
    ulp = max((ulp_distance(x, y) for x, y in finite), default=0)
    total = sum(abs(x) for x in va if math.isfinite(x))
    l1 = sum(abs(x - y) for x, y in finite) / total if total > 0 else float("inf")
    return " (%d of %d values differ, max %d ulp, rel-L1 %.2g%s)" % (
        len(diff), len(va), ulp, l1, "" if len(finite) == len(diff) else ", some not finite")


FLOAT = re.compile(r"(?<![\w.])((\d+\.\d*|\.\d+)([eE][-+]?\d+)?|\d+[eE][-+]?\d+)(?![\w.])")


def program_of(path):
    """A shader as glslang's preprocessor sees it, without #line directives, blank lines and
    comments, each float literal as its float32 value: what the compiler is given."""
    stage = "vert" if path.endswith(".vert.glsl") else "frag"
    with open(path, "rb") as f:
        p = subprocess.run(["glslangValidator", "-E", "--stdin", "-S", stage], input=f.read(),
                           stdout=subprocess.PIPE, stderr=subprocess.DEVNULL)
    lines = [l.strip() for l in p.stdout.decode().splitlines()]
    text = "\n".join(l for l in lines if l and not l.startswith("#line"))
    return FLOAT.sub(lambda m: struct.pack("<f", float(m.group(0))).hex(), text)


def how_far_shader(a, b):
    """For a shader text that differs: whether the program it gives the compiler differs too."""
    if shutil.which("glslangValidator") is None:
        return ""
    return (" (the same program: equal once preprocessed, float literals as float32)" if program_of(a) == program_of(b)
            else " (the preprocessed programs differ too)")


def compare(a, b):
    def files(top):
        return {os.path.relpath(os.path.join(d, f), top) for d, _, fs in os.walk(top) for f in fs}
    fa, fb = files(a), files(b)
    bad = 0
    for rel in sorted(fa | fb):
        if rel not in fb or rel not in fa:
            print("only in %s: %s" % (a if rel in fa else b, rel))
            bad += 1
            continue
        pa, pb = os.path.join(a, rel), os.path.join(b, rel)
        with open(pa, "rb") as x, open(pb, "rb") as y:
            if x.read() != y.read():
                print("differs: %s%s" % (rel, how_far_shader(pa, pb) if rel.endswith(".glsl") else how_far(pa, pb)))
                bad += 1
    print("invariant: %d files compared, %d differ" % (len(fa | fb), bad))
    return 1 if bad else 0


def main(argv):
    if len(argv) >= 4 and argv[1] == "write":
        jobs = int(argv[argv.index("-j") + 1]) if "-j" in argv else 2
        write(argv[2], argv[3], jobs, "--no-stability" not in argv)
        return 0
    if len(argv) == 4 and argv[1] == "compare":
        return compare(argv[2], argv[3])
    sys.stderr.write(__doc__)
    return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv))
