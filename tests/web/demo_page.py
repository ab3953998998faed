#!/usr/bin/env python3
"""The demo page (web/index.html) in headless Chromium: it draws, it reports no error, the numbers
it shows beside the floor (computed by glsl/lib on the GPU) are `srefl points`' for the scene, the
lit share of the disc's floor is the patch circle's area, and its screenshot is taken (the README's
docs/figures/web_demo.png is this file: tests/web/demo_page.py build/srefl . docs/figures/web_demo.png).
Exit 0 pass, 1 fail, 77 no Chromium (1 under SREFL_REQUIRE_GL=1).
Usage: demo_page.py SREFL SOURCE_DIR SCREENSHOT.png"""
import json
import math
import os
import pathlib
import shutil
import subprocess
import sys
import tempfile

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from devtools_pipe import Browser  # noqa: E402

# float32 on the GPU against `points`' doubles: ~1e-7 relative; GLSL ES allows division 2.5 ULP.
REL_TOL = 1e-5


def chromium_binary():
    if "SREFL_CHROMIUM" in os.environ:
        return shutil.which(os.environ["SREFL_CHROMIUM"])
    return shutil.which("chromium") or shutil.which("chromium-browser")


def page_state(browser, url):
    browser.open(url, 940, 580)
    return json.loads(browser.evaluate("document.getElementById('state').textContent"))


def close(a, b, scale):
    return all(abs(x - y) <= REL_TOL * scale for x, y in zip(a, b)) and len(a) == len(b)


def main():
    srefl, source, screenshot = sys.argv[1], pathlib.Path(sys.argv[2]).resolve(), pathlib.Path(sys.argv[3])
    binary = chromium_binary()
    if not binary:
        print(("FAIL (SREFL_REQUIRE_GL=1): " if os.environ.get("SREFL_REQUIRE_GL") == "1" else "SKIP: ") +
              "no Chromium (set SREFL_CHROMIUM or install chromium)")
        return 1 if os.environ.get("SREFL_REQUIRE_GL") == "1" else 77
    page = (source / "web" / "index.html").as_uri()
    with Browser(binary) as browser:
        return run(browser, srefl, source, page, screenshot)


def run(browser, srefl, source, page, screenshot):
    ok = True

    def check(cond, what):
        nonlocal ok
        print(("ok   " if cond else "FAIL ") + what)
        ok = ok and cond

    # The disc's page is driven by keys (left twice, PageUp, M): the light moves to (0.4, 1.05, 0),
    # the method turns to paper, and the numbers must follow (srefl points of the moved light).
    runs = (("paper_fig3_circle_offset", "ArrowLeft,ArrowLeft,PageUp,m", [0.4, 1.05, 0.0], "paper"),
            ("paper_fig4_sphere_offset", "", None, "exact"))
    for scene, keys, light, method in runs:
        state = page_state(browser, f"{page}?scene={scene}&keys={keys}")
        if "error" in state:
            check(False, f"{scene}: the page reports {state['error']}")
            continue
        scene_json = json.loads((source / "scenes" / f"{scene}.json").read_text())
        if light:
            check(close(state["light"], light, 1.0) and state["method"] == method,
                  f"{scene}: keys {keys} moved the light to {state['light']}, method {state['method']}")
            scene_json["light"]["position"] = light
        with tempfile.NamedTemporaryFile("w", suffix=".json") as f:
            json.dump(scene_json, f)
            f.flush()
            points = json.loads(subprocess.run([srefl, "points", f.name], capture_output=True, text=True,
                                               check=True).stdout)[0]
        n = state["numbers"]
        if state["kind"] == "circle":
            r1 = points["radius"]
            check(close(n["patch"]["center"], points["center"], r1) and close([n["patch"]["radius"]], [r1], r1),
                  f"{scene}: patch center {n['patch']['center']} radius {n['patch']['radius']} (points: "
                  f"{points['center']} {r1})")
            check(close(n["virtual_light"], points["virtual_light"], 1.0), f"{scene}: virtual light {n['virtual_light']}")
            # The disc (either method: for a horizontal disc both light exactly the patch circle):
            # the circle's share of the [-4, 4]^2 floor shown.
            # 512^2 pixels: the edge's pixels, ~2 pi r1 / (8/512) = 600 of 29000 lit, are what differs.
            want = math.pi * r1 * r1 / 64.0
            check(abs(state["lit_fraction"] - want) <= 0.03 * want,
                  f"{scene}: lit share {state['lit_fraction']:.4f}, the patch circle's {want:.4f}")
        else:
            t = points["tangency"]
            check(close(n["tangency"]["center"], t["center"], t["radius"]) and
                  close([n["tangency"]["radius"]], [t["radius"]], t["radius"]),
                  f"{scene}: tangency center {n['tangency']['center']} radius {n['tangency']['radius']}")
            check(close(n["virtual_light"], points["virtual_light"], 1.0), f"{scene}: virtual light {n['virtual_light']}")
            # The exact sphere's light covers the floor outside its shadow (none here: the light is below it).
            check(state["lit_fraction"] > 0.99, f"{scene}: lit share {state['lit_fraction']:.4f} (exact: the whole floor)")

    screenshot.parent.mkdir(parents=True, exist_ok=True)
    browser.open(page + "?scene=paper_fig3_circle_offset", 940, 580)
    png = browser.screenshot()
    screenshot.write_bytes(png)
    check(png[:8] == b"\x89PNG\r\n\x1a\n" and len(png) > 10000, f"screenshot {screenshot} ({len(png)} bytes)")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
