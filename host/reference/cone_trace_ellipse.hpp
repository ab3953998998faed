// The trace of the cone from an apex to a ball (the virtual light) on a plane between them (docs/physics.md,
// "Lights with a size"). GLSL twin: glsl/lib/cone_trace_ellipse.glsl (srefl_cone_trace_ellipse,
// the same parameters in the same order; it returns mat3(center, major, minor)).
#pragma once
#include <glm/vec3.hpp>

namespace srefl::ref {

// An ellipse in a plane: its center and its two semi-axis vectors (in the plane, orthogonal).
struct ConeTraceEllipse {
    glm::dvec3 center;
    glm::dvec3 major;  // A e1, e1 along the cone axis' tilt from the plane's normal
    glm::dvec3 minor;  // B (n x e1)
};

// The cone from the apex F to the ball (center S, radius rho >= 0) crosses the plane (point P,
// unit normal n) in an ellipse. Precondition: F and S on opposite sides, |(S - P).n| > rho. With
// b = (F - P).n, v = S - F, v_n = v.n, v_t = v - v_n n:
//   B = |b| rho / sqrt(v_n^2 - rho^2),  A = B sqrt(|v|^2 - rho^2) / sqrt(v_n^2 - rho^2),
//   center = Q0 + s rho^2 v_t / (v_n^2 - rho^2),  Q0 = F + s v, s = -b / v_n.
// (The cone's ends along the tilt lie at |b| tan(gamma +- beta) from F's foot, gamma the axis'
// angle from n, sin beta = rho/|v|: their mean and half-difference.) The support in an in-plane
// unit direction u is h = sqrt((u.major)^2 + (u.minor)^2), reached at
// center + ((u.major) major + (u.minor) minor)/h. rho = 0: the point Q0, zero axes.
ConeTraceEllipse cone_trace_ellipse(glm::dvec3 F, glm::dvec3 S, double rho, glm::dvec3 P, glm::dvec3 n);

}  // namespace srefl::ref
