// srefl_cylinder_inner_irradiance: E at a receiver reflected by the INNER (concave) side surface of
// a mirror cylinder: a ring, a cup (docs/physics.md "Concave faces"). A receiver may see up to four
// reflection points; their contributions add, and E is infinite on the caustic where two meet.
//   F     the receiver point, N its unit normal (its front side; the floor: (0, 1, 0))
//   L     the light, I its intensity [W/sr]; the light may stand inside the cylinder
//   C     the center of the axis, axis its unit direction, r the radius, h the height (h/2 to
//         either side of C) [scene units]; R the reflectance in [0, 1]
//   self_occlusion  true: drop a path L -> S -> F that crosses the side surface anywhere else
//         (the scene's occlusion), and one whose S is at or under the floor
//   paths (out) how many paths light the receiver: a change of it across a pixel marks a fold
// Returns E [W/m^2]; 0 where no path lights the receiver or the light is at or under the floor.
//
// Method. In the plane perpendicular to the axis, with l, f the perpendicular parts of L - C and
// F - C over r (complex numbers) and S = r e^{i phi}, the law of reflection is
//   g(phi) = Im(l f e^{-2 i phi}) - Im((l + f) e^{-i phi}) = 0,
// a trigonometric polynomial of degree 2 (the unit-circle roots of Alhazen's quartic). Its critical
// points (g' = 0) are bracketed on SREFL_CYLINDER_INNER_SAMPLES samples, and one root is taken in
// each monotone arc between two of them, each by safeguarded Newton steps: two roots that nearly
// meet at a fold are still told apart. A root is an inner path where L and F lie inside its
// tangent plane and its axial position S_a = L_a + (F_a - L_a) s/(s + t) is within the height.
// Per path, the outer face's formula with the curvature's sign turned (the concave mirror focuses):
//   E = R I r c/((1 + kappa^2)(s + t)|r c (s + t) - 2 s t|) max(N.(S - F), 0)/|S - F|.
// C++ twin: srefl::ref::cylinder_inner_irradiance (host/reference/cylinder_faces.hpp), whose root
// finder is the same route in double with bisection; the formula is checked against a
// finite-difference Jacobian and photons (tests/unit/test_cylinder_faces.cpp).
// Error: float32 <= 4.6e-7 rel-L1 (64^2 receivers over three rings and cups, off a band one step
//   wide about the caustic's folds, where the counts of lit paths agree); model 0 (exact);
//   measured by HeaderErrors_GL.cylinder_inner_irradiance
// Positions: relative to (ox, 0, oz), a point on the floor near the fragment; y = height over the floor.
#ifndef SREFL_CYLINDER_INNER_IRRADIANCE
#define SREFL_CYLINDER_INNER_IRRADIANCE
#include "lib/constants.glsl"
#ifndef SREFL_CYLINDER_INNER_SAMPLES
#define SREFL_CYLINDER_INNER_SAMPLES 48
#endif

// (g, g', g'') at phi; wsx = (w.x, w.y, s.x, s.y), w = l f, s = l + f.
vec3 srefl_cylinder_inner_g(vec4 ws, float phi) {
    float c = cos(phi), s = sin(phi);
    float c2 = c * c - s * s, s2 = 2.0 * c * s;
    float g = ws.y * c2 - ws.x * s2 - (ws.w * c - ws.z * s);
    float dg = -2.0 * (ws.x * c2 + ws.y * s2) + (ws.z * c + ws.w * s);
    float ddg = 4.0 * (ws.x * s2 - ws.y * c2) + (ws.w * c - ws.z * s);
    return vec3(g, dg, ddg);
}

// The root of component i (0: g, 1: g') in [a, b], where it changes sign: Newton from the middle,
// each step kept inside the shrinking bracket (a bisection where Newton leaves it).
float srefl_cylinder_inner_root(vec4 ws, float a, float b, int i) {
    float fa = srefl_cylinder_inner_g(ws, a)[i];
    float x = 0.5 * (a + b);
    for (int k = 0; k < 10; ++k) {
        vec3 v = srefl_cylinder_inner_g(ws, x);
        float fx = v[i], dfx = v[i + 1];
        bool same = (fx < 0.0) == (fa < 0.0);
        a = same ? x : a;
        b = same ? b : x;
        fa = same ? fx : fa;
        float nx = x - fx / dfx;
        x = (nx >= a && nx <= b) ? nx : 0.5 * (a + b);  // the root itself may be an end
    }
    return x;
}

