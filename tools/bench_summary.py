#!/usr/bin/env python3
"""The README's bench tables, from a `srefl bench --out DIR` run: python3 tools/bench_summary.py DIR"""
import csv
import sys

out_dir = sys.argv[1] if len(sys.argv) > 1 else "docs/bench"
rows = list(csv.DictReader(open(f"{out_dir}/results.csv")))


def get(scene, method, variant="composed"):
    return next(r for r in rows if r["scene"] == scene and r["method"] == method and r["variant"] == variant)


def ms(r):
    return float(r["time_ms_median"])


equal = {}  # (scene, method) -> (photons, ratio) at rel-L1 1e-2, from report.md
for line in open(f"{out_dir}/report.md"):
    cells = [c.strip() for c in line.strip().strip("|").split("|")]
    if len(cells) == 8 and cells[2] == "0.01":
        equal[(cells[0], cells[1])] = (cells[4], float(cells[6]))

names = {
    "circle_fig3a": "disc, Fig. 3a", "circle_fig3b": "disc, Fig. 3b",
    "circle_near_plane": "disc, light 1e-3 under its plane", "sphere_fig4a": "sphere, Fig. 4a",
    "sphere_fig4b": "sphere, Fig. 4b", "sphere_wide": "sphere, Fig. 4a on a 107 × 60 floor",
    "sphere_beside": "sphere, light beside (D = 2.01 r)",
}
print("| scene | baseline (nothing) | paper | exact | on a lit floor: baseline, paper / exact "
      "| rel-L1 paper / exact | brute force at 1 % rel-L1 |")
print("|---|---|---|---|---|---|---|")
for scene, name in names.items():
    b, p, e = get(scene, "baseline"), get(scene, "paper"), get(scene, "exact")
    bd, pd, ed = (get(scene, m, "direct_light") for m in ("baseline", "paper", "exact"))
    ref = "exact" if scene.startswith("sphere") else "paper"
    photons, ratio = equal.get((scene, ref), ("?", float("nan")))
    print(f"| {name} | {ms(b):.2f} ms | {ms(p):.2f} ms ({ms(p) / ms(b):.2f}×) | {ms(e):.2f} ms ({ms(e) / ms(b):.2f}×) "
          f"| {ms(bd):.2f} ms, {ms(pd) / ms(bd):.2f}× / {ms(ed) / ms(bd):.2f}× "
          f"| {float(p['rel_l1']):.2g} / {float(e['rel_l1']):.2g} | {photons} photons, {ratio:.1e}× the {ref}'s time |")
print()
print("| objects | composed and culled | nothing culled | both kinds compiled in, nothing culled |")
print("|---|---|---|---|")
for n in (1, 4, 16):
    c, u, a = (get(f"multi_{n}", "exact", v) for v in ("composed", "no_cull", "everything"))
    discs = c["drawn_circles"] + (" disc" if c["drawn_circles"] == "1" else " discs")
    print(f"| {n} | {ms(c):.1f} ms ({discs}, {c['drawn_spheres']} spheres drawn) "
          f"| {ms(u):.1f} ms | {ms(a):.1f} ms |")
print()
print("| scene | Halley steps 1 | 2 (default) | 3 |")
print("|---|---|---|---|")
for scene in ("sphere_fig4a", "sphere_fig4b", "sphere_wide", "sphere_beside"):
    r = {1: get(scene, "exact", "halley_1"), 2: get(scene, "exact"), 3: get(scene, "exact", "halley_3")}
    print(f"| {names[scene]} | " + " | ".join(f"{ms(r[k]):.1f} ms, rel-L1 {float(r[k]['rel_l1']):.1e}" for k in (1, 2, 3)) + " |")

# The exact sphere in one fetch (issue 15): per table side, time against the lit floor, fill, rel-L1.
table_rows = [r for r in rows if r["variant"].startswith("table_")]
if table_rows:
    sides = sorted({int(r["variant"][6:]) for r in table_rows})
    print()
    print("| scene | lit floor | solve | " + " | ".join(f"table {n}²: x lit floor, fill, rel-L1" for n in sides) + " |")
    print("|---|---|---|" + "---|" * len(sides))
    for scene in dict.fromkeys(r["scene"] for r in table_rows):
        lit, solve = get(scene, "exact", "lit_floor"), get(scene, "exact", "solve")
        cells = []
        for n in sides:
            t = get(scene, "exact", f"table_{n}")
            cells.append(f"{ms(t) / ms(lit):.2f}×, {float(t['fill_ms']):.2f} ms, {float(t['rel_l1']):.1e}")
        print(f"| {names[scene]} | {ms(lit):.2f} ms | {ms(solve) / ms(lit):.2f}× | " + " | ".join(cells) + " |")

# The device-independent cost (issue 15): shader_cost.csv's counts beside what llvmpipe adds for
# the same term on the lit floor (direct_light rows; the Halley and cutoff variants are timed on
# the unlit floor, so their difference to the default exact pass is added to its lit figure).
try:
    costs = {r["case"]: r for r in csv.DictReader(open(f"{out_dir}/shader_cost.csv"))}
except FileNotFoundError:
    costs = {}
if costs:
    def lit_added(scene, method):
        return ms(get(scene, method, "direct_light")) - ms(get(scene, "baseline", "direct_light"))

    def variant_added(scene, variant):
        return lit_added(scene, "exact") + ms(get(scene, "exact", variant)) - ms(get(scene, "exact"))

    llvmpipe = {
        "floor": ("sphere_fig4a", lambda s: ms(get(s, "baseline", "direct_light")) - ms(get(s, "baseline"))),
        "disc_points": ("circle_fig3a", lambda s: lit_added(s, "exact")),
        "sphere_paper": ("sphere_fig4a", lambda s: lit_added(s, "paper")),
        "sphere_exact": ("sphere_fig4a", lambda s: lit_added(s, "exact")),
        "sphere_exact_halley_1": ("sphere_fig4a", lambda s: variant_added(s, "halley_1")),
        "sphere_exact_halley_3": ("sphere_fig4a", lambda s: variant_added(s, "halley_3")),
        "sphere_exact_cut_off": ("sphere_wide", lambda s: variant_added(s, "cutoff_1e-3")),
    }
    print()
    print("| shader (1 light, 1 sample) | ALU | transc. | branch | its term: ALU, transc., branch "
          "| llvmpipe, 1080p: ms added | ms per counted instruction |")
    print("|---|---|---|---|---|---|---|")
    for case, c in costs.items():
        term = int(c["term_alu"]) + int(c["term_transcendental"]) + int(c["term_texture"]) + int(c["term_branch"])
        counted = int(c["alu"]) + int(c["transcendental"]) + int(c["texture"]) + int(c["branch"])
        timed = ""
        if case in llvmpipe:
            scene, added = llvmpipe[case]
            try:
                t = added(scene)
                per = "—" if c["path"] == "shortest" else f"{t / (counted if case == 'floor' else term):.3f} ms"
                over = " over the constant-colour pass" if case == "floor" else ""
                if c["path"] == "shortest":  # the cutoff: what the pass without it adds on the same floor
                    over = f" (without the cutoff: {lit_added(scene, 'exact'):.2f} ms)"
                timed = f"| {t:.2f} ms{over} ({names[scene]}) | {per}"
            except StopIteration:
                timed = ""
        if not timed:
            timed = "| not timed | "
        print(f"| {c['what']} | {c['alu']} | {c['transcendental']} | {c['branch']} "
              f"| {c['term_alu']}, {c['term_transcendental']}, {c['term_branch']} {timed} |")
