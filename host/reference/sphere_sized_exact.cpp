#include "reference/sphere_sized_exact.hpp"
#include "constants.hpp"

#include "reference/quadrature.hpp"
#include "reference/sphere.hpp"

#include <glm/geometric.hpp>
#include <algorithm>
#include <cmath>

namespace srefl::ref {
namespace {

// The mirror point of normal n (relative to C: f = F - C, l = L - C): the vector p from the light's
// center to the nearest point of the reflected half-line, and the integrand h.
struct NormalRay {
    glm::dvec3 p;   // L's offset from the reflected half-line (t < 0: from M itself)
    double t;       // where along d the nearest point lies
    double h;       // max(N.omega, 0) (-n.omega) r^2/|M - F|^2
};

struct Mirror {
    glm::dvec3 f, l, N;
    double r;

    // The ray F -> M = C + r n and its reflection: omega its unit direction (G = |M - F|), c = omega.n,
    // d the reflected direction, q = L - M, t = q.d (the light's foot along d).
    struct Reflection {
        glm::dvec3 omega, d, q;
        double G, c, t;
    };
    Reflection reflect(glm::dvec3 n) const {
        const glm::dvec3 g = r * n - f;
        const double G = glm::length(g);
        const glm::dvec3 omega = g / G;
        const double c = glm::dot(omega, n);
        const glm::dvec3 d = omega - 2.0 * c * n;
        const glm::dvec3 q = l - r * n;
        return {omega, d, q, G, c, glm::dot(q, d)};
    }
    NormalRay at(glm::dvec3 n) const {
        const auto [omega, d, q, G, c, t] = reflect(n);
        return {t > 0.0 ? q - t * d : q, t, std::max(glm::dot(N, omega), 0.0) * -c * r * r / (G * G)};
    }
    // dp along the unit tangent e at n (t > 0): the chain rule through omega, d and t.
    glm::dvec3 dp(glm::dvec3 n, glm::dvec3 e) const {
        const auto [omega, d, q, G, c, t] = reflect(n);
        const glm::dvec3 domega = r * (e - omega * glm::dot(omega, e)) / G;
        const double dc = glm::dot(domega, n) + glm::dot(omega, e);
        const glm::dvec3 dd = domega - 2.0 * (dc * n + c * e);
        const glm::dvec3 dq = -r * e;
        const double dt = glm::dot(dq, d) + glm::dot(q, dd);
        return dq - dt * d - t * dd;
    }
};

// The interval of theta >= 0 on the great circle cos(theta) n0 + sin(theta) v where
// n.u >= c, i.e. A cos(theta) + B sin(theta) >= c (A = n0.u, B = v.u): [psi - alpha, psi + alpha],
// psi = atan2(B, A), alpha = acos(c/|(A, B)|), intersected into [lo, hi] (hi < lo: empty).
void clip_to_cap(double A, double B, double c, double& lo, double& hi) {
    const double len = std::hypot(A, B);
    if (!(c < len)) {  // no point of the circle in the cap (len = 0: n0 and v both on its axis)
        hi = lo - 1.0;
        return;
    }
    if (c <= -len) return;  // the whole circle: alpha = pi, whose interval would wrap
    // The center inside (or on the rim): |psi| <= alpha < pi, so this interval holds theta = 0.
    const double psi = std::atan2(B, A), alpha = std::acos(c / len);
    lo = std::max(lo, psi - alpha);
    hi = std::min(hi, psi + alpha);
}

// The same for a cap with c > 0 (the normals seen from F) in tau = tan(theta), by the signs of the
// arc's ends, (cos, sin)(psi +- alpha) ~ (A c -+ B S, B c +- A S) with S = sqrt(A^2 + B^2 - c^2)
// (alpha < pi/2): no trigonometry. The exit's tangent where it lies in [0, pi/2), none past it,
// empty before 0; the entry's where it lies in (0, pi/2), 0 before, empty past.
void clip_to_visible_cap(double A, double B, double c, double& lo, double& hi) {
    const double S2 = A * A + B * B - c * c;
    if (!(S2 > 0.0)) {
        hi = lo - 1.0;
        return;
    }
    const double S = std::sqrt(S2);
    const double ex = A * c - B * S, ey = B * c + A * S, px = A * c + B * S, py = B * c - A * S;
    if (ey < 0.0) hi = lo - 1.0;
    else if (ex > 0.0) hi = std::min(hi, ey / ex);
    if (py >= 0.0) {
        if (px > 0.0) lo = std::max(lo, py / px);
        else hi = lo - 1.0;
    }
}

}  // namespace

double sphere_sized_ray(glm::dvec2 u, glm::dvec3 n0, glm::dvec3 e1, glm::dvec3 e2, glm::dvec3 f, glm::dvec3 l, glm::dvec3 N,
                        double r, double b, double rb, double horizon, double rho, double irho, glm::dvec3 j, glm::dvec2 pc,
                        double f0, bool refine, int gauss, int secant_steps) {
    const Mirror mirror{f, l, N, r};
    const double cap = rb;
    const GaussLegendre gl = gauss_legendre(gauss);
    // t = J^-1 (cos phi, sin phi): the tangent direction whose image is that unit vector.
    const double cu = u.x, su = u.y, j11 = j.x, j12 = j.y, j22 = j.z;
    const double t2 = su / j22, t1 = (cu - j12 * t2) / j11;
    const double tl = std::hypot(t1, t2);
    const glm::dvec3 v = (t1 * e1 + t2 * e2) / tl;
    // The ray's normals n(tau) = (n0 + tau v)/sqrt(1 + tau^2) (the gnomonic map: no
    // trigonometry), tau = scale sigma.
    const double scale = rho * tl;
    auto normal = [&](double sigma) {
        const double tau = scale * sigma;
        return (n0 + tau * v) / std::sqrt(1.0 + tau * tau);
    };
    // The linear model |pc + sigma u| = 1 (sigma = s/rho, s the image's radius).
    const double bq = pc.x * cu + pc.y * su, cq = glm::dot(pc, pc) - 1.0;
    const double sigma_g = -bq + std::sqrt(std::max(bq * bq - cq, 0.0));
    double sigma = sigma_g;
    if (refine) {
        // Secant on f(sigma) = |p|/rho - 1 from f(0) = f0; tau kept below 10 (84 degrees).
        double s0 = 0.0, g0 = f0, s1 = sigma_g;
        const double s_max = 10.0 / scale;
        for (int i = 0; i < secant_steps; ++i) {
            const double g1 = glm::length(mirror.at(normal(s1)).p) * irho - 1.0;
            const double s2 = g1 != g0 ? s1 - g1 * (s1 - s0) / (g1 - g0) : s1;
            s0 = s1, g0 = g1, s1 = std::clamp(s2, 0.0, s_max);
        }
        sigma = s1;
    }
    // Clip to the normals seen from F (n.(F - C) >= r) and above the receiver's plane.
    double lo = 0.0, hi = sigma * scale;
    clip_to_visible_cap(glm::dot(n0, f) / b, glm::dot(v, f) / b, cap, lo, hi);
    double th_lo = 0.0, th_hi = kPi / 2.0;
    clip_to_cap(glm::dot(n0, N), glm::dot(v, N), horizon, th_lo, th_hi);
    if (th_lo > 0.0) lo = std::max(lo, th_lo < kPi / 2.0 ? std::tan(th_lo) : 1e300);
    if (th_hi < kPi / 2.0) hi = std::min(hi, th_hi > 0.0 ? std::tan(th_hi) : -1.0);
    const double s_lo = scale > 0.0 ? lo / scale : 0.0;
    const double s_hi = scale > 0.0 ? hi / scale : sigma;
    if (!(s_hi > s_lo)) return 0.0;
    double ray = 0.0;
    for (int node = 0; node < gauss; ++node) {
        const double sj = 0.5 * (s_lo + s_hi) + 0.5 * (s_hi - s_lo) * gl.nodes[node];
        const double tau2 = scale * scale * sj * sj;
        ray += gl.weights[node] * mirror.at(normal(sj)).h * sj / ((1.0 + tau2) * std::sqrt(1.0 + tau2));
    }
    return 0.5 * (s_hi - s_lo) * ray;
}

double sphere_irradiance_exact_sized(glm::dvec3 F, glm::dvec3 N, glm::dvec3 L, double I, double rho, glm::dvec3 C,
                                     double r, double R, int azimuths, int gauss, int secant_steps, double linear_angle) {
    if (!(L.y > 0.0)) return 0.0;
    const Mirror mirror{F - C, L - C, N, r};
    const double a = glm::length(mirror.l), b = glm::length(mirror.f);
    if (!(a > r) || !(b > r)) return 0.0;
    // The plane of L, C, F (ex towards L) and the center of the polar rule: the normal of the
    // light's center's reflection (n0), or, where F is in the shadow of that center, the
    // silhouette's normal on L's side (the light's image, if any, touches the silhouette there).
    const glm::dvec3 ex = mirror.l / a;
    const double fx = glm::dot(mirror.f, ex);
    glm::dvec3 e = mirror.f - fx * ex;
    const double fy = glm::length(e);
    glm::dvec3 ey;
    if (fy > 1e-12 * b) ey = e / fy;
    else {
        const glm::dvec3 helper = std::abs(ex.x) < 0.5 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
        ey = glm::normalize(glm::cross(ex, helper));
    }
    glm::dvec2 m = alhazen_reflection_normal(a, {fx, fy}, r);
    const bool center_lit = m.x != 0.0 || m.y != 0.0;
    if (!center_lit) {
        if (!(rho > 0.0)) return 0.0;
        const glm::dvec2 u = glm::dvec2(fx, fy) / b;
        const double rb = r / b, qb = std::sqrt(std::max(1.0 - rb * rb, 0.0));
        m = {u.x * rb + u.y * qb, u.y * rb - u.x * qb};  // u turned back towards L by acos(r/b)
    }
    const glm::dvec3 n0 = m.x * ex + m.y * ey;
    const glm::dvec3 e1 = -m.y * ex + m.x * ey, e2 = glm::cross(ex, ey);
    const NormalRay c0 = mirror.at(n0);
    // J: the tangent plane at n0 -> the plane across the reflected ray at L, upper triangular in
    // the bases (e1, e2) and (k1, k2), k1 along dp/de1.
    const glm::dvec3 P1 = mirror.dp(n0, e1), P2 = mirror.dp(n0, e2);
    const double j11 = glm::length(P1);
    const glm::dvec3 k1 = P1 / j11;
    const double j12 = glm::dot(P2, k1);
    const glm::dvec3 rest = P2 - j12 * k1;
    const double j22 = glm::length(rest);
    const glm::dvec3 k2 = rest / j22;
    const double det = j11 * j22;
    if (!(det > 0.0)) return 0.0;
    // The light's center's offset in the image plane, in units of rho (0 where n0 reflects it).
    const glm::dvec2 pc = center_lit ? glm::dvec2(0.0) : glm::dvec2(glm::dot(c0.p, k1), glm::dot(c0.p, k2)) / rho;
    const double f0 = center_lit ? -1.0 : glm::length(c0.p) / rho - 1.0;
    if (!(f0 < 0.0)) return 0.0;  // the silhouette's nearest ray misses the light
    const double cap = r / b, horizon = glm::dot(N, mirror.f) / r;
    // The secant for every ray or for none: rays refined and rays not would break the cancellation
    // of the linear model's first-order error between opposite rays. rho |J|_F/det bounds the
    // rays' largest angle rho |J^-1 u| (the linear model's edge at sigma = 1 where n0 reflects L).
    const bool refine = rho * std::sqrt(j11 * j11 + j12 * j12 + j22 * j22) / det > linear_angle;
    double sum = 0.0;
    for (int k = 0; k < azimuths; ++k) {
        const double phi = 2.0 * kPi * (k + 0.5) / azimuths;
        sum += sphere_sized_ray({std::cos(phi), std::sin(phi)}, n0, e1, e2, mirror.f, mirror.l, N, r, b, cap, horizon, rho,
                                1.0 / rho, {j11, j12, j22}, pc, f0, refine, gauss, secant_steps);
    }
    // R Le dn with Le = I/(pi rho^2); in the gnomonic polar coordinates (tau, psi) dn =
    // tau dtau dpsi/(1 + tau^2)^(3/2), and tau dtau dpsi = rho^2 sigma dsigma dphi/det J.
    return R * I / kPi * (2.0 * kPi / azimuths) * sum / det;
}

}  // namespace srefl::ref