// The other crossing of the segment A + t (B - A) with the infinite cylinder, than its known end
// (t_known 1: B on the surface, the roots' product; 0: A on it, their sum), inside (0, 1) and
// within the height.
bool srefl_cylinder_inner_crosses(vec3 A, vec3 B, float t_known, vec3 C, vec3 axis, float r, float h) {
    vec3 A0 = A - C, D = B - A;
    vec3 Ap = A0 - dot(A0, axis) * axis, Dp = D - dot(D, axis) * axis;
    float qa = max(dot(Dp, Dp), 1e-30);
    float t = t_known == 1.0 ? (dot(Ap, Ap) - r * r) / qa : -2.0 * dot(Ap, Dp) / qa;
    return t > 1e-4 && t < 1.0 - 1e-4 && abs(dot(A0 + t * D, axis)) <= 0.5 * h;
}

// The lit paths themselves: path[i] = (S, E of path i), i < the returned count (<= 4), for a
// caller that tests each path against other objects (the project's occlusion).
int srefl_cylinder_inner_paths(vec3 F, vec3 N, vec3 L, float I, vec3 C, vec3 axis, float r, float h, float R,
                               bool self_occlusion, out vec4 path[4]) {
    int n = 0;
    vec3 V = L - C, W = F - C;
    float La = dot(V, axis), Fa = dot(W, axis);
    vec3 helper = abs(axis.x) < 0.5 ? vec3(1.0, 0.0, 0.0) : vec3(0.0, 1.0, 0.0);
    vec3 e1 = normalize(cross(axis, helper)), e2 = cross(axis, e1);
    vec2 l = vec2(dot(V, e1), dot(V, e2)) / r, f = vec2(dot(W, e1), dot(W, e2)) / r;
    vec4 ws = vec4(l.x * f.x - l.y * f.y, l.x * f.y + l.y * f.x, l.x + f.x, l.y + f.y);

    float crit[4];
    int n_crit = 0;
    float step = SREFL_TWO_PI / float(SREFL_CYLINDER_INNER_SAMPLES);
    float prev = srefl_cylinder_inner_g(ws, 0.0).y;
    for (int k = 1; k <= SREFL_CYLINDER_INNER_SAMPLES; ++k) {
        float phi = float(k) * step;
        float cur = srefl_cylinder_inner_g(ws, phi).y;
        if ((prev < 0.0) != (cur < 0.0) && n_crit < 4) {
            crit[n_crit] = srefl_cylinder_inner_root(ws, phi - step, phi, 1);
            ++n_crit;
        }
        prev = cur;
    }
    for (int i = 0; i < 4; ++i) {
        if (i >= n_crit || n_crit < 2 || !(L.y > 0.0)) break;
        float a = crit[i], b = i + 1 < n_crit ? crit[i + 1] : crit[0] + SREFL_TWO_PI;
        if ((srefl_cylinder_inner_g(ws, a).x < 0.0) == (srefl_cylinder_inner_g(ws, b).x < 0.0)) continue;
        float phi = srefl_cylinder_inner_root(ws, a, b, 0);
        vec2 m = vec2(cos(phi), sin(phi));
        vec2 u = l - m, v = f - m;  // over r
        float un = dot(u, m), vn = dot(v, m);
        float sp = r * length(u), tp = r * length(v), st = sp + tp;
        float Sa = La + (Fa - La) * sp / st;
        vec3 S = C + r * (m.x * e1 + m.y * e2) + Sa * axis;
        vec3 dF = S - F;
        float facing = dot(N, dF) / length(dF);
        bool lit = un < 0.0 && vn < 0.0 && abs(Sa) <= 0.5 * h && facing > 0.0;
        if (self_occlusion)
            lit = lit && S.y > 0.0 && !srefl_cylinder_inner_crosses(L, S, 1.0, C, axis, r, h) &&
                  !srefl_cylinder_inner_crosses(S, F, 0.0, C, axis, r, h);
        float kappa = (Fa - La) / st;
        float rc = -un * r * r / sp;  // r cos_perp
        float e = R * I * rc / ((1.0 + kappa * kappa) * st * abs(rc * st - 2.0 * sp * tp)) * facing;
        if (lit) {
            path[n] = vec4(S, e);
            ++n;
        }
    }
    return n;
}

float srefl_cylinder_inner_irradiance(vec3 F, vec3 N, vec3 L, float I, vec3 C, vec3 axis, float r, float h, float R,
                                      bool self_occlusion, out int paths) {
    vec4 path[4];
    paths = srefl_cylinder_inner_paths(F, N, L, I, C, axis, r, h, R, self_occlusion, path);
    float E = 0.0;
    for (int i = 0; i < 4; ++i) E += i < paths ? path[i].w : 0.0;
    return E;
}
#endif
