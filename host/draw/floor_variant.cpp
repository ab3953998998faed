#include "draw/floor_variant.hpp"

#include <tuple>

namespace srefl {

bool FloorVariant::operator<(const FloorVariant& o) const {
    return std::tie(method, lights, circles, horizontal_circles, spheres, polygons, polygon_patches, cylinders,
                    subsamples, direct_light, sphere_steps, sized_lights, sphere_table, filtered_edges, footprint_strips,
                    view_samples, direct_shadows, occlusion_mirrors, blockers, tested, concave_cylinders,
                    self_occlusion, cones, fresnel, fresnel_schlick,
                    fresnel_complex) <
           std::tie(o.method, o.lights, o.circles, o.horizontal_circles, o.spheres, o.polygons, o.polygon_patches,
                    o.cylinders, o.subsamples, o.direct_light, o.sphere_steps, o.sized_lights, o.sphere_table,
                    o.filtered_edges, o.footprint_strips, o.view_samples, o.direct_shadows, o.occlusion_mirrors, o.blockers, o.tested,
                    o.concave_cylinders, o.self_occlusion, o.cones, o.fresnel, o.fresnel_schlick, o.fresnel_complex);
}

}  // namespace srefl
