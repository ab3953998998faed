#!/usr/bin/env bash
# `srefl bench --quick --out DIR` end to end (issue 4): the three files exist; the CSV has its
# header, a row for every method (baseline, paper, exact, splat) of every scene, every splat N,
# the ratio to the baseline in every row, errors for every non-baseline row of the accuracy
# suite; report.md names the renderer and holds the tables; the PNG is a PNG.
# Exit 77 (skipped) when no OpenGL context can be made (exit code 3 of the tool).
set -u
SREFL="$1"
DIR="$(mktemp -d)"
trap 'rm -rf "$DIR"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

# 640x360: the checks are of the report's shape, and llvmpipe's frames at the default 1920x1080
# were most of this test's two minutes in CI.
"$SREFL" bench --quick --size 640 360 --out "$DIR" 2>"$DIR/stderr"
rc=$?
if [ $rc -eq 3 ]; then cat "$DIR/stderr"; exit 77; fi
[ $rc -eq 0 ] || { cat "$DIR/stderr"; fail "bench exited $rc"; }
grep -q '^\[bench\]' "$DIR/stderr" || fail "no progress on stderr"

for f in results.csv report.md error_vs_time.png; do [ -s "$DIR/$f" ] || fail "$f missing or empty"; done
head -c 8 "$DIR/error_vs_time.png" | od -An -tx1 | tr -d ' \n' | grep -q '^89504e470d0a1a0a$' || fail "not a PNG"

header="$(head -1 "$DIR/results.csv")"
for col in scene kind method variant samples time_ms_median baseline_ms ratio_to_baseline rel_l1 rel_max iou; do
    echo ",$header," | grep -q ",$col," || fail "results.csv: no column $col"
done
# Columns by name, so the checks survive added columns.
col() { echo "$header" | tr ',' '\n' | grep -nx "$1" | cut -d: -f1; }
C_SCENE=$(col scene); C_KIND=$(col kind); C_METHOD=$(col method); C_N=$(col samples)
C_RATIO=$(col ratio_to_baseline); C_L1=$(col rel_l1); C_TIME=$(col time_ms_median); C_VARIANT=$(col variant)

awk -F, -v s="$C_SCENE" -v v="$C_VARIANT" -v k="$C_KIND" -v m="$C_METHOD" -v n="$C_N" -v r="$C_RATIO" -v e="$C_L1" -v t="$C_TIME" '
NR == 1 { next }
{
    rows++
    if ($t + 0 <= 0) { print "row " NR ": no time"; bad = 1 }
    if ($r == "" || $r + 0 <= 0) { print "row " NR ": no ratio to the baseline"; bad = 1 }
    if ($m == "baseline" && ($r + 0 != 1)) { print "row " NR ": the baseline ratio is not 1"; bad = 1 }
    # direct_light, and the lit_floor and solve rows of the sphere tables, are timing only: their error
    # is that of the composed row
    timing_only = $v == "direct_light" || $v == "lit_floor" || $v == "solve"
    if ($k != "multi" && !timing_only && $m != "baseline" && $e == "") { print "row " NR ": no error"; bad = 1 }
    if ($k == "occlusion" && $m == "exact") occlusion[$v] = 1
    if ($e != "" && $e != $e + 0) { print "row " NR ": error not a number"; bad = 1 }
    seen[$s "," $m] = 1; scenes[$s] = $k
    if ($v ~ /^edge_/) edge[$s "," $v] = 1
    if ($m == "splat") splat[$s "," $n] = 1
}
END {
    if (rows < 10) { print "too few rows: " rows; bad = 1 }
    for (sc in scenes) {
        # the filtered edges (issue 11): the real-time pass with and without, for the disc and the
        # sphere, point and sized lights; a sized light has no splat rows (the GPU splat emits from points)
        sized = sc ~ /_sized$/
        need = scenes[sc] == "multi" || scenes[sc] == "edge" || scenes[sc] == "occlusion" ? "baseline exact" \
             : sized ? "baseline paper exact" : "baseline paper exact splat"
        split(need, ms, " ")
        for (i in ms) if (!((sc "," ms[i]) in seen)) { print sc ": no " ms[i] " row"; bad = 1 }
        if (scenes[sc] == "edge")
            for (i = 0; i < 2; ++i) if (!((sc "," (i ? "edge_filtered" : "edge_unfiltered")) in edge)) {
                print sc ": no " (i ? "edge_filtered" : "edge_unfiltered") " row"; bad = 1 }
        if (scenes[sc] != "multi" && scenes[sc] != "edge" && scenes[sc] != "occlusion" && !sized)
            for (N = 1000; N <= 100000; N *= 10)
                if (!((sc "," N) in splat)) { print sc ": no splat N=" N; bad = 1 }
    }
    # issue 13: objects that block each other, composed per pair, every test, and off
    split("occlusion_pairs occlusion_every occlusion_off", ov, " ")
    for (i in ov) if (!(ov[i] in occlusion)) { print "no occlusion row " ov[i]; bad = 1 }
    exit bad
}' "$DIR/results.csv" || fail "results.csv content"

