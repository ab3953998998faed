#include "draw/occlusion_table.hpp"

#include "draw/occlusion_pairs.hpp"

#include <algorithm>
#include <map>

namespace srefl {

bool OcclusionTable::empty() const {
    return std::none_of(tested.begin(), tested.end(), [](bool t) { return t; });
}

namespace {

int kind_of(ObjectType t) {
    switch (t) {
        case ObjectType::circle: return int(OcclusionKind::circle);
        case ObjectType::sphere: return int(OcclusionKind::sphere);
        case ObjectType::polygon: return int(OcclusionKind::polygon);
        case ObjectType::cylinder: return int(OcclusionKind::cylinder);
        case ObjectType::cone: break;  // not drawn by the GPU passes yet (tools/srefl: the reference)
    }
    return 0;
}

}  // namespace

OcclusionTable make_occlusion_table(const Scene& scene, const std::vector<Light>& lights,
                                    const std::array<std::vector<std::size_t>, kOcclusionKinds>& drawn,
                                    OcclusionPairs pairs, double x0, double z0, double x1, double z1) {
    OcclusionTable table;
    for (const auto& d : drawn) table.mirrors += int(d.size());
    if (!scene.occlusion || scene.objects.size() < 2 || table.mirrors == 0 || lights.empty()) return table;
    // Each object's slot among its kind's blockers, given on first use (scene order as the
    // terms are walked in it is not needed: the slot only has to be the same for every term).
    std::map<std::size_t, int> slot;
    table.masks.assign(lights.size() * std::size_t(table.mirrors), {0u, 0u, 0u, 0u});
    for (std::size_t l = 0; l < lights.size(); ++l) {
        int m = 0;
        for (int kind = 0; kind < kOcclusionKinds; ++kind)
            for (std::size_t mirror : drawn[std::size_t(kind)]) {
                auto& mask = table.masks[l * std::size_t(table.mirrors) + std::size_t(m++)];
                for (std::size_t b = 0; b < scene.objects.size(); ++b) {
                    if (b == mirror) continue;  // a mirror does not block its own term
                    const Object& blocker = scene.objects[b];
                    if (pairs == OcclusionPairs::decided &&
                        !blocker_may_meet_term(lights[l], scene.objects[mirror], blocker, x0, z0, x1, z1))
                        continue;
                    const int k = kind_of(blocker.type);
                    auto it = slot.find(b);
                    if (it == slot.end()) {
                        auto& list = table.blockers[std::size_t(k)];
                        if (int(list.size()) == kMaxBlockersPerKind) {
                            table.too_many_blockers = true;  // pack_floor_blocks refuses it
                            continue;
                        }
                        it = slot.emplace(b, int(list.size())).first;
                        list.push_back(blocker);
                    }
                    mask[std::size_t(k)] |= 1u << unsigned(it->second);
                    table.tested[std::size_t(kind)] = true;
                }
            }
    }
    return table;
}

}  // namespace srefl
