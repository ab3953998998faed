// Double-precision reference for a cone's faces, concave included (docs/physics.md "Concave
// faces"). The frustum of cone.hpp: unit axis `axis` through C, radius r0 at C - axis h/2 and r1
// at C + axis h/2. The outer face alone keeps cone.hpp's solver (its outputs bit for bit); these
// functions add the inner face, where a floor point can see several reflection points (the
// caustic's folds are where two of them meet). No GLSL twin: the GPU passes leave a cone with an
// inner face to this reference.
#pragma once
#include "reference/cylinder_faces.hpp"

#include <glm/vec3.hpp>
#include <functional>

namespace srefl::ref {

// One reflection path L -> S -> F on the cone's side surface.
struct ConePath {
    glm::dvec3 S;
    glm::dvec3 n;   // the outward unit normal at S
    glm::dvec3 u1;  // the unit generator direction (the principal direction of curvature 0)
    double kappa;   // the other principal curvature's size, cos(beta)/r(S)
    bool inner;     // on the concave face: L and F inside the tangent plane's half-space
};

constexpr int kConeMaxPaths = 8;

// Every reflection point of L seen from F on the frustum's side surface, both faces. The residual
// g(phi) of cone.hpp (the bisector of the unit directions to L and F from the shortest path's
// point on the generator's line, across the generator) vanishes at a reflection on either face:
// the outer where (L - P).n > 0 and (F - P).n > 0, the inner where both are < 0; a root is kept
// where its point lies on the frustum (0 <= along <= 1, radius > 0). Each face's azimuth windows
// (cone_outer_windows, cone_inner_windows) are scanned in kConeFaceSteps equal steps: a sign
// change's root is found by the Illinois method inside its step, to double's resolution of phi; a
// sample where g comes closest to 0 without changing sign (a discrete extremum of g) is refined by
// a golden-section search over its two steps (to 4e-9 of them), and where that extremum crosses 0
// its two roots (a fold's pair that nearly meet) are found apart. What can be missed: a pair closer
// than the golden search's resolution (a floor point within ~1e-17 of the path lengths of a fold:
// nothing of a pixel's mean), and a pair whose two steps hold another critical point of g (near a
// cusp, where three roots meet). Returns how many (<= kConeMaxPaths) were written to paths.
constexpr int kConeFaceSteps = 32;
int cone_paths(glm::dvec3 F, glm::dvec3 L, glm::dvec3 C, glm::dvec3 axis, double r0, double r1, double h,
               ConePath paths[kConeMaxPaths]);

// E [W/m^2] at the receiver (F, unit normal N) of one path: cone.hpp's ray tube with the
// curvature's sign turned on the inner face,
//   E_perp = R I cos_i / (p |p cos_i - 2 s t kappa (1 - (v.u1)^2)|)
// (s = |S - L|, t = |F - S|, p = s + t, v the unit incident direction, cos_i = |v.n|), +inf on the
// caustic where the bracket is 0, times max(N.(S - F), 0)/t. The outer face's is
// cone_irradiance_receiver's. Checked against a finite-difference Jacobian of the traced ray map
// (tests/unit/test_cone_faces.cpp).
double cone_path_irradiance(const ConePath& q, glm::dvec3 F, glm::dvec3 N, glm::dvec3 L, double I, double R);

// The inner face's paths at (F, N) summed. With self_occlusion (the scene's occlusion), a path
// whose L -> S or S -> F meets the side surface elsewhere (segment_meets_cone on the leg trimmed
// by 1e-4 of its length at both ends, as the cylinder's) is dropped, and so is an S at or under
// the floor. 0 where the light is at or under the floor. paths (if given): how many paths light
// the receiver.
double cone_inner_irradiance(glm::dvec3 F, glm::dvec3 N, glm::dvec3 L, double I, glm::dvec3 C, glm::dvec3 axis,
                             double r0, double r1, double h, double R, bool self_occlusion, int* paths = nullptr);

// A path's factor on R (Fresnel's at its own angle of incidence); empty: 1.
using ConePathFactor = std::function<double(const ConePath& path, double cos_incidence)>;

// cone_inner_irradiance with each path also dropped where `blocked` says another object stands
// in it (the scene's occlusion), and weighted by `factor`.
double cone_inner_irradiance_unblocked(glm::dvec3 F, glm::dvec3 N, glm::dvec3 L, double I, glm::dvec3 C,
                                       glm::dvec3 axis, double r0, double r1, double h, double R,
                                       bool self_occlusion, const PathBlocked& blocked, int* paths,
                                       const ConePathFactor& factor = {});

}  // namespace srefl::ref
