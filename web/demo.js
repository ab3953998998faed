// The demo page's logic (web/index.html): controls, the floor draw, the figure's numbers. Every
// number shown comes from the library's GLSL, evaluated on the GPU (#numbers-shader), not from a
// JavaScript copy of its formulas. <pre id="state"> holds what is shown as JSON, for the tests.
"use strict";

const canvas = document.getElementById("floor");
const gl = canvas.getContext("webgl2", {preserveDrawingBuffer: true, antialias: false});
const EXTENT = [-4, -4, 4, 4];
const $ = (id) => document.getElementById(id);
const state = {scene: "", kind: "circle", method: "exact", light: [0, 1, 0], light_radius: 0.0, exposure: 1.0};
let scene = null, floorProgram = null, numbersProgram = null, numbersTarget = null;

function fail(e) {
  $("error").textContent = String(e.message || e);
  $("state").textContent = JSON.stringify({error: String(e.message || e)});
  throw e;
}

function library(id) {
  return SREFL_ES300_PROLOGUE + sreflResolveIncludes($(id).textContent, window.SREFL_GLSL);
}

function setUniforms(program) {
  const o = scene.objects[0];
  const u = (name) => gl.getUniformLocation(program, name);
  gl.uniform3fv(u("u_light"), state.light);
  gl.uniform1f(u("u_intensity"), scene.light.intensity ?? 1.0);
  gl.uniform3fv(u("u_center"), o.center);
  gl.uniform3fv(u("u_normal"), o.normal ?? [0, -1, 0]);
  gl.uniform1f(u("u_radius"), o.radius);
  gl.uniform1f(u("u_reflectance"), o.reflectance ?? 1.0);
}

// The figure's numbers: two texels of the numbers shader, read back as float bits.
function numbers() {
  gl.bindFramebuffer(gl.FRAMEBUFFER, numbersTarget);
  gl.viewport(0, 0, 2, 1);
  gl.useProgram(numbersProgram);
  setUniforms(numbersProgram);
  gl.uniform1i(gl.getUniformLocation(numbersProgram, "u_kind"), state.kind === "circle" ? 0 : 1);
  gl.drawArrays(gl.TRIANGLES, 0, 3);
  const bits = new Uint32Array(8);
  gl.readPixels(0, 0, 2, 1, gl.RGBA_INTEGER, gl.UNSIGNED_INT, bits);
  gl.bindFramebuffer(gl.FRAMEBUFFER, null);
  const v = Array.from(new Float32Array(bits.buffer));
  if (state.kind === "circle") {
    return v[2] < 0 ? {patch: null, reason: "no patch: the light is not between the floor and the disc"}
                    : {patch: {center: [v[0], 0, v[1]], radius: v[2]}, virtual_light: v.slice(4, 7)};
  }
  return {tangency: {center: v.slice(0, 3), radius: v[3]}, virtual_light: v.slice(4, 7)};
}

function fmt(x) { return (x >= 0 ? " " : "") + x.toFixed(4); }
function vec(v) { return "(" + v.map(fmt).join(",") + ")"; }

function showNumbers(n) {
  const lines = [`light          ${vec(state.light)}`];
  if (state.light_radius > 0) {
    lines.push(state.kind === "circle" && state.method === "exact"
      ? `light radius    ${state.light_radius.toFixed(4)} (sized)`
      : `light radius    ${state.light_radius.toFixed(4)}: not drawn\n(glsl/lib sizes the exact disc only)`);
  }
  if (state.kind === "circle") {
    if (n.patch) {
      lines.push(`patch center   ${vec(n.patch.center)}`, `patch radius    ${n.patch.radius.toFixed(4)}`,
                 `virtual light  ${vec(n.virtual_light)}`);
    } else {
      lines.push(n.reason);
    }
    if (state.method === "paper") lines.push("paper: eq. 2-3 (forward test)");
    else lines.push("exact: inverse test through the disc");
  } else {
    lines.push(`tangency center ${vec(n.tangency.center)}`, `tangency radius  ${n.tangency.radius.toFixed(4)}`,
               `paper's virtual light ${vec(n.virtual_light)}`);
    lines.push(state.method === "paper" ? "paper: the tangency disc as a flat mirror"
                                        : "exact: Alhazen (Halley) + Coddington");
  }
  $("numbers").textContent = lines.join("\n");
}

// The share of the floor shown that is lit (any channel above 1/255 once tone-mapped), for the tests.
function litFraction() {
  const px = new Uint8Array(canvas.width * canvas.height * 4);
  gl.readPixels(0, 0, canvas.width, canvas.height, gl.RGBA, gl.UNSIGNED_BYTE, px);
  let lit = 0;
  for (let i = 0; i < px.length; i += 4) lit += px[i] > 1 ? 1 : 0;
  return lit / (canvas.width * canvas.height);
}

