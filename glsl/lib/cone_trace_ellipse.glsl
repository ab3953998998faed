// srefl_cone_trace_ellipse: where the cone from an apex to a ball (the virtual light) crosses a
// plane between them, an ellipse (docs/physics.md, "Lights with a size": the trace of the cone to the virtual light).
//   F    the cone's apex (the receiver point)
//   S    the ball's center (the virtual light L'), rho its radius (>= 0)
//   P    a point of the plane, n its unit normal
// Precondition: F and S on opposite sides of the plane, the ball clear of it (|(S - P).n| > rho).
// Returns mat3(center, major, minor): the ellipse's center (a point of the plane, in the inputs'
// coordinates) and its two semi-axis vectors in the plane, major = A e1 along the axis' tilt,
// minor = B (n x e1). With b = (F - P).n, v = S - F, v_n = v.n, v_t = v - v_n n (cos^2 gamma =
// v_n^2/|v|^2, sin^2 beta = rho^2/|v|^2, the cone's ends at |b| tan(gamma +- beta) from F's foot):
//   B = |b| rho / sqrt(v_n^2 - rho^2),  A = B sqrt(|v|^2 - rho^2) / sqrt(v_n^2 - rho^2),
//   center = Q0 + s rho^2 v_t / (v_n^2 - rho^2),  Q0 = F + s v, s = -b / v_n (the axis' crossing).
// The ellipse is not centred on Q0: its far end runs further than its near end. The support in an
// in-plane unit direction u is h = sqrt((u.major)^2 + (u.minor)^2), reached at the point
// center + ((u.major) major + (u.minor) minor)/h. No trigonometry; v_n^2 - rho^2 is formed as
// (|v_n| - rho)(|v_n| + rho) and |v|^2 - rho^2 as |v_t|^2 + that, so a light near the plane or a
// nearly vertical axis keeps its digits.
// Float32 against the twin (tests/gl/test_cone_trace_ellipse.cpp, llvmpipe): center 2.2e-7 of
// |F - P| + |S - P|, the support and its point <= 9e-6 of A; the axes over a wider range (planes
// to 60 deg, balls to 0.9 of their clearance), the Error line.
// Twin: srefl::ref::cone_trace_ellipse (host/reference/cone_trace_ellipse.hpp).
// Error: float32 <= 1.7e-5 rel (the center over |F - P| + |S - P|, the axes over A; 2e4 random
//   apexes and balls 0.1 to 3 off planes tilted to 60 deg, rho to 0.9 of the ball's clearance);
//   model 0 (exact); measured by HeaderErrors_GL.cone_trace_ellipse
// Positions: relative to (ox, 0, oz), a point on the floor near the fragment; y = height over the floor.
#ifndef SREFL_CONE_TRACE_ELLIPSE
#define SREFL_CONE_TRACE_ELLIPSE
mat3 srefl_cone_trace_ellipse(vec3 F, vec3 S, float rho, vec3 P, vec3 n) {
    float b = dot(F - P, n);
    vec3 v = S - F;
    float vn = dot(v, n);
    vec3 vt = v - vn * n;
    float vt2 = dot(vt, vt);
    float m2 = (abs(vn) - rho) * (abs(vn) + rho);  // v_n^2 - rho^2 > 0
    float s = -b / vn;
    float B = abs(b) * rho * inversesqrt(m2);
    float A = B * sqrt((vt2 + m2) / m2);
    // A nearly vertical axis: A = B to 1e-12, any e1 will do.
    vec3 e1 = vt2 > 1e-24 * vn * vn ? vt * inversesqrt(vt2)
                                    : normalize(cross(n, abs(n.x) < 0.9 ? vec3(1.0, 0.0, 0.0) : vec3(0.0, 1.0, 0.0)));
    vec3 center = F + s * v + (s * rho * rho / m2) * vt;
    return mat3(center, A * e1, B * cross(n, e1));
}
#endif
