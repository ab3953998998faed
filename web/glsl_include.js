// The drop-in library's include resolution in JavaScript: each `#include "lib/x.glsl"` line is
// replaced by that file of `sources` (the include root is glsl/: web/glsl_library.js), each file
// once, as host/compose/shader_compose.cpp does; the library's include guards would drop repeats anyway.
// An unknown file throws, naming the file that includes it.
function sreflResolveIncludes(text, sources, seen = new Set(), from = "the page's shader") {
  return text.split("\n").map((line) => {
    const m = /^\s*#include\s+"([^"]+)"/.exec(line);
    if (!m) return line;
    if (seen.has(m[1])) return "";
    if (!(m[1] in sources)) throw new Error(`${from}: #include "${m[1]}": no such library file`);
    seen.add(m[1]);
    return sreflResolveIncludes(sources[m[1]], sources, seen, m[1]);
  }).join("\n");
}

// The prologue GLSL ES 3.00 (WebGL 2) needs before the library: without a default float
// precision ES rejects the first float.
const SREFL_ES300_PROLOGUE = "#version 300 es\nprecision highp float;\nprecision highp int;\n";