function draw() {
  gl.bindFramebuffer(gl.FRAMEBUFFER, null);
  gl.viewport(0, 0, canvas.width, canvas.height);
  gl.useProgram(floorProgram);
  setUniforms(floorProgram);
  const u = (name) => gl.getUniformLocation(floorProgram, name);
  gl.uniform4fv(u("u_extent"), EXTENT);
  gl.uniform2f(u("u_size"), canvas.width, canvas.height);
  gl.uniform1i(u("u_mode"), (state.kind === "circle" ? 0 : 2) + (state.method === "paper" ? 1 : 0));
  gl.uniform1f(u("u_light_radius"), state.light_radius);
  gl.uniform1f(u("u_exposure"), state.exposure);
  gl.drawArrays(gl.TRIANGLES, 0, 3);
  const n = numbers();
  showNumbers(n);
  const e = gl.getError();
  if (e !== gl.NO_ERROR) fail(new Error(`GL error 0x${e.toString(16)}`));
  $("state").textContent = JSON.stringify({...state, numbers: n, lit_fraction: litFraction()});
}

function syncControls() {
  $("scene").value = state.scene;
  $("kind").value = state.kind;
  $("method").value = state.method;
  ["lx", "ly", "lz"].forEach((id, k) => { $(id).value = state.light[k]; $(id + "-v").textContent = state.light[k].toFixed(2); });
  $("rho").value = state.light_radius;
  $("rho-v").textContent = state.light_radius.toFixed(3);
  $("exposure").value = Math.log10(state.exposure);
  $("exposure-v").textContent = state.exposure.toPrecision(3);
}

function loadScene(name) {
  scene = JSON.parse(JSON.stringify(window.SREFL_PAPER_SCENES[name]));
  state.scene = name;
  state.kind = scene.objects[0].type;
  state.light = scene.light.position.slice();
  state.light_radius = scene.light.radius ?? 0.0;
  // A disc's patch is about I R / (2 d)^2 bright; the sphere's exact light a few times less.
  const o = scene.objects[0];
  state.exposure = (2 * o.center[1]) ** 2 * (o.type === "sphere" ? 8 : 0.6);
}

function update() { syncControls(); draw(); }

function start() {
  if (!gl) fail(new Error("this browser has no WebGL 2"));
  floorProgram = sreflProgram(gl, SREFL_FULLSCREEN_VERTEX, library("floor-shader"));
  numbersProgram = sreflProgram(gl, SREFL_FULLSCREEN_VERTEX, library("numbers-shader"));
  const tex = gl.createTexture();
  gl.bindTexture(gl.TEXTURE_2D, tex);
  gl.texStorage2D(gl.TEXTURE_2D, 1, gl.RGBA32UI, 2, 1);
  numbersTarget = gl.createFramebuffer();
  gl.bindFramebuffer(gl.FRAMEBUFFER, numbersTarget);
  gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, tex, 0);
  gl.bindFramebuffer(gl.FRAMEBUFFER, null);

  for (const name of Object.keys(window.SREFL_PAPER_SCENES)) $("scene").add(new Option(name, name));
  const params = new URLSearchParams(location.search);
  loadScene(params.get("scene") in window.SREFL_PAPER_SCENES ? params.get("scene") : "paper_fig3_circle_offset");
  if (["circle", "sphere"].includes(params.get("kind"))) state.kind = params.get("kind");
  if (["paper", "exact"].includes(params.get("method"))) state.method = params.get("method");
  if (params.get("light")) state.light = params.get("light").split(",").map(Number);
  if (params.get("rho")) state.light_radius = Math.max(0, Number(params.get("rho")));

  $("scene").onchange = () => { loadScene($("scene").value); update(); };
  $("kind").onchange = () => { state.kind = $("kind").value; update(); };
  $("method").onchange = () => { state.method = $("method").value; update(); };
  ["lx", "ly", "lz"].forEach((id, k) => { $(id).oninput = () => { state.light[k] = Number($(id).value); update(); }; });
  $("rho").oninput = () => { state.light_radius = Number($("rho").value); update(); };
  $("exposure").oninput = () => { state.exposure = 10 ** Number($("exposure").value); update(); };
  window.addEventListener("keydown", (e) => onKey(e));
  update();
  // ?keys=ArrowLeft,m,...: pressed once each after loading (what the tests drive).
  for (const key of (params.get("keys") || "").split(",").filter((k) => k))
    window.dispatchEvent(new KeyboardEvent("keydown", {key}));
}

function onKey(e) {
  const step = 0.05, L = state.light;
  const moves = {ArrowLeft: [0, -step], ArrowRight: [0, step], ArrowUp: [2, -step], ArrowDown: [2, step],
                 PageUp: [1, step], PageDown: [1, -step]};
  if (e.key in moves) {
    const [k, d] = moves[e.key];
    L[k] = Math.round((L[k] + d) * 100) / 100;
    L[1] = Math.max(0.05, L[1]);
  } else if (e.key === "m" || e.key === "M") {
    state.method = state.method === "exact" ? "paper" : "exact";
  } else if (e.key === "k" || e.key === "K") {
    state.kind = state.kind === "circle" ? "sphere" : "circle";
  } else {
    return;
  }
  e.preventDefault();
  update();
}

try {
  start();
} catch (e) {
  fail(e);
}
