// The names of the stability catalog's cases (tests/stability/catalog.json), for parameterizing
// the tests over it; empty if the catalog does not load (test_stability.cpp's CatalogLoads fails).
#pragma once
#include "stability/catalog.hpp"

#include <string>
#include <vector>

namespace srefl::test {

inline const std::string kStabilityCatalog = std::string(SREFL_TEST_SCENES) + "/../stability";

inline std::vector<std::string> stability_case_names() {
    std::vector<std::string> names;
    try {
        for (const auto& c : srefl::stability::load_catalog(kStabilityCatalog)) names.push_back(c.name);
    } catch (const std::exception&) {
    }
    return names;
}

}  // namespace srefl::test
