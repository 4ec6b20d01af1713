// Generates the scenes in scenes/: cornell-box, corridor-1, corridor-2, door-ajar, furnace, white-sky and sky-room, each as glTF + bin +
// a descriptor. The outputs are committed; rerun after editing: `build/tools/make_scenes scenes`.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>

#include <nlohmann/json.hpp>

#include "tools/floor_plan.h"
#include "tools/gltf_writer.h"

namespace hollow::tools {
namespace {

using nlohmann::json;

// extra: keys beside the glTF's (lights at infinity).
void writeDescriptor(const std::string& dir, const std::string& name, const std::string& comment,
                     const json& render, const json& extra = json::object()) {
    json d = {{"comment", comment}, {"gltf", name + ".gltf"}, {"render", render}};
    d.update(extra);
    std::ofstream out(dir + "/" + name + ".json");
    out << d.dump(2) << "\n";
}

// The classic Cornell box (Goral et al. 1984 measurements, as published by the Cornell program of computer
// graphics), in metres, with its ceiling light facing down.
void cornellBox(const std::string& root) {
    GltfWriter w;
    std::uint32_t white = w.addMaterial({"white", {0.725f, 0.71f, 0.68f}, {}});
    std::uint32_t red = w.addMaterial({"red", {0.63f, 0.065f, 0.05f}, {}});
    std::uint32_t green = w.addMaterial({"green", {0.14f, 0.45f, 0.091f}, {}});
    std::uint32_t light = w.addMaterial({"light", {0.78f, 0.78f, 0.78f}, {17.0f, 12.0f, 4.0f}});
    auto quad = [&](glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 d, std::uint32_t m) {
        const float s = 0.001f;  // millimetres to metres
        w.addTriangle(a * s, b * s, c * s, m);
        w.addTriangle(a * s, c * s, d * s, m);
    };
    quad({552.8f, 0, 0}, {0, 0, 0}, {0, 0, 559.2f}, {549.6f, 0, 559.2f}, white);                      // floor
    quad({556, 548.8f, 0}, {556, 548.8f, 559.2f}, {0, 548.8f, 559.2f}, {0, 548.8f, 0}, white);        // ceiling
    quad({549.6f, 0, 559.2f}, {0, 0, 559.2f}, {0, 548.8f, 559.2f}, {556, 548.8f, 559.2f}, white);     // back
    quad({0, 0, 559.2f}, {0, 0, 0}, {0, 548.8f, 0}, {0, 548.8f, 559.2f}, green);                      // right
    quad({552.8f, 0, 0}, {549.6f, 0, 559.2f}, {556, 548.8f, 559.2f}, {556, 548.8f, 0}, red);          // left
    // Just below the ceiling so the two never coincide.
    quad({343, 548.7f, 227}, {343, 548.7f, 332}, {213, 548.7f, 332}, {213, 548.7f, 227}, light);
    const glm::vec3 shortBlock[5][4] = {
        {{130, 165, 65}, {82, 165, 225}, {240, 165, 272}, {290, 165, 114}},
        {{290, 0, 114}, {290, 165, 114}, {240, 165, 272}, {240, 0, 272}},
        {{130, 0, 65}, {130, 165, 65}, {290, 165, 114}, {290, 0, 114}},
        {{82, 0, 225}, {82, 165, 225}, {130, 165, 65}, {130, 0, 65}},
        {{240, 0, 272}, {240, 165, 272}, {82, 165, 225}, {82, 0, 225}}};
    const glm::vec3 tallBlock[5][4] = {
        {{423, 330, 247}, {265, 330, 296}, {314, 330, 456}, {472, 330, 406}},
        {{423, 0, 247}, {423, 330, 247}, {472, 330, 406}, {472, 0, 406}},
        {{472, 0, 406}, {472, 330, 406}, {314, 330, 456}, {314, 0, 456}},
        {{314, 0, 456}, {314, 330, 456}, {265, 330, 296}, {265, 0, 296}},
        {{265, 0, 296}, {265, 330, 296}, {423, 330, 247}, {423, 0, 247}}};
    for (const auto& q : shortBlock) quad(q[0], q[1], q[2], q[3], white);
    for (const auto& q : tallBlock) quad(q[0], q[1], q[2], q[3], white);
    w.setCamera({0.278f, 0.273f, -0.8f}, {0.278f, 0.273f, 0.0f}, {0, 1, 0}, 39.3077f, 1.0f);
    std::string dir = root + "/cornell-box";
    std::filesystem::create_directories(dir);
    w.write(dir, "cornell-box");
    writeDescriptor(dir, "cornell-box", "Classic Cornell box, Lambert walls, 17/12/4 ceiling light",
                    {{"width", 512}, {"height", 512}, {"spp", 64}});
    std::printf("cornell-box: %zu triangles\n", w.triangleCount());
}

FloorPlan solidPlan(int cols, int rows) {
    FloorPlan p;
    p.rows.assign(std::size_t(rows), std::string(std::size_t(cols), '#'));
    return p;
}

// Inclusive cell rectangle.
void fill(FloorPlan& p, int col0, int row0, int col1, int row1, char c) {
    for (int r = row0; r <= row1; ++r) {
        for (int col = col0; col <= col1; ++col) {
            p.rows[std::size_t(r)][std::size_t(col)] = c;
        }
    }
}

// The lit side room, entered through a 1 m door in the corridor's side wall. Its light is a panel on the
// room side of that same wall, beside the door, facing into the room: it lights the far wall and the floor
// that the corridor sees through the door, yet no point of the corridor can see it, because a straight
// line that has passed through the door plane cannot turn back to a surface lying on that plane and facing
// away from it (the wall around the door hides the panel's back). A test checks it with random rays.
void addSideRoom(FloorPlan& p, int col0) {
    fill(p, col0, 1, col0 + 9, 16, '.');        // 5 m x 8 m room
    fill(p, col0 - 1, 14, col0 - 1, 15, 'd');   // 1 m door in the corridor's wall
}

// 2.5 m x 1.5 m, 1 cm in front of the door wall's room face, 1 m clear of the door (z 7..8).
void addSideRoomLight(GltfWriter& w, const FloorPlan& p, int col0, std::uint32_t light) {
    float x = float(col0) * p.cell + 0.01f;
    w.addQuad({x, 0.4f, 3.5f}, {0.0f, 1.5f, 0.0f}, {0.0f, 0.0f, 2.5f}, light);  // faces +x, into the room
}

// A floor plan with grey Lambert walls and one emissive panel placed by addLight, seen from eye.
void writeLitPlan(const std::string& root, const std::string& name, const FloorPlan& plan,
                  const std::function<void(GltfWriter&, std::uint32_t light)>& addLight, glm::vec3 eye,
                  glm::vec3 target, const std::string& comment) {
    GltfWriter w;
    PlanMaterials m;
    m.floor = w.addMaterial({"floor", {0.5f, 0.5f, 0.5f}, {}});
    m.wall = w.addMaterial({"wall", {0.7f, 0.7f, 0.7f}, {}});
    m.ceiling = w.addMaterial({"ceiling", {0.7f, 0.7f, 0.7f}, {}});
    std::uint32_t light = w.addMaterial({"light", {0.0f, 0.0f, 0.0f}, {40.0f, 38.0f, 34.0f}});
    addFloorPlan(w, plan, m);
    addLight(w, light);
    w.setCamera(eye, target, {0, 1, 0}, 60.0f, 1.0f);
    std::string dir = root + "/" + name;
    std::filesystem::create_directories(dir);
    w.write(dir, name);
    writeDescriptor(dir, name, comment, {{"width", 512}, {"height", 512}, {"spp", 64}});
    std::printf("%s: %zu triangles\n", name.c_str(), w.triangleCount());
}

void writeCorridor(const std::string& root, const std::string& name, const FloorPlan& plan, int roomColumn,
                   glm::vec3 eye, glm::vec3 target, const std::string& comment) {
    writeLitPlan(
        root, name, plan, [&](GltfWriter& w, std::uint32_t light) { addSideRoomLight(w, plan, roomColumn, light); },
        eye, target, comment);
}

void corridor1(const std::string& root) {
    FloorPlan p = solidPlan(17, 46);
    fill(p, 1, 13, 4, 44, '.');  // 2 m x 16 m corridor
    addSideRoom(p, 6);
    writeCorridor(root, "corridor-1", p, 6, {1.5f, 1.5f, 22.0f}, {1.5f, 1.2f, 6.5f},
                  "Closed corridor lit only through a door from a side room whose light it cannot see");
}

void corridor2(const std::string& root) {
    FloorPlan p = solidPlan(29, 52);
    fill(p, 1, 26, 4, 50, '.');    // first leg, 12.5 m, camera end
    fill(p, 1, 26, 16, 29, '.');   // first turn, 8 m
    fill(p, 13, 13, 16, 29, '.');  // second turn, 8.5 m to the door
    addSideRoom(p, 18);
    writeCorridor(root, "corridor-2", p, 18, {1.2f, 1.5f, 14.0f}, {8.0f, 1.2f, 14.0f},
                  "Longer corridor with two turns, lit the same way as corridor-1");
}

// After Veach's ajar door, the standard guiding test: two 4 m x 4 m rooms whose shared wall has a doorway
// closed but for a slit a hand's width (10 cm) over the door's 2 m height. The light is a panel on the lit
// room's face of that wall, beside the slit, facing into the lit room: as in the corridors, no point of the
// camera's room sees it, so every path to it passes the slit after bouncing in the lit room.
void doorAjar(const std::string& root) {
    FloorPlan p = solidPlan(84, 42);
    p.cell = 0.1f;
    fill(p, 1, 1, 40, 40, '.');    // the camera's room, x 0.1..4.1
    fill(p, 43, 1, 82, 40, '.');   // the lit room, x 4.3..8.3
    fill(p, 41, 20, 42, 20, 'd');  // the slit through the 20 cm wall: z 2.0..2.1
    auto panel = [](GltfWriter& w, std::uint32_t light) {
        // 1.5 m x 1.4 m, 1 cm in front of the wall's lit face, 0.5 m clear of the slit; faces +x.
        w.addQuad({4.31f, 0.4f, 2.6f}, {0.0f, 1.5f, 0.0f}, {0.0f, 0.0f, 1.4f}, light);
    };
    writeLitPlan(root, "door-ajar", p, panel, {0.6f, 1.5f, 3.6f}, {4.1f, 1.0f, 2.05f},
                 "Two rooms joined by a doorway closed but for a 10 cm slit; the light, in the far room, is seen "
                 "by no point of the camera's room (after Veach's ajar door)");
}

// Every surface emits Le = 1 and reflects with Lambert albedo 0.5: the radiance is Le / (1 - a) = 2.
void furnace(const std::string& root) {
    GltfWriter w;
    std::uint32_t m = w.addMaterial({"furnace", {0.5f, 0.5f, 0.5f}, {1.0f, 1.0f, 1.0f}});
    FloorPlan p = solidPlan(7, 5);
    fill(p, 1, 1, 5, 3, '.');
    addFloorPlan(w, p, {m, m, m});
    w.setCamera({0.8f, 1.2f, 1.25f}, {3.0f, 1.0f, 1.25f}, {0, 1, 0}, 70.0f, 1.0f);
    std::string dir = root + "/furnace";
    std::filesystem::create_directories(dir);
    w.write(dir, "furnace");
    writeDescriptor(dir, "furnace", "Closed box, every wall Le = 1 and albedo 0.5: expected radiance 2 everywhere",
                    {{"width", 64}, {"height", 64}, {"spp", 64}, {"max_depth", 64}});
    std::printf("furnace: %zu triangles\n", w.triangleCount());
}

// A 20 m Lambert square of albedo 0.5 under a uniform white sky: the plane's radiance is 0.5 exactly
// (it never occludes its own upper hemisphere), the sky's 1. The upper quarter of the image sees the sky,
// the lower quarter the plane.
void whiteSky(const std::string& root) {
    GltfWriter w;
    std::uint32_t m = w.addMaterial({"plane", {0.5f, 0.5f, 0.5f}, {}});
    w.addQuad({-10.0f, 0.0f, 10.0f}, {20.0f, 0.0f, 0.0f}, {0.0f, 0.0f, -20.0f}, m);
    w.setCamera({0.0f, 1.0f, 4.0f}, {0.0f, 0.6f, 0.0f}, {0, 1, 0}, 45.0f, 1.0f);
    std::string dir = root + "/white-sky";
    std::filesystem::create_directories(dir);
    w.write(dir, "white-sky");
    writeDescriptor(dir, "white-sky", "Lambert plane of albedo 0.5 under a uniform sky of radiance 1: 0.5 on the plane",
                    {{"width", 64}, {"height", 64}, {"spp", 64}}, {{"environment", {{"radiance", {1.0, 1.0, 1.0}}}}});
    std::printf("white-sky: %zu triangles\n", w.triangleCount());
}

// A closed 6 m x 3 m x 5 m room whose only opening is a 2 m x 1.2 m window in its +x wall, lit by a sun
// 35 degrees high shining in through it and Preetham's sky (both at 1/10 of daylight, so the image is
// near 1). The camera stands in the far corner: most of what it sees is lit by light that bounced.
void skyRoom(const std::string& root) {
    GltfWriter w;
    std::uint32_t wall = w.addMaterial({"wall", {0.7f, 0.7f, 0.7f}, {}});
    std::uint32_t floor = w.addMaterial({"floor", {0.45f, 0.35f, 0.25f}, {}});
    const float W = 6.0f, H = 3.0f, D = 5.0f;
    const float z0 = 1.5f, z1 = 3.5f, y0 = 1.0f, y1 = 2.2f;  // the window
    w.addQuad({0, 0, 0}, {0, 0, D}, {W, 0, 0}, floor);          // faces +y
    w.addQuad({0, H, 0}, {W, 0, 0}, {0, 0, D}, wall);           // ceiling, faces -y
    w.addQuad({0, 0, 0}, {0, H, 0}, {0, 0, D}, wall);           // x = 0, faces +x
    w.addQuad({0, 0, 0}, {W, 0, 0}, {0, H, 0}, wall);           // z = 0, faces +z
    w.addQuad({0, 0, D}, {0, H, 0}, {W, 0, 0}, wall);           // z = D, faces -z
    // x = W, facing -x, around the window.
    w.addQuad({W, 0, 0}, {0, 0, D}, {0, y0, 0}, wall);
    w.addQuad({W, y1, 0}, {0, 0, D}, {0, H - y1, 0}, wall);
    w.addQuad({W, y0, 0}, {0, 0, z0}, {0, y1 - y0, 0}, wall);
    w.addQuad({W, y0, z1}, {0, 0, D - z1}, {0, y1 - y0, 0}, wall);
    w.setCamera({0.7f, 1.5f, 4.3f}, {5.0f, 0.9f, 1.8f}, {0, 1, 0}, 60.0f, 1.0f);
    std::string dir = root + "/sky-room";
    std::filesystem::create_directories(dir);
    w.write(dir, "sky-room");
    const float elevation = glm::radians(35.0f), azimuth = glm::radians(20.0f);
    glm::vec3 travels(-std::cos(elevation) * std::cos(azimuth), -std::sin(elevation),
                      -std::cos(elevation) * std::sin(azimuth));
    json lights = {{"sun", {{"direction", {travels.x, travels.y, travels.z}}, {"irradiance", {9.0, 8.5, 7.5}},
                            {"angular_diameter_degrees", 0.53}}},
                   {"sky", {{"model", "preetham"}, {"turbidity", 3}, {"strength", 0.1}}}};
    writeDescriptor(dir, "sky-room", "Closed room lit through one window by a sun and Preetham's sky (1/10 daylight)",
                    {{"width", 512}, {"height", 512}, {"spp", 64}}, lights);
    std::printf("sky-room: %zu triangles\n", w.triangleCount());
}

}  // namespace
}  // namespace hollow::tools

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: make_scenes OUTPUT_DIR (normally the repository's scenes/)\n");
        return 1;
    }
    try {
        hollow::tools::cornellBox(argv[1]);
        hollow::tools::corridor1(argv[1]);
        hollow::tools::corridor2(argv[1]);
        hollow::tools::doorAjar(argv[1]);
        hollow::tools::furnace(argv[1]);
        hollow::tools::whiteSky(argv[1]);
        hollow::tools::skyRoom(argv[1]);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "error: %s\n", e.what());
        return 1;
    }
    return 0;
}