grep -q "circle_fig3a" "$DIR/results.csv" || fail "no Fig. 3 scene"
grep -q "sphere_fig4a" "$DIR/results.csv" || fail "no Fig. 4 scene"
for sc in circle_fig3a_sized edge_circle_point edge_circle_sized edge_sphere_point edge_sphere_sized; do
    grep -q "^$sc," "$DIR/results.csv" || fail "no $sc rows in --quick"
done
grep -q "Filtered edges" "$DIR/report.md" || fail "report.md: no filtered edges table"
grep -q "ACO's statistics" "$DIR/report.md" || fail "report.md: no ACO section"
grep -q "| pbr_floor |" "$DIR/report.md" || grep -q "Not measured: RADV not available" "$DIR/report.md" ||
    fail "report.md: neither ACO's figures nor why they are missing"
# The targets (every family: figure, target, met or missed), or why they are not measured.
grep -q "^## Targets" "$DIR/report.md" || fail "report.md: no Targets section"
if grep -q "| pbr_floor |" "$DIR/report.md"; then
    grep -q "^| point light: disc, tilted | .* | <= 0.15x | [0-9.-]*: \(met\|missed by\)" "$DIR/report.md" ||
        fail "report.md: no disc target row"
    grep -q "^| the paper's sphere_fig4a, the whole term (path-weighted) |" "$DIR/report.md" ||
        fail "report.md: no whole-term target of the paper's scenes"
    grep -q '^\[bench\] target ' "$DIR/stderr" || fail "no target lines on stderr"
fi
grep -q "^,*multi_4" <(cut -d, -f1 "$DIR/results.csv") || fail "no composition scene"
grep -q "Renderer: " "$DIR/report.md" || fail "report.md: no renderer"
grep -q "Date: " "$DIR/report.md" || fail "report.md: no date"
grep -q "| splat |" "$DIR/report.md" || fail "report.md: no splat rows"
grep -q "equal error" "$DIR/report.md" || fail "report.md: no equal-error table"
grep -q "^sphere_fig4a,sphere,exact,table_64," "$DIR/results.csv" || fail "no sphere table row"
grep -q "one fetch" "$DIR/report.md" || fail "report.md: no sphere-table section"

# The bounded-draw rows (issue 15): full-screen and footprint ratios side by side, in the report too.
grep -q '^\[bench\] footprint footprint_disc_15 .*full-screen x[0-9.]*, footprint x[0-9.]*' "$DIR/stderr" ||
    fail "no footprint row for the disc at 15 % on stderr"
grep -q '^| footprint_disc_15 |' "$DIR/report.md" || fail "report.md: no footprint table"

# Bad usage: exit 2 and one line.
"$SREFL" bench --size 0 10 2>"$DIR/err"; [ $? -eq 2 ] || fail "--size 0 10 must exit 2"
[ "$(wc -l <"$DIR/err")" -eq 1 ] || fail "--size 0 10: not one line on stderr"
"$SREFL" bench --bogus 2>/dev/null; [ $? -eq 2 ] || fail "an unknown option must exit 2"
echo "bench --quick: ok"
