// Scene loading of polygons and cylinders (contract "More mirrors"): each invalid outline and
// each invalid cylinder is an error naming its field.
#include "scene_file.hpp"

#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <string>

namespace {

std::string error_of(const std::string& json) {
    try {
        srefl::parse_scene(json);
    } catch (const srefl::SceneError& e) {
        return e.what();
    }
    return "";
}

std::string polygon_scene(const std::string& vertices) {
    return R"({"light": {"position": [0.1, 1, 0]}, "objects": [{"type": "polygon", "vertices": )" + vertices +
           R"(, "reflectance": 0.9}]})";
}

std::string cylinder_scene(const std::string& light, const std::string& fields) {
    return R"({"light": {"position": )" + light + R"(}, "objects": [{"type": "cylinder", )" + fields + "}]}";
}

const char* kCylinder = R"("center": [0, 2, 0], "axis": [0, 0, 2], "radius": 0.5, "height": 2)";

bool names_vertices(const std::string& error) { return error.rfind("objects[0].vertices", 0) == 0; }

TEST(SceneMirrors, SquareLoadsWithCentroidNormalAndBoundingRadius) {
    const srefl::Scene s = srefl::parse_scene(polygon_scene("[[-1, 2, -1], [1, 2, -1], [1, 2, 1], [-1, 2, 1]]"));
    ASSERT_EQ(s.objects.size(), 1u);
    const srefl::Object& o = s.objects[0];
    EXPECT_EQ(o.type, srefl::ObjectType::polygon);
    EXPECT_EQ(o.vertices.size(), 4u);
    EXPECT_DOUBLE_EQ(o.center.y, 2.0);
    EXPECT_NEAR(std::abs(o.normal.y), 1.0, 1e-15);
    EXPECT_NEAR(o.radius, std::sqrt(2.0), 1e-15);
    EXPECT_DOUBLE_EQ(o.reflectance, 0.9);
}

TEST(SceneMirrors, EitherWindingAndTiltedHexagonLoad) {
    EXPECT_EQ(error_of(polygon_scene("[[-1, 2, 1], [1, 2, 1], [1, 2, -1], [-1, 2, -1]]")), "");
    std::string hex = "[";
    for (int k = 0; k < 6; ++k) {
        const double t = 2 * M_PI * k / 6, x = std::cos(t), z = std::sin(t);
        hex += (k ? ", [" : "[") + std::to_string(x) + ", " + std::to_string(2 + 0.3 * x) + ", " + std::to_string(z) + "]";
    }
    EXPECT_EQ(error_of(polygon_scene(hex + "]")), "");
}

TEST(SceneMirrors, PolygonVertexCountOutOfRange) {
    EXPECT_TRUE(names_vertices(error_of(polygon_scene("[[0, 2, 0], [1, 2, 0]]"))));
    std::string many = "[";
    for (int k = 0; k < 17; ++k) {
        const double t = 2 * M_PI * k / 17;
        many += (k ? ", [" : "[") + std::to_string(std::cos(t)) + ", 2, " + std::to_string(std::sin(t)) + "]";
    }
    EXPECT_TRUE(names_vertices(error_of(polygon_scene(many + "]"))));
    EXPECT_TRUE(names_vertices(error_of(polygon_scene("3"))));
}

TEST(SceneMirrors, PolygonOffPlane) {
    // 1e-5 of its size off: rejected; 1e-7: accepted (the contract's 1e-6).
    const std::string e = error_of(polygon_scene("[[-1, 2, -1], [1, 2, -1], [1, 2.00002, 1], [-1, 2, 1]]"));
    EXPECT_TRUE(names_vertices(e)) << e;
    EXPECT_NE(e.find("off the polygon's plane"), std::string::npos) << e;
    EXPECT_EQ(error_of(polygon_scene("[[-1, 2, -1], [1, 2, -1], [1, 2.0000002, 1], [-1, 2, 1]]")), "");
}

TEST(SceneMirrors, PolygonNonConvex) {
    const std::string e = error_of(polygon_scene("[[-1, 2, -1], [1, 2, -1], [0, 2, -0.5], [1, 2, 1], [-1, 2, 1]]"));
    EXPECT_TRUE(names_vertices(e)) << e;
    EXPECT_NE(e.find("not convex"), std::string::npos) << e;
    // A pentagram turns one way at every vertex but winds twice.
    std::string star = "[";
    for (int k = 0; k < 5; ++k) {
        const double t = 2 * M_PI * (2 * k % 5) / 5;
        star += (k ? ", [" : "[") + std::to_string(std::cos(t)) + ", 2, " + std::to_string(std::sin(t)) + "]";
    }
    const std::string e2 = error_of(polygon_scene(star + "]"));
    EXPECT_TRUE(names_vertices(e2)) << e2;
    EXPECT_NE(e2.find("winds"), std::string::npos) << e2;
}

TEST(SceneMirrors, PolygonRepeatedVertex) {
    const std::string e = error_of(polygon_scene("[[-1, 2, -1], [1, 2, -1], [1, 2, -1], [1, 2, 1]]"));
    EXPECT_TRUE(names_vertices(e)) << e;
    EXPECT_NE(e.find("repeated"), std::string::npos) << e;
}

TEST(SceneMirrors, PolygonCollinearVertices) {
    const std::string e = error_of(polygon_scene("[[-1, 2, -1], [0, 2, -1], [1, 2, -1], [1, 2, 1]]"));
    EXPECT_TRUE(names_vertices(e)) << e;
    EXPECT_NE(e.find("collinear"), std::string::npos) << e;
    const std::string all = error_of(polygon_scene("[[0, 2, 0], [1, 2, 0], [2, 2, 0]]"));
    EXPECT_TRUE(names_vertices(all)) << all;
}

TEST(SceneMirrors, PolygonRejectsForeignKeysAndBadVertex) {
    EXPECT_EQ(error_of(R"({"light": {"position": [0, 1, 0]}, "objects": [{"type": "polygon", "radius": 1,
        "vertices": [[0, 2, 0], [1, 2, 0], [0, 2, 1]]}]})"), "objects[0].radius: unknown key");
    EXPECT_EQ(error_of(polygon_scene("[[0, 2, 0], [1, 2], [0, 2, 1]]")), "objects[0].vertices[1]: must be an array of 3 numbers");
}

