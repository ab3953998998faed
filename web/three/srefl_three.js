// srefl in three.js: a MeshStandardMaterial floor gets the light that mirror discs and spheres
// throw on it from one point light (glsl/lib's exact irradiance), added through onBeforeCompile as
// a second light would be: E albedo/pi into the direct diffuse term, so three's tone mapping and
// color space treat it like the PointLight's own (its shadow maps do not: they act per light).
//
// Needs, as classic scripts before this module: ../glsl_library.js (window.SREFL_GLSL, glsl/lib
// embedded by web/embed.py) and ../glsl_include.js (sreflResolveIncludes).
//
// The floor is the world's plane y = 0: glsl/lib takes positions relative to a point on the floor,
// y the height over it, so world coordinates near the origin are passed as they are. The mirrors
// do not shadow each other's light, nor the light's direct path (the term is a sum of the
// library's per-mirror functions).

// The functions the term calls, their #includes resolved from the embedded library.
const LIBRARY = sreflResolveIncludes(
  '#include "lib/circle_irradiance_exact.glsl"\n#include "lib/sphere_irradiance_exact.glsl"\n', window.SREFL_GLSL);

// scene: {light: THREE.PointLight (its position and intensity [cd = W/sr, three's physical units]
//         are read at each draw), discs: [{center, normal, radius, reflectance}],
//         spheres: [{center, radius, reflectance}]} (THREE.Vector3 positions, unit normals).
// probe: the floor draws E itself, and the floor point it used, as (E, F.x, F.z, 1) (a float
//        render target reads the term back losslessly: tests/web/three_test.cpp).
export function addReflectedIrradiance(material, scene, { probe = false } = {}) {
  const discs = scene.discs ?? [], spheres = scene.spheres ?? [];
  const light = scene.light;
  // GLSL ES has no zero-length arrays: with no mirror of a kind its arrays keep one unused entry.
  const none = [{ center: { x: 0, y: 1, z: 0 }, normal: { x: 0, y: -1, z: 0 }, radius: 1, reflectance: 0 }];
  const d = discs.length ? discs : none, s = spheres.length ? spheres : none;
  const uniforms = {
    srefl_light: { value: light.position },
    srefl_intensity: { get value() { return light.intensity; } },
    srefl_disc_center: { value: d.map((m) => m.center) },
    srefl_disc_normal: { value: d.map((m) => m.normal) },
    srefl_disc_radius: { value: d.map((m) => m.radius) },
    srefl_disc_reflectance: { value: d.map((m) => m.reflectance) },
    srefl_sphere_center: { value: s.map((m) => m.center) },
    srefl_sphere_radius: { value: s.map((m) => m.radius) },
    srefl_sphere_reflectance: { value: s.map((m) => m.reflectance) },
  };
  const declarations = `
#define SREFL_DISCS ${discs.length}
#define SREFL_SPHERES ${spheres.length}
${LIBRARY}
uniform vec3 srefl_light;
uniform float srefl_intensity;
uniform vec3 srefl_disc_center[${d.length}];
uniform vec3 srefl_disc_normal[${d.length}];
uniform float srefl_disc_radius[${d.length}];
uniform float srefl_disc_reflectance[${d.length}];
uniform vec3 srefl_sphere_center[${s.length}];
uniform float srefl_sphere_radius[${s.length}];
uniform float srefl_sphere_reflectance[${s.length}];
varying vec3 vSreflWorld;
// E at the floor point F [W/m^2], all mirrors.
float srefl_reflected_irradiance(vec3 F) {
    float E = 0.0;
    for (int k = 0; k < SREFL_DISCS; ++k)
        E += srefl_circle_irradiance_exact(F, srefl_light, srefl_intensity, srefl_disc_center[k],
                                           srefl_disc_normal[k], srefl_disc_radius[k], srefl_disc_reflectance[k]);
    for (int k = 0; k < SREFL_SPHERES; ++k)
        E += srefl_sphere_irradiance_exact(F, srefl_light, srefl_intensity, srefl_sphere_center[k],
                                           srefl_sphere_radius[k], srefl_sphere_reflectance[k]);
    return E;
}
`;
  material.onBeforeCompile = (shader) => {
    Object.assign(shader.uniforms, uniforms);
    shader.vertexShader = shader.vertexShader
      .replace("#include <common>", "#include <common>\nvarying vec3 vSreflWorld;")
      .replace("#include <project_vertex>",
               "#include <project_vertex>\nvSreflWorld = (modelMatrix * vec4(transformed, 1.0)).xyz;");
    // On the plane y = 0 the interpolated height is rounding (~1e-7), not height: F.y is 0.
    const term = `#include <lights_fragment_end>
float sreflE = srefl_reflected_irradiance(vec3(vSreflWorld.x, 0.0, vSreflWorld.z));
reflectedLight.directDiffuse += sreflE * BRDF_Lambert(material.diffuseContribution);`;
    shader.fragmentShader = shader.fragmentShader
      .replace("#include <common>", "#include <common>\n" + declarations)
      .replace("#include <lights_fragment_end>", term)
      .replace("#include <dithering_fragment>", "#include <dithering_fragment>\n" +
               (probe ? "gl_FragColor = vec4(sreflE, vSreflWorld.x, vSreflWorld.z, 1.0);" : ""));
  };
  // three caches programs by this key: a probe and a lit floor are different programs.
  material.customProgramCacheKey = () => `srefl:${discs.length}:${spheres.length}:${probe}`;
  return uniforms;
}
