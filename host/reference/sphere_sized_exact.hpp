// Double-precision twin of glsl/lib/sphere_irradiance_exact_sized.glsl: a light with a size on
// the exact mirror sphere, integrated over the mirror's normals (docs/physics.md, "Lights with a
// size"). Independent of route (b) of sized_light_exact.hpp (which integrates the point formula
// over the light's surface): this one never calls the point formula.
#pragma once
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace srefl::ref {

// The GLSL defaults (SREFL_SPHERE_SIZED_AZIMUTHS, _GAUSS, _SECANT_STEPS, _LINEAR_ANGLE): the
// last is the angle [rad] of the set of normals below which its edge is the linear model's (no
// secant: float32 could not resolve |p| - rho there).
constexpr int kSphereSizedAzimuths = 12, kSphereSizedGauss = 3, kSphereSizedSecantSteps = 3;
constexpr double kSphereSizedLinearAngle = 3e-3;

// E [W/m^2] at the receiver F (unit normal N) from a uniform light sphere (center L, radius rho,
// intensity I [W/sr], radiance Le = I/(pi rho^2)) reflected by the mirror sphere (center C,
// radius r, reflectance R):
//   E = R Le Integral [the reflected ray of n meets the light] (N.omega)(-n.omega) r^2/|M - F|^2 dn
// over the unit normals n seen from F (M = C + r n, omega = (M - F)/|M - F|). rho = 0 gives the
// point formula's limit R I h(n0)/|det J| (Coddington's, sphere_irradiance_exact_at, to rounding).
// Method, error and cost: the GLSL file's header. azimuths even (the rule pairs opposite rays).
double sphere_irradiance_exact_sized(glm::dvec3 F, glm::dvec3 N, glm::dvec3 L, double I, double rho, glm::dvec3 C,
                                     double r, double R, int azimuths = kSphereSizedAzimuths,
                                     int gauss = kSphereSizedGauss, int secant_steps = kSphereSizedSecantSteps,
                                     double linear_angle = kSphereSizedLinearAngle);

// One ray of that rule (twin of glsl/lib/sphere_sized_ray.glsl, same parameters): the integral of
// h sigma dsigma/(1 + tau^2)^(3/2) along the normals normalize(n0 + tau v), v = J^-1 u (u unit in
// J's image plane, J's upper triangle j = (j11, j12, j22) in the basis e1, e2), out to the set's
// edge, clipped to the cap seen from F and the receiver's horizon. f = F - C, l = L - C; b = |f|,
// rb = r/b, horizon = N.f/r; pc and f0 the light center's offset over rho and |p(n0)|/rho - 1.
double sphere_sized_ray(glm::dvec2 u, glm::dvec3 n0, glm::dvec3 e1, glm::dvec3 e2, glm::dvec3 f, glm::dvec3 l, glm::dvec3 N,
                        double r, double b, double rb, double horizon, double rho, double irho, glm::dvec3 j, glm::dvec2 pc,
                        double f0, bool refine, int gauss = kSphereSizedGauss, int secant_steps = kSphereSizedSecantSteps);

}  // namespace srefl::ref
