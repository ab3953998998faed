// What the interactive viewer (`srefl view`) shows and how its keys change it, without a window:
// the paper's keys (section IV: K, L; Y, X, C, A, S, D; V, B, N, M) plus the project's.
//
//   K / L   every object becomes a circle (horizontal disc, unless it was a disc) / a sphere
//   O       cycles every object's kind: circle -> sphere -> polygon (a horizontal square inscribed
//           in its radius) -> cylinder (along x, half its radius, its diameter long) -> circle
//   Y / X   camera position x + / - 0.25   (the first key of each pair increases, the paper's
//   C / A   camera position y + / - 0.25    "increasing or decreasing" order; the camera keeps
//   S / D   camera position z + / - 0.25    looking at its target)
//   V / B   light x + / - 0.1              (the first light)
//   N / M   light y + / - 0.1
//   G / H   light radius + / - 0.02        (the first light; a sphere of that radius, 0 a point)
//   1 2 3   method paper / exact / splat (splat draws the exact floor: host/gl/view_pass.hpp)
//   R       the floor's reflected term alone, on and off
//   E       the patch edges unfiltered (one evaluation a pixel: the staircase), on and off
// A radius below 0, or one whose light sphere would meet an object or the floor, is refused.
// A move that would put the light at or above an object's lowest point (a disc's rim, a sphere's
// bottom), or at or under the floor, is refused with a message, as is a switch of the object
// that would do the same. Positions are the scene's plus a whole number of steps, so repeated
// moves do not accumulate rounding.
#pragma once
#include "view/view_settings.hpp"
#include "scene.hpp"

#include <optional>
#include <string>

namespace srefl {

class ViewerState {
public:
    explicit ViewerState(const Scene& scene, Method method = Method::exact);

    static bool is_key(char key);  // one of the keys above (case-insensitive)
    // Applies a key; returns the refusal's message when the key was refused (nothing changes).
    std::optional<std::string> apply(char key);

    const Scene& scene() const { return scene_; }
    const ViewSettings& settings() const { return settings_; }
    // "light (x, y, z)  h H  patch (xs, zs) r R1  KIND  METHOD": h = d - yl for the first object
    // (d its center's height) and its patch by the paper's closed form (circle: eq. 2-3 as in
    // docs/physics.md; sphere: the tangency-disc model's patch center and mean radius).
    std::string status() const;

private:
    void rebuild();
    static constexpr double kLightStep = 0.1, kCameraStep = 0.25, kRadiusStep = 0.02;
    Scene initial_, scene_;
    ViewSettings settings_;
    std::optional<ObjectType> kind_;  // set by K / L / O
    int light_steps_[2] = {0, 0};     // x, y
    int radius_steps_ = 0;
    int camera_steps_[3] = {0, 0, 0};
};

}  // namespace srefl
