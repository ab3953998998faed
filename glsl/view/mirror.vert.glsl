// The camera view's objects, one draw each, meshes made from the vertex index (no attributes):
// srefl_mirror_kind 0: a mirror disc, a fan of SREFL_OPT_DISC_SEGMENTS triangles (3 vertices each)
// around the center in the plane of srefl_mirror_normal; 1 (mirror sphere) and 2 (the light's marker): a
// latitude-longitude sphere, SREFL_OPT_SPHERE_STACKS x 2 SREFL_OPT_SPHERE_STACKS quads (6 vertices each);
// 3: a mirror polygon, a fan of srefl_mirror_count triangles (3 vertices each) from the centroid
// srefl_mirror_center.xyz through srefl_mirror_vertex[0..srefl_mirror_count); 4: a mirror
// cylinder's side, an open tube of SREFL_OPT_DISC_SEGMENTS quads (6 vertices each) around the axis
// srefl_mirror_normal through srefl_mirror_center.xyz, radius srefl_mirror_center.w, height
// srefl_mirror_height.
// Positions relative to the view's origin (host/gl/view_pass.cpp).
// Options: SREFL_OPT_DISC_SEGMENTS (default 96), SREFL_OPT_SPHERE_STACKS (default 48).
// Host inputs: SREFL_HOST_VERTEX_ID, SREFL_HOST_OUT(location); the blocks' (view_block.glsl,
// mirror_block.glsl).
#ifndef SREFL_OPT_DISC_SEGMENTS
#define SREFL_OPT_DISC_SEGMENTS 96
#endif
#ifndef SREFL_OPT_SPHERE_STACKS
#define SREFL_OPT_SPHERE_STACKS 48
#endif

#include "view/view_block.glsl"
#include "view/mirror_block.glsl"
#include "lib/constants.glsl"

SREFL_HOST_OUT(0) vec3 v_position;
SREFL_HOST_OUT(1) vec3 v_normal;

const float kTau = SREFL_TWO_PI;

void main() {
    int i = SREFL_HOST_VERTEX_ID;
    vec3 p, n;
    if (srefl_mirror_kind == 0) {
        // Any two unit vectors orthogonal to n span the disc's plane.
        vec3 a = abs(srefl_mirror_normal.y) < 0.9 ? vec3(0.0, 1.0, 0.0) : vec3(1.0, 0.0, 0.0);
        vec3 u = normalize(cross(srefl_mirror_normal.xyz, a));
        vec3 v = cross(srefl_mirror_normal.xyz, u);
        int corner = i % 3;
        float angle = kTau * float(i / 3 + (corner == 2 ? 1 : 0)) / float(SREFL_OPT_DISC_SEGMENTS);
        vec3 rim = cos(angle) * u + sin(angle) * v;
        p = srefl_mirror_center.xyz + (corner == 0 ? vec3(0.0) : srefl_mirror_center.w * rim);
        n = srefl_mirror_normal.xyz;
    } else if (srefl_mirror_kind == 3) {
        int corner = i % 3;
        int k = i / 3;
        int next = k + 1 == srefl_mirror_count ? 0 : k + 1;
        p = corner == 0 ? srefl_mirror_center.xyz : srefl_mirror_vertex[corner == 1 ? k : next].xyz;
        n = srefl_mirror_normal.xyz;
    } else if (srefl_mirror_kind == 4) {
        vec3 axis = srefl_mirror_normal.xyz;
        vec3 a = abs(axis.y) < 0.9 ? vec3(0.0, 1.0, 0.0) : vec3(1.0, 0.0, 0.0);
        vec3 u = normalize(cross(axis, a));
        vec3 v = cross(axis, u);
        int quad = i / 6;
        int corner = i % 6;
        int di = (corner == 1 || corner == 2 || corner == 4) ? 1 : 0;
        int dj = (corner == 2 || corner == 4 || corner == 5) ? 1 : 0;
        float angle = kTau * float(quad + di) / float(SREFL_OPT_DISC_SEGMENTS);
        n = cos(angle) * u + sin(angle) * v;
        p = srefl_mirror_center.xyz + srefl_mirror_center.w * n + (float(dj) - 0.5) * srefl_mirror_height * axis;
    } else {
        int quad = i / 6;
        int corner = i % 6;  // two triangles: (0,0) (1,0) (1,1) and (0,0) (1,1) (0,1)
        int di = (corner == 1 || corner == 2 || corner == 4) ? 1 : 0;
        int dj = (corner == 2 || corner == 4 || corner == 5) ? 1 : 0;
        float theta = 0.5 * kTau * float(quad / (2 * SREFL_OPT_SPHERE_STACKS) + dj) / float(SREFL_OPT_SPHERE_STACKS);
        float phi = kTau * float(quad % (2 * SREFL_OPT_SPHERE_STACKS) + di) / float(2 * SREFL_OPT_SPHERE_STACKS);
        n = vec3(sin(theta) * cos(phi), cos(theta), sin(theta) * sin(phi));
        p = srefl_mirror_center.xyz + srefl_mirror_center.w * n;
    }
    v_position = p;
    v_normal = n;
    gl_Position = srefl_view_clip * vec4(p, 1.0);
}
