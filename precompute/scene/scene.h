// The renderer-independent scene: a triangle soup in world space with glTF materials, textures, punctual
// lights and a camera. Loaders fill it; the BVH, the light list and both backends read it.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace hollow {

struct Texture {
    std::string name;
    std::uint32_t width = 0;
    std::uint32_t height = 0;
    bool srgb = true;
    std::vector<std::uint32_t> rgba8;  // R in the low byte
};

inline constexpr std::uint32_t kNoTexture = 0xffffffffu;

struct Material {
    std::string name;
    glm::vec3 baseColor{1.0f};
    std::uint32_t baseColorTexture = kNoTexture;
    float metallic = 1.0f;   // glTF defaults: a rough white metal
    float roughness = 1.0f;
    std::uint32_t metallicRoughnessTexture = kNoTexture;
    glm::vec3 emission{0.0f};  // emissiveFactor * emissiveStrength
    std::uint32_t emissiveTexture = kNoTexture;
    float specularWeight = 1.0f;     // KHR_materials_specular specularFactor
    glm::vec3 specularColor{1.0f};   // KHR_materials_specular specularColorFactor
    float ior = 1.5f;                // KHR_materials_ior
    bool doubleSided = false;
};

enum class PunctualType { Point, Spot, Directional };

struct PunctualLight {
    std::string name;
    PunctualType type = PunctualType::Point;
    glm::vec3 position{0.0f};
    glm::vec3 direction{0.0f, 0.0f, -1.0f};  // direction the light travels
    glm::vec3 intensity{1.0f};               // colour * intensity
    float innerConeAngle = 0.0f;
    float outerConeAngle = 0.7853982f;
};

// Radiance arriving from infinitely far: an equirectangular image (layout in shaders/shared/environment.h).
struct EnvironmentMap {
    std::string source;  // the file or the descriptor element it came from, for messages
    std::uint32_t width = 0;
    std::uint32_t height = 0;
    std::vector<glm::vec3> radiance;  // width x height, row 0 at +y; strength applied
    float rotation = 0.0f;            // radians about +y
};

// A disk of uniform radiance at infinity, seen under a cone of the given angular radius.
struct SunLight {
    glm::vec3 direction{0.0f, -1.0f, 0.0f};  // the light travels
    float angularRadius = 0.00463f;          // radians (0.53 degrees across)
    glm::vec3 irradiance{1.0f};              // on a surface facing it
};

struct Camera {
    glm::vec3 position{0.0f};
    glm::vec3 forward{0.0f, 0.0f, -1.0f};
    glm::vec3 up{0.0f, 1.0f, 0.0f};
    float yfov = 0.8f;                 // radians
    std::optional<float> aspectRatio;  // from the glTF camera; the film's aspect is used otherwise
};

struct RenderSettings {
    std::optional<std::uint32_t> width, height, spp, maxDepth, seed;
    std::optional<bool> nee;
    std::optional<float> skeletonProbability;  // c_skel
    std::optional<float> skeletonExponent;     // s
};

struct Scene {
    std::string sourceFile;
    // Three entries per triangle.
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals;
    std::vector<glm::vec2> uvs;
    std::vector<std::uint32_t> triangleMaterials;  // one per triangle
    std::vector<Material> materials;
    std::vector<Texture> textures;
    std::vector<PunctualLight> punctualLights;
    std::optional<EnvironmentMap> environment;
    std::optional<SunLight> sun;
    bool backgroundVisible = true;  // camera rays see the environment and the sun
    std::optional<Camera> camera;
    RenderSettings settings;
    std::vector<std::string> warnings;
    std::size_t degenerateTriangles = 0;  // zero-area triangles dropped by the loader (never hit)

    std::size_t triangleCount() const { return triangleMaterials.size(); }
};

// Bounds of all triangles; empty scenes give an inverted box.
struct Bounds {
    glm::vec3 min{3.4e38f};
    glm::vec3 max{-3.4e38f};
    void extend(glm::vec3 p) {
        min = glm::min(min, p);
        max = glm::max(max, p);
    }
    void extend(const Bounds& b) {
        min = glm::min(min, b.min);
        max = glm::max(max, b.max);
    }
    glm::vec3 extent() const { return max - min; }
    glm::vec3 center() const { return 0.5f * (min + max); }
    bool empty() const { return min.x > max.x; }
};

Bounds sceneBounds(const Scene& scene);

// A camera that frames the whole scene, for files that define none.
Camera defaultCamera(const Scene& scene);

}  // namespace hollow
