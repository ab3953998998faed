#!/usr/bin/env bash
# The README's main job: installs what is missing, builds, renders the paper's circle and sphere
# scenes (Fig. 3 and 4) to PNG under out/, prints their characteristic points, and an error and
# run-time summary (the quick bench). Usage: tools/demo.sh [OUT_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out}
# Only what the demo runs: the srefl target, not the test suite (tools/build.sh builds all).
tools/setup.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc)" --target srefl >/dev/null
mkdir -p "$out"
srefl=build/srefl
extent=(-4 -4 4 4)
for scene in scenes/paper_*.json; do
    name=$(basename "$scene" .json)
    echo "== $name: characteristic points (srefl points $scene)"
    "$srefl" points "$scene"
    for method in exact paper; do
        "$srefl" floor "$scene" -o "$out/$name.floor.$method.png" --extent "${extent[@]}" --size 512 512 --method "$method"
        "$srefl" floor "$scene" -o "$out/$name.floor.$method.pfm" --extent "${extent[@]}" --size 256 256 --method "$method"
    done
    "$srefl" render "$scene" -o "$out/$name.render.png" --size 960 540
    echo "   wrote $out/$name.floor.{exact,paper}.png, $out/$name.render.png"
done
echo "== error against run time (srefl bench --quick --out $out/bench)"
"$srefl" bench --quick --out "$out/bench"
cat "$out/bench/report.md"
