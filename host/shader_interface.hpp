// The composed floor shader's interface, in one place: every uniform block's binding, name and
// std140 layout, the arrays' limits, and the names of the macros the host defines. GL-free: a
// Vulkan host or a WebGL test reads the same numbers and uploads the same bytes
// (draw/pack_blocks.hpp). The shader prologue (compose/shader_compose.cpp) writes the bindings and
// counts as SREFL_HOST_ defines from here, so the GLSL holds no binding literal; the GL test
// tests/gl/test_shader_interface.cpp compares every block and member offset below with what the
// GLSL compiler lays out, and docs/interface.md describes them for outsiders.
//
// Macro families of glsl/floor and glsl/view (docs/interface.md "Macros"):
//   SREFL_HOST_...   inputs the host defines in the prologue (bindings, counts, the terms compiled in);
//   SREFL_OPT_...    user options with a default, #ifndef'd in the file that reads them;
//   SREFL_GUARD_...  include guards.
// (glsl/lib keeps its own convention: SREFL_<FUNCTION> guards, SREFL_<FUNCTION>_<OPTION> options.)
//
// To add an object kind: a Binding and block name for its per-object block (and one for its
// per-light x object pairs if it has them), an element struct with its static_asserts, a count
// in BlockCounts and its entries in floor_block_layouts; draw/draw_list.hpp and
// draw/pack_blocks.cpp then fill it. A new per-light field: a member of LightStd140 (the std140
// rules: a vec3 with a float after it, or a new vec4), its static_assert, and its GLSL member.
#pragma once
#include <cstddef>
#include <string>
#include <vector>