TEST(SceneMirrors, CylinderLoadsWithUnitAxis) {
    const srefl::Scene s = srefl::parse_scene(cylinder_scene("[0, 1, 0]", kCylinder));
    const srefl::Object& o = s.objects[0];
    EXPECT_EQ(o.type, srefl::ObjectType::cylinder);
    EXPECT_DOUBLE_EQ(o.axis.z, 1.0);
    EXPECT_DOUBLE_EQ(o.height, 2.0);
    EXPECT_DOUBLE_EQ(o.radius, 0.5);
}

TEST(SceneMirrors, CylinderZeroAxisAndBadSizes) {
    EXPECT_EQ(error_of(cylinder_scene("[0, 1, 0]", R"("center": [0, 2, 0], "axis": [0, 0, 0], "radius": 0.5, "height": 2)")),
              "objects[0].axis: must not be zero");
    EXPECT_EQ(error_of(cylinder_scene("[0, 1, 0]", R"("center": [0, 2, 0], "axis": [1, 0, 0], "radius": 0, "height": 2)")),
              "objects[0].radius: must be > 0, is 0");
    EXPECT_EQ(error_of(cylinder_scene("[0, 1, 0]", R"("center": [0, 2, 0], "axis": [1, 0, 0], "radius": 1, "height": -2)")),
              "objects[0].height: must be > 0, is -2");
    EXPECT_EQ(error_of(cylinder_scene("[0, 1, 0]", R"("center": [0, 2, 0], "axis": [1, 0, 0], "radius": 1)")),
              "objects[0].height: missing");
}

TEST(SceneMirrors, LightInsideCylinderIsRejectedLikeASphere) {
    // Inside: closer to the axis than r and within the height; on the surface counts as inside,
    // as for spheres (D <= r).
    EXPECT_NE(error_of(cylinder_scene("[0, 2.2, 0.5]", kCylinder)).find("objects[0]: light.position is inside the cylinder"),
              std::string::npos);
    EXPECT_NE(error_of(cylinder_scene("[0, 2.5, 0]", kCylinder)), "");   // on the side surface
    EXPECT_NE(error_of(cylinder_scene("[0, 2.2, 1.0]", kCylinder)), "");  // on the open end's rim plane
    EXPECT_EQ(error_of(cylinder_scene("[0, 2.2, 1.5]", kCylinder)), "");  // beyond the open end
    EXPECT_EQ(error_of(cylinder_scene("[0, 1.4, 0]", kCylinder)), "");    // below, outside the radius
    const std::string two = R"({"lights": [{"position": [0, 1, 0]}, {"position": [0, 2, 0]}], "objects":
        [{"type": "cylinder", "center": [0, 2, 0], "axis": [0, 0, 1], "radius": 0.5, "height": 2}]})";
    EXPECT_NE(error_of(two).find("lights[1].position is inside the cylinder"), std::string::npos);
}

}  // namespace
