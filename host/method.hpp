// How a floor map is evaluated (contract: --method).
#pragma once
#include <optional>
#include <string>

namespace srefl {

enum class Method {
    paper,  // the paper's closed forms: forward circle test, the sphere's tangency-disc model
    exact,  // the physically exact model: inverse disc test, Alhazen + Coddington for spheres
    splat,  // brute force: N rays from the light, reflected and accumulated ("project all points")
};

inline const char* to_string(Method m) {
    return m == Method::paper ? "paper" : m == Method::exact ? "exact" : "splat";
}

inline std::optional<Method> parse_method(const std::string& s) {
    if (s == "paper") return Method::paper;
    if (s == "exact") return Method::exact;
    if (s == "splat") return Method::splat;
    return std::nullopt;
}

}  // namespace srefl