namespace srefl {

// Binding points of the floor shader's uniform blocks (GL: glUniformBlockBinding; Vulkan:
// layout(binding = ...), written by the vk450 prologue). 3 and 4 belong to the passes.
enum Binding : int {
    kBindingLights = 0,        // SreflLights
    kBindingCircles = 1,       // SreflCircles
    kBindingSpheres = 2,       // SreflSpheres
    kBindingGrid = 3,          // SreflGrid: the map pass
    kBindingView = 4,          // SreflView: the camera view
    kBindingCirclePairs = 5,   // SreflCirclePairs: light x horizontal circle
    kBindingSpherePairs = 6,   // SreflSpherePairs: light x sphere
    kBindingTrace = 7,         // SreflTrace: the camera view's rays (glsl/view/trace.frag.glsl)
    kBindingLightSizes = 8,    // SreflLightSizes: only when some drawn light has a radius
    kBindingPolygons = 9,      // SreflPolygons
    kBindingPolygonPairs = 10, // SreflPolygonPairs: light x polygon (--method paper only)
    kBindingCylinders = 11,    // SreflCylinders
    kBindingOcclusion = 12,    // SreflOcclusion: only where some object may block another's light
    kBindingFootprint = 13,    // SreflFootprint: one term's footprint polygon (glsl/floor/footprint.glsl)
    kBindingCones = 17,        // SreflCones (14 to 16 are the texture units below)
    kBindingFresnel = 14,      // SreflFresnel: only where some drawn object has Fresnel (glsl/floor/fresnel.glsl)
};

// The tabulated spheres' texture array (glsl/floor/sphere_tables.glsl): its GL texture unit and
// its Vulkan binding (one number, clear of the blocks' bindings).
constexpr int kUnitSphereTables = 14;
// The map pass's state between its runs (glsl/floor/map_chunk.frag.glsl), the host's GL pass
// only: its two textures on this unit and the next.
constexpr int kUnitMapState = 15;

constexpr const char* kBlockLights = "SreflLights";
constexpr const char* kBlockCircles = "SreflCircles";
constexpr const char* kBlockSpheres = "SreflSpheres";
constexpr const char* kBlockGrid = "SreflGrid";
constexpr const char* kBlockView = "SreflView";
constexpr const char* kBlockCirclePairs = "SreflCirclePairs";
constexpr const char* kBlockSpherePairs = "SreflSpherePairs";
constexpr const char* kBlockLightSizes = "SreflLightSizes";
constexpr const char* kBlockPolygons = "SreflPolygons";
constexpr const char* kBlockPolygonPairs = "SreflPolygonPairs";
constexpr const char* kBlockCylinders = "SreflCylinders";
constexpr const char* kBlockOcclusion = "SreflOcclusion";
constexpr const char* kBlockFootprint = "SreflFootprint";
constexpr const char* kBlockTrace = "SreflTrace";
constexpr const char* kBlockCones = "SreflCones";
constexpr const char* kBlockFresnel = "SreflFresnel";

// Largest arrays a variant takes: std140 vec4 arrays in the 16 KiB every GL 3.3 guarantees
// (GL_MAX_UNIFORM_BLOCK_SIZE >= 16384: 1024 lights x 16 B; 512 objects x 2 vec4).
constexpr std::size_t kMaxObjectsPerKind = 512;
constexpr std::size_t kMaxLights = 1024;
// The uniform block size every GL 3.3 and WebGL 2 guarantees (GL_MAX_UNIFORM_BLOCK_SIZE >= 16384).
constexpr std::size_t kMaxUniformBlockBytes = 16384;
// A polygon takes 18 vec4 (16 vertices, its plane, its normal), a light x polygon pair 18 more
// (16 corners, the virtual light, the count): 56 of either fit the 16 KiB. A cylinder takes 3.
// Scene loading refuses more (host/scene.cpp: exit 2 naming `objects`).
constexpr std::size_t kPolygonVec4s = 18;
constexpr std::size_t kMaxPolygons = kMaxUniformBlockBytes / (16 * kPolygonVec4s);      // 56
constexpr std::size_t kMaxPolygonPairs = kMaxUniformBlockBytes / (16 * kPolygonVec4s);  // lights x polygons
constexpr std::size_t kMaxCylinders = kMaxUniformBlockBytes / (16 * 3);                  // 341
constexpr std::size_t kMaxCones = kMaxUniformBlockBytes / (16 * 3);                      // 341, 3 vec4 as a cylinder
// SREFL_HOST_SPHERE_PAIRS' z past any cutoff: no early-out (a float, below FLT_MAX).
constexpr float kNoCutoff = 3e38f;

// std140 elements. Positions are relative to the pass's origin (y = 0), in scene units.
struct LightStd140 {  // SreflLights.srefl_light[SREFL_HOST_LIGHT_COUNT]
    float position[3];
    float intensity;  // I [W/sr]
};
// Lights with a size: a block of their own rather than a LightStd140 member, so a scene of point
// lights declares and uploads none of it (its shader holds no size code).
struct LightSizeStd140 {  // SreflLightSizes.srefl_light_size[SREFL_HOST_LIGHT_COUNT]
    float radius;         // rho, the light sphere's radius (0: a point)
    float unused[3];
};
struct CircleCenterStd140 {  // SreflCircles.srefl_circle_center[SREFL_HOST_CIRCLE_COUNT]
    float center[3];         // P
    float radius;            // r
};
struct CircleNormalStd140 {  // SreflCircles.srefl_circle_normal[SREFL_HOST_CIRCLE_COUNT]
    float normal[3];         // unit n
    float reflectance;       // R in [0, 1]
};
struct SphereCenterStd140 {  // SreflSpheres.srefl_sphere_center[SREFL_HOST_SPHERE_COUNT]
    float center[3];         // C
    float radius;            // r
};
struct SphereMaterialStd140 {  // SreflSpheres.srefl_sphere_material[SREFL_HOST_SPHERE_COUNT]
    float reflectance;         // R
    float unused[3];
};
// SreflCirclePairs.srefl_circle_pair[2 * SREFL_HOST_LIGHT_COUNT * SREFL_HOST_HORIZONTAL_CIRCLE_COUNT]:
// one pair = two vec4, pair p = light * SREFL_HOST_HORIZONTAL_CIRCLE_COUNT + circle.
struct CirclePairStd140 {
    float patch[3];          // (xs, zs, r1): the lit circle on the floor (ref::circle_patch_paper)
    float unused;
    float virtual_light[3];  // L' (ref::mirror_virtual_light)
    float power;             // R I [W/sr]
};
// SreflSpherePairs.srefl_sphere_cutoff[SREFL_HOST_LIGHT_COUNT * SREFL_HOST_SPHERE_COUNT],
// p = light * SREFL_HOST_SPHERE_COUNT + sphere.
struct SpherePairStd140 {
    float center_xz[2];  // the floor point below the sphere's center
    float cutoff2;       // rho_c^2 (ref::sphere_cutoff_radius); kNoCutoff: none
    float table_scale;   // 1/c, c the center's height: the tabulated field's warp (glsl/lib/sphere_table_warp.glsl)
};
// SreflPolygons: srefl_polygon_vertex[16 * SREFL_HOST_POLYGON_COUNT] (polygon k's vertex i at
// 16 k + i; unused ones zero), then srefl_polygon_plane[N_P], then srefl_polygon_normal[N_P].
struct PolygonVertexStd140 {
    float position[3];  // V_i
    float unused;
};
struct PolygonPlaneStd140 {
    float center[3];  // P: the centroid
    float count;      // the vertex count, 3 to 16 (an integer in a float)
};
struct PolygonNormalStd140 {
    float normal[3];  // unit n
    float reflectance;  // R
};
// SreflPolygonPairs (--method paper): srefl_polygon_corner[16 * N_L * N_P] (pair p's corner i
// at 16 p + i, p = light * SREFL_HOST_POLYGON_COUNT + polygon), then srefl_polygon_patch[2 N_L N_P]:
// [2 p] = (L', R I), [2 p + 1] = (corner count, 0 when unbounded: the exact test, 0, 0).
struct PolygonCornerStd140 {
    float position[3];  // the vertex's floor image (x, 0, z) (ref::polygon_patch_paper)
    float unused;
};
struct PolygonPatchStd140 {
    float virtual_light[3];  // L'
    float power;             // R I [W/sr]
    float count;             // corners, 3 to 16; 0: unbounded, the exact test instead
    float unused[3];
};
// SreflCylinders: srefl_cylinder_center[N_Y], srefl_cylinder_axis[N_Y], srefl_cylinder_material[N_Y].
struct CylinderCenterStd140 {
    float center[3];  // C
    float radius;     // r
};
struct CylinderAxisStd140 {
    float axis[3];  // unit axis
    float height;   // h
};
// SreflFresnel.srefl_fresnel[SREFL_HOST_FRESNEL_COUNT]: one per drawn object of each kind that has
// an object with Fresnel, the kinds in the order circles, spheres, polygons, cylinders, cones
// (fresnel_offsets, draw/draw_list.hpp).
struct FresnelStd140 {
    float kind;  // 0 none (the constant reflectance), 1 Schlick, 2 the complex index
    float a;     // Schlick's r0, or n
    float k;     // the complex index's k
    float unused;
};
struct CylinderMaterialStd140 {
    float reflectance;  // R
    float side;         // 0 outer, 1 inner, 2 both (Side; read only by a variant with concave_cylinders)
    float unused[2];
};
// SreflCones: srefl_cone_center[N], srefl_cone_axis[N], srefl_cone_material[N].
struct ConeCenterStd140 {
    float center[3];  // C
    float r0;         // the radius at C - axis h/2
};
struct ConeAxisStd140 {
    float axis[3];  // unit axis
    float height;   // h
};
struct ConeMaterialStd140 {
    float reflectance;  // R
    float r1;           // the radius at C + axis h/2
    float unused[2];
};
// SreflOcclusion (docs/physics.md "Occlusion"; draw/occlusion_table.hpp):
// srefl_term_blockers[SREFL_HOST_OCCLUSION_TERMS], one per light x drawn mirror, then
// srefl_blocker[SREFL_HOST_BLOCKER_VEC4S]: the blockers by kind (discs 2 vec4, spheres 1,
// polygons 18, cylinders 2), each kind from its SREFL_HOST_BLOCKING_<KIND>_AT.
struct TermBlockersStd140 {
    unsigned mask[4];  // bit b of word K: blocker b of kind K (discs, spheres, polygons, cylinders)
};
struct BlockerStd140 {
    float value[4];  // per kind: disc (P, r), (n, 0); sphere (C, r); polygon 16 x (V_i, 0), (P, count), (n, 0);
                     // cylinder (C, r), (axis, h)
};
// A blocker's vec4s in srefl_blocker, per kind (discs, spheres, polygons, cylinders).
constexpr int kBlockerVec4s[4] = {2, 1, 18, 2};

// SreflFootprint (issue 15): the convex polygon on the floor one light x object term is drawn
// over (ref::patch_footprint), a triangle fan of its corners, and the pass's clip matrix. A
// footprint of more corners takes the full floor instead.
constexpr std::size_t kMaxFootprintCorners = 128;
struct FootprintStd140 {
    float clip[16];  // srefl_footprint_clip: column-major, clip from origin-relative floor points
    float corner[kMaxFootprintCorners][4];  // srefl_footprint_corner: xy the corner's (x, z) relative to the origin, zw unused
};

struct GridStd140 {  // SreflGrid.srefl_grid
    float x0, z0;    // the map's corner (smallest x, z), relative to the origin
    float dx, dz;    // pixel size
};
struct ViewStd140 {     // SreflView
    float clip[16];     // srefl_view_clip: column-major, clip from origin-relative world coordinates
    float floor[4];     // srefl_view_floor: the floor quad x0, z0, x1, z1
    float shading[4];   // srefl_view_shading: albedo, exposure, 1 with the direct light / 0 without, unused
};

static_assert(sizeof(LightStd140) == 16 && offsetof(LightStd140, intensity) == 12, "std140 vec4");
static_assert(sizeof(LightSizeStd140) == 16 && offsetof(LightSizeStd140, radius) == 0, "std140 vec4");
static_assert(sizeof(CircleCenterStd140) == 16 && offsetof(CircleCenterStd140, radius) == 12, "std140 vec4");
static_assert(sizeof(CircleNormalStd140) == 16 && offsetof(CircleNormalStd140, reflectance) == 12, "std140 vec4");
static_assert(sizeof(SphereCenterStd140) == 16 && offsetof(SphereCenterStd140, radius) == 12, "std140 vec4");
static_assert(sizeof(SphereMaterialStd140) == 16 && offsetof(SphereMaterialStd140, reflectance) == 0, "std140 vec4");
static_assert(sizeof(CirclePairStd140) == 32 && offsetof(CirclePairStd140, virtual_light) == 16 &&
                  offsetof(CirclePairStd140, power) == 28, "two std140 vec4");
static_assert(sizeof(SpherePairStd140) == 16 && offsetof(SpherePairStd140, cutoff2) == 8, "std140 vec4");
static_assert(sizeof(PolygonVertexStd140) == 16 && sizeof(PolygonCornerStd140) == 16, "std140 vec4");
static_assert(sizeof(PolygonPlaneStd140) == 16 && offsetof(PolygonPlaneStd140, count) == 12, "std140 vec4");
static_assert(sizeof(PolygonNormalStd140) == 16 && offsetof(PolygonNormalStd140, reflectance) == 12, "std140 vec4");
static_assert(sizeof(PolygonPatchStd140) == 32 && offsetof(PolygonPatchStd140, power) == 12 &&
                  offsetof(PolygonPatchStd140, count) == 16, "two std140 vec4");
static_assert(16 * sizeof(PolygonVertexStd140) + sizeof(PolygonPlaneStd140) + sizeof(PolygonNormalStd140) ==
                  16 * kPolygonVec4s && 16 * sizeof(PolygonCornerStd140) + sizeof(PolygonPatchStd140) == 16 * kPolygonVec4s,
              "kPolygonVec4s");
static_assert(sizeof(CylinderCenterStd140) == 16 && offsetof(CylinderCenterStd140, radius) == 12, "std140 vec4");
static_assert(sizeof(CylinderAxisStd140) == 16 && offsetof(CylinderAxisStd140, height) == 12, "std140 vec4");
static_assert(sizeof(CylinderMaterialStd140) == 16 && offsetof(CylinderMaterialStd140, reflectance) == 0, "std140 vec4");
static_assert(sizeof(ConeCenterStd140) == 16 && offsetof(ConeCenterStd140, r0) == 12, "std140 vec4");
static_assert(sizeof(ConeAxisStd140) == 16 && offsetof(ConeAxisStd140, height) == 12, "std140 vec4");
static_assert(sizeof(ConeMaterialStd140) == 16 && offsetof(ConeMaterialStd140, r1) == 4, "std140 vec4");
static_assert(sizeof(FootprintStd140) == 64 + 16 * kMaxFootprintCorners && offsetof(FootprintStd140, corner) == 64,
              "std140 mat4, vec4[]");
static_assert(sizeof(GridStd140) == 16 && offsetof(GridStd140, dz) == 12, "std140 vec4");
static_assert(sizeof(TermBlockersStd140) == 16 && sizeof(BlockerStd140) == 16, "std140 uvec4, vec4");
static_assert(sizeof(ViewStd140) == 96 && offsetof(ViewStd140, floor) == 64 && offsetof(ViewStd140, shading) == 80,
              "std140 mat4, vec4, vec4");

// SreflTrace: the camera and the environment of the camera view's rays (glsl/view/trace_block.glsl).
struct TraceStd140 {
    float eye[4];          // srefl_trace_eye: the camera relative to the view's origin, w: a reflected ray's t0
    float right[4];        // srefl_trace_right: right * tan(fov/2) * aspect, w: the target's width [pixels]
    float up[4];           // srefl_trace_up: up * tan(fov/2), w: the target's height [pixels]
    float forward[4];      // srefl_trace_forward: the unit view direction, w unused
    float environment[4];  // srefl_trace_environment: rgb radiance [W/(sr m^2)], w unused
};
static_assert(sizeof(TraceStd140) == 80 && offsetof(TraceStd140, environment) == 64, "std140 5 x vec4");

// The counts a floor variant's arrays are sized by (the SREFL_HOST_..._COUNT defines).
struct BlockCounts {
    int lights = 1;              // SREFL_HOST_LIGHT_COUNT, >= 1 (a block needs one element)
    int circles = 0;             // SREFL_HOST_CIRCLE_COUNT
    int horizontal_circles = 0;  // SREFL_HOST_HORIZONTAL_CIRCLE_COUNT: the first circles, by characteristic points
    int spheres = 0;             // SREFL_HOST_SPHERE_COUNT
    int polygons = 0;            // SREFL_HOST_POLYGON_COUNT
    bool polygon_patches = false;  // SreflPolygonPairs declared (--method paper, polygons > 0)
    int cylinders = 0;           // SREFL_HOST_CYLINDER_COUNT
    int cones = 0;               // SREFL_HOST_CONE_COUNT
    bool sized_lights = false;   // some drawn light has a radius > 0: SreflLightSizes (with discs or polygons)
    int occlusion_terms = 0;     // SREFL_HOST_OCCLUSION_TERMS; 0: no SreflOcclusion
    int blocker_vec4s = 0;       // SREFL_HOST_BLOCKER_VEC4S
    int fresnel_objects = 0;     // SREFL_HOST_FRESNEL_COUNT; 0: no SreflFresnel
};

// One member of a block as GLSL introspection names it (an array: its first element).
struct MemberLayout {
    const char* name;
    std::size_t offset;
};
struct BlockLayout {
    int binding;
    const char* name;
    std::size_t size;  // GL_UNIFORM_BLOCK_DATA_SIZE
    std::vector<MemberLayout> members;
};

// The scene blocks of a floor variant with these counts: those it declares, in binding order.
// A block with no element (no horizontal circle) is not declared and not listed.
inline std::vector<BlockLayout> floor_block_layouts(const BlockCounts& c) {
    std::vector<BlockLayout> out;
    const std::size_t L = std::size_t(c.lights), C = std::size_t(c.circles), S = std::size_t(c.spheres),
                      H = std::size_t(c.horizontal_circles);
    out.push_back({kBindingLights, kBlockLights, L * sizeof(LightStd140), {{"srefl_light[0]", 0}}});
    if (C > 0)
        out.push_back({kBindingCircles, kBlockCircles, C * (sizeof(CircleCenterStd140) + sizeof(CircleNormalStd140)),
                       {{"srefl_circle_center[0]", 0}, {"srefl_circle_normal[0]", C * sizeof(CircleCenterStd140)}}});
    if (S > 0)
        out.push_back({kBindingSpheres, kBlockSpheres, S * (sizeof(SphereCenterStd140) + sizeof(SphereMaterialStd140)),
                       {{"srefl_sphere_center[0]", 0}, {"srefl_sphere_material[0]", S * sizeof(SphereCenterStd140)}}});
    if (H > 0)
        out.push_back({kBindingCirclePairs, kBlockCirclePairs, L * H * sizeof(CirclePairStd140),
                       {{"srefl_circle_pair[0]", 0}}});
    if (S > 0)
        out.push_back({kBindingSpherePairs, kBlockSpherePairs, L * S * sizeof(SpherePairStd140),
                       {{"srefl_sphere_cutoff[0]", 0}}});
    if (c.sized_lights && (C > 0 || c.polygons > 0))  // discs and polygons read it (spheres: the point formula at the center)
        out.push_back({kBindingLightSizes, kBlockLightSizes, L * sizeof(LightSizeStd140), {{"srefl_light_size[0]", 0}}});
    const std::size_t P = std::size_t(c.polygons), Y = std::size_t(c.cylinders);
    if (P > 0)
        out.push_back({kBindingPolygons, kBlockPolygons, P * 16 * kPolygonVec4s,
                       {{"srefl_polygon_vertex[0]", 0},
                        {"srefl_polygon_plane[0]", 16 * P * sizeof(PolygonVertexStd140)},
                        {"srefl_polygon_normal[0]", 16 * P * sizeof(PolygonVertexStd140) + P * sizeof(PolygonPlaneStd140)}}});
    if (P > 0 && c.polygon_patches)
        out.push_back({kBindingPolygonPairs, kBlockPolygonPairs, L * P * 16 * kPolygonVec4s,
                       {{"srefl_polygon_corner[0]", 0}, {"srefl_polygon_patch[0]", 16 * L * P * sizeof(PolygonCornerStd140)}}});
    if (Y > 0)
        out.push_back({kBindingCylinders, kBlockCylinders,
                       Y * (sizeof(CylinderCenterStd140) + sizeof(CylinderAxisStd140) + sizeof(CylinderMaterialStd140)),
                       {{"srefl_cylinder_center[0]", 0},
                        {"srefl_cylinder_axis[0]", Y * sizeof(CylinderCenterStd140)},
                        {"srefl_cylinder_material[0]", Y * (sizeof(CylinderCenterStd140) + sizeof(CylinderAxisStd140))}}});
    if (c.cones > 0) {
        const std::size_t K = std::size_t(c.cones);
        out.push_back({kBindingCones, kBlockCones,
                       K * (sizeof(ConeCenterStd140) + sizeof(ConeAxisStd140) + sizeof(ConeMaterialStd140)),
                       {{"srefl_cone_center[0]", 0},
                        {"srefl_cone_axis[0]", K * sizeof(ConeCenterStd140)},
                        {"srefl_cone_material[0]", K * (sizeof(ConeCenterStd140) + sizeof(ConeAxisStd140))}}});
    }
    if (c.occlusion_terms > 0) {
        const std::size_t T = std::size_t(c.occlusion_terms), B = std::size_t(c.blocker_vec4s);
        out.push_back({kBindingOcclusion, kBlockOcclusion, T * sizeof(TermBlockersStd140) + B * sizeof(BlockerStd140),
                       {{"srefl_term_blockers[0]", 0}, {"srefl_blocker[0]", T * sizeof(TermBlockersStd140)}}});
    }
    if (c.fresnel_objects > 0)
        out.push_back({kBindingFresnel, kBlockFresnel, std::size_t(c.fresnel_objects) * sizeof(FresnelStd140),
                       {{"srefl_fresnel[0]", 0}}});
    return out;
}
inline BlockLayout grid_block_layout() { return {kBindingGrid, kBlockGrid, sizeof(GridStd140), {{"srefl_grid", 0}}}; }
inline BlockLayout view_block_layout() {
    return {kBindingView, kBlockView, sizeof(ViewStd140),
            {{"srefl_view_clip", offsetof(ViewStd140, clip)},
             {"srefl_view_floor", offsetof(ViewStd140, floor)},
             {"srefl_view_shading", offsetof(ViewStd140, shading)}}};
}

inline BlockLayout footprint_block_layout() {
    return {kBindingFootprint, kBlockFootprint, sizeof(FootprintStd140),
            {{"srefl_footprint_clip", offsetof(FootprintStd140, clip)},
             {"srefl_footprint_corner[0]", offsetof(FootprintStd140, corner)}}};
}

inline BlockLayout trace_block_layout() {
    return {kBindingTrace, kBlockTrace, sizeof(TraceStd140),
            {{"srefl_trace_eye", offsetof(TraceStd140, eye)},
             {"srefl_trace_right", offsetof(TraceStd140, right)},
             {"srefl_trace_up", offsetof(TraceStd140, up)},
             {"srefl_trace_forward", offsetof(TraceStd140, forward)},
             {"srefl_trace_environment", offsetof(TraceStd140, environment)}}};
}

// Every block name and binding, for the GL binding and the prologue's defines.
struct BlockBinding {
    int binding;
    const char* name;
    const char* define;  // the prologue's SREFL_HOST_BINDING_... macro
};
inline const std::vector<BlockBinding>& block_bindings() {
    static const std::vector<BlockBinding> all{
        {kBindingLights, kBlockLights, "SREFL_HOST_BINDING_LIGHTS"},
        {kBindingCircles, kBlockCircles, "SREFL_HOST_BINDING_CIRCLES"},
        {kBindingSpheres, kBlockSpheres, "SREFL_HOST_BINDING_SPHERES"},
        {kBindingGrid, kBlockGrid, "SREFL_HOST_BINDING_GRID"},
        {kBindingView, kBlockView, "SREFL_HOST_BINDING_VIEW"},
        {kBindingCirclePairs, kBlockCirclePairs, "SREFL_HOST_BINDING_CIRCLE_PAIRS"},
        {kBindingSpherePairs, kBlockSpherePairs, "SREFL_HOST_BINDING_SPHERE_PAIRS"},
        {kBindingTrace, kBlockTrace, "SREFL_HOST_BINDING_TRACE"},
        {kBindingLightSizes, kBlockLightSizes, "SREFL_HOST_BINDING_LIGHT_SIZES"},
        {kBindingPolygons, kBlockPolygons, "SREFL_HOST_BINDING_POLYGONS"},
        {kBindingPolygonPairs, kBlockPolygonPairs, "SREFL_HOST_BINDING_POLYGON_PAIRS"},
        {kBindingCylinders, kBlockCylinders, "SREFL_HOST_BINDING_CYLINDERS"},
        {kBindingOcclusion, kBlockOcclusion, "SREFL_HOST_BINDING_OCCLUSION"},
        {kBindingFootprint, kBlockFootprint, "SREFL_HOST_BINDING_FOOTPRINT"},
        {kBindingCones, kBlockCones, "SREFL_HOST_BINDING_CONES"},
        {kBindingFresnel, kBlockFresnel, "SREFL_HOST_BINDING_FRESNEL"},
    };
    return all;
}

// The brute force's compute passes (glsl/splat/, `--method splat`): their own programs, so their
// binding points are apart from the floor shader's. Two uniform blocks, two storage buffers.
constexpr int kBindingSplatPair = 0;    // uniform SreflSplatPair
constexpr int kBindingSplatResolve = 1; // uniform SreflSplatResolve
constexpr int kBindingSplatCounts = 0;  // buffer SreflSplatCounts (std430 uint[])
constexpr int kBindingSplatMap = 1;     // buffer SreflSplatMap (std430 float[])
constexpr const char* kBlockSplatPair = "SreflSplatPair";
constexpr const char* kBlockSplatResolve = "SreflSplatResolve";

struct SplatPairStd140 {  // SreflSplatPair, one light x object pair
    float light[4];       // xyz: L relative to the map's origin, w: the light's radius (0 for a point)
    float object[4];      // xyz: center, w: radius
    float normal[4];      // xyz: the disc's unit normal, w: 1 sphere, 0 disc
    float axis[4];        // xyz: the cone's axis, w: 1 - cos(half-angle)
    float e1[4];          // xyz: perpendicular to the axis
    float e2[4];          // xyz: perpendicular to both
    float grid[4];        // x0, z0 relative to the origin; 1/dx, 1/dz
    unsigned info[4];     // photons N, pair index, seed, map width
    unsigned info2[4];    // map height
};
static_assert(sizeof(SplatPairStd140) == 144 && offsetof(SplatPairStd140, grid) == 96 &&
                  offsetof(SplatPairStd140, info) == 112 && offsetof(SplatPairStd140, info2) == 128,
              "std140: nine vec4 / uvec4");

struct SplatResolveStd140 {  // SreflSplatResolve, the resolve pass of one pair
    float weight;            // srefl_splat_weight: w = R I Omega / (N dx dz) [W/m^2 per photon]
    unsigned pixels;         // srefl_splat_pixels: width * height
    unsigned unused[2];
};
static_assert(sizeof(SplatResolveStd140) == 16 && offsetof(SplatResolveStd140, pixels) == 4, "std140 float, uint");

inline BlockLayout splat_resolve_block_layout() {
    return {kBindingSplatResolve, kBlockSplatResolve, sizeof(SplatResolveStd140),
            {{"srefl_splat_weight", offsetof(SplatResolveStd140, weight)},
             {"srefl_splat_pixels", offsetof(SplatResolveStd140, pixels)}}};
}

inline BlockLayout splat_pair_block_layout() {
    return {kBindingSplatPair, kBlockSplatPair, sizeof(SplatPairStd140),
            {{"srefl_splat_light", offsetof(SplatPairStd140, light)},
             {"srefl_splat_object", offsetof(SplatPairStd140, object)},
             {"srefl_splat_normal", offsetof(SplatPairStd140, normal)},
             {"srefl_splat_axis", offsetof(SplatPairStd140, axis)},
             {"srefl_splat_e1", offsetof(SplatPairStd140, e1)},
             {"srefl_splat_e2", offsetof(SplatPairStd140, e2)},
             {"srefl_splat_grid", offsetof(SplatPairStd140, grid)},
             {"srefl_splat_info", offsetof(SplatPairStd140, info)},
             {"srefl_splat_info2", offsetof(SplatPairStd140, info2)}}};
}

// The compute prologue's defines of these bindings.
inline std::string splat_binding_defines() {
    return "#define SREFL_HOST_BINDING_SPLAT_PAIR " + std::to_string(kBindingSplatPair) +
           "\n#define SREFL_HOST_BINDING_SPLAT_RESOLVE " + std::to_string(kBindingSplatResolve) +
           "\n#define SREFL_HOST_BINDING_SPLAT_COUNTS " + std::to_string(kBindingSplatCounts) +
           "\n#define SREFL_HOST_BINDING_SPLAT_MAP " + std::to_string(kBindingSplatMap) + "\n";
}

}  // namespace srefl
