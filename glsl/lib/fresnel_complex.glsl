// srefl_fresnel_complex: the unpolarized Fresnel reflectance of a surface of complex index
// n + ik seen from air (docs/physics.md "Fresnel"; pbrt's FrComplex).
//   n, k  the index: n > 0, k >= 0 (k = 0 a dielectric, k > 0 a metal), each <= 1e6
//   c     cos(theta), theta the angle of incidence (clamped to [0, 1])
// With a + ib = sqrt((n + ik)^2 - s^2), s^2 = 1 - c^2: Rs = ((a - c)^2 + b^2)/((a + c)^2 + b^2),
// Rp = Rs ((a c - s^2)^2 + (b c)^2)/((a c + s^2)^2 + (b c)^2), R = (Rs + Rp)/2: the sums of squares
// the textbook form's numerators and denominators are, so glass at normal incidence loses no
// digits; a and b come from the square root that does not cancel (a b = n k), so a metal of
// large k keeps its digits. Twin: ref::fresnel_complex (reference/fresnel.hpp); float32 against
// it: 4.8e-7 of R at most over c in [0, 1] for glass, water, gold, n and k up to 1e6 (measured by
// FresnelTwins_GL.ComplexMatchesItsTwin, which holds 2e-6); an index n < 1 with k = 0 has a
// critical angle where R has a square-root kink and n^2 - s^2 cancels: 2.4e-4 there (n = 0.6).
// Error: float32 <= 1.9e-6 abs (2e4 random n in [0.2, 4], k 0 or in [0, 5], cosines in [0, 1]);
//   model 0 (exact); measured by HeaderErrors_GL.fresnel_complex
#ifndef SREFL_FRESNEL_COMPLEX
#define SREFL_FRESNEL_COMPLEX
float srefl_fresnel_complex(float n, float k, float c) {
    c = clamp(c, 0.0, 1.0);
    float s2 = 1.0 - c * c;
    float t0 = n * n - k * k - s2;
    float ab2 = length(vec2(t0, 2.0 * n * k));
    float a, b;
    if (t0 >= 0.0) {
        a = sqrt(0.5 * (ab2 + t0));
        b = a > 0.0 ? n * k / a : 0.0;
    } else {
        b = sqrt(0.5 * (ab2 - t0));
        a = n * k / b;
    }
    float rs = ((a - c) * (a - c) + b * b) / ((a + c) * (a + c) + b * b);
    float bc = b * c;
    float rp = rs * ((a * c - s2) * (a * c - s2) + bc * bc) / ((a * c + s2) * (a * c + s2) + bc * bc);
    return 0.5 * (rs + rp);
}
#endif
