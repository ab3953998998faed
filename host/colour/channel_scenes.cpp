#include "colour/channel_scenes.hpp"

namespace srefl {

Scene channel_scene(const Scene& scene, int c) {
    Scene s = scene;
    s.colour = false;
    for (Light& l : s.lights) {
        l.intensity *= l.color[c];
        l.color = glm::dvec3(1.0);
    }
    for (Object& o : s.objects) {
        const ObjectChannels& v = o.channels;
        o.reflectance = v.reflectance[c];
        o.fresnel.r0 = v.r0[c], o.fresnel.n = v.n[c], o.fresnel.k = v.k[c];
        o.channels = ObjectChannels{glm::dvec3(v.reflectance[c]), glm::dvec3(v.r0[c]), glm::dvec3(v.n[c]), glm::dvec3(v.k[c])};
    }
    s.floor_albedo = scene.floor_albedo_rgb[c];
    s.floor_albedo_rgb = glm::dvec3(s.floor_albedo);
    return s;
}

std::vector<Scene> channel_scenes(const Scene& scene) {
    if (!scene.colour) return {scene};
    return {channel_scene(scene, 0), channel_scene(scene, 1), channel_scene(scene, 2)};
}

std::vector<Image> channel_maps(const Scene& scene, const std::function<Image(const Scene&)>& grey_map) {
    std::vector<Image> maps;
    for (const Scene& s : channel_scenes(scene)) maps.push_back(grey_map(s));
    return maps;
}

}  // namespace srefl
