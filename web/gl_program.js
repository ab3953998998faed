// WebGL 2 helpers of the page and the tests: a linked program, the full-screen triangle.

// A linked program from vertex and fragment text; a compile or link error throws with its log.
function sreflProgram(gl, vertexText, fragmentText) {
  const stage = (type, text, what) => {
    const s = gl.createShader(type);
    gl.shaderSource(s, text);
    gl.compileShader(s);
    if (!gl.getShaderParameter(s, gl.COMPILE_STATUS)) throw new Error(`${what} shader: ${gl.getShaderInfoLog(s)}`);
    return s;
  };
  const p = gl.createProgram();
  gl.attachShader(p, stage(gl.VERTEX_SHADER, vertexText, "vertex"));
  gl.attachShader(p, stage(gl.FRAGMENT_SHADER, fragmentText, "fragment"));
  gl.linkProgram(p);
  if (!gl.getProgramParameter(p, gl.LINK_STATUS)) throw new Error(`link: ${gl.getProgramInfoLog(p)}`);
  return p;
}

// One triangle that covers the viewport, no attributes (as glsl/floor/fullscreen.vert.glsl).
const SREFL_FULLSCREEN_VERTEX = SREFL_ES300_PROLOGUE +
  "void main() { vec2 p = vec2((gl_VertexID << 1) & 2, gl_VertexID & 2); gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0); }\n";
