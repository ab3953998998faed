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
