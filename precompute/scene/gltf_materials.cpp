#include "scene/gltf_materials.h"

#include <map>
#include <tiny_gltf.h>

#include "shared/bsdf.h"
#include "scene/error.h"

namespace hollow {
namespace {

class TextureTable {
public:
    TextureTable(const tinygltf::Model& model, const std::string& file, Scene& scene)
        : model_(model), file_(file), scene_(scene) {}

    // Index of the scene texture for glTF texture `index`, decoded as sRGB or linear.
    std::uint32_t get(int index, bool srgb, const std::string& element) {
        if (index < 0) {
            return kNoTexture;
        }
        if (static_cast<std::size_t>(index) >= model_.textures.size()) {
            throw InputError(file_, element, "texture index " + std::to_string(index) + " out of range");
        }
        int source = model_.textures[static_cast<std::size_t>(index)].source;
        if (source < 0 || static_cast<std::size_t>(source) >= model_.images.size()) {
            throw InputError(file_, "textures[" + std::to_string(index) + "]",
                             "image source " + std::to_string(source) + " out of range");
        }
        auto key = std::make_pair(source, srgb);
        auto found = cache_.find(key);
        if (found != cache_.end()) {
            return found->second;
        }
        std::uint32_t id = static_cast<std::uint32_t>(scene_.textures.size());
        scene_.textures.push_back(convertImage(source, srgb));
        cache_[key] = id;
        return id;
    }

private:
    Texture convertImage(int source, bool srgb) {
        const tinygltf::Image& image = model_.images[static_cast<std::size_t>(source)];
        const std::string element = "images[" + std::to_string(source) + "]";
        if (image.width <= 0 || image.height <= 0 || image.image.empty()) {
            throw InputError(file_, element, "image has no decoded pixels (missing or unreadable file '" +
                                                 image.uri + "')");
        }
        if (image.bits != 8 && image.bits != 16) {
            throw InputError(file_, element, "unsupported bit depth " + std::to_string(image.bits));
        }
        std::size_t bytesPerChannel = std::size_t(image.bits) / 8;
        std::size_t channels = static_cast<std::size_t>(image.component);
        std::size_t pixels = std::size_t(image.width) * std::size_t(image.height);
        if (channels < 1 || channels > 4 || image.image.size() < pixels * channels * bytesPerChannel) {
            throw InputError(file_, element, "pixel data is smaller than width * height * components");
        }
        Texture tex;
        tex.name = image.name.empty() ? image.uri : image.name;
        tex.width = static_cast<std::uint32_t>(image.width);
        tex.height = static_cast<std::uint32_t>(image.height);
        tex.srgb = srgb;
        tex.rgba8.resize(pixels);
        for (std::size_t i = 0; i < pixels; ++i) {
            std::uint32_t rgba[4] = {0, 0, 0, 255};
            for (std::size_t c = 0; c < channels; ++c) {
                // The high byte of a 16-bit channel (little-endian) is its 8-bit value.
                rgba[c] = image.image[(i * channels + c) * bytesPerChannel + (bytesPerChannel - 1)];
            }
            if (channels <= 2) {  // grey (+ alpha)
                rgba[3] = channels == 2 ? rgba[1] : 255u;
                rgba[1] = rgba[2] = rgba[0];
            }
            tex.rgba8[i] = rgba[0] | (rgba[1] << 8) | (rgba[2] << 16) | (rgba[3] << 24);
        }
        return tex;
    }

    const tinygltf::Model& model_;
    const std::string& file_;
    Scene& scene_;
    std::map<std::pair<int, bool>, std::uint32_t> cache_;
};

double numberOr(const tinygltf::Value& obj, const char* key, double fallback) {
    if (!obj.IsObject() || !obj.Has(key)) {
        return fallback;
    }
    const tinygltf::Value& v = obj.Get(key);
    return v.IsNumber() ? v.GetNumberAsDouble() : fallback;
}

glm::vec3 vec3Or(const tinygltf::Value& obj, const char* key, glm::vec3 fallback) {
    if (!obj.IsObject() || !obj.Has(key)) {
        return fallback;
    }
    const tinygltf::Value& v = obj.Get(key);
    if (!v.IsArray() || v.ArrayLen() != 3) {
        return fallback;
    }
    glm::vec3 out;
    for (int i = 0; i < 3; ++i) {
        out[i] = v.Get(i).IsNumber() ? float(v.Get(i).GetNumberAsDouble()) : fallback[i];
    }
    return out;
}

const tinygltf::Value* extension(const tinygltf::Material& m, const char* name) {
    auto it = m.extensions.find(name);
    return it == m.extensions.end() ? nullptr : &it->second;
}

void checkFactor(float v, float lo, float hi, const std::string& file, const std::string& element,
                 const char* what) {
    if (!std::isfinite(v) || v < lo || v > hi) {
        throw InputError(file, element, std::string(what) + " = " + std::to_string(v) + " is outside [" +
                                            std::to_string(lo) + ", " + std::to_string(hi) + "]");
    }
}

Material convertMaterial(const tinygltf::Material& gm, const std::string& file, const std::string& element,
                         TextureTable& textures) {
    Material m;
    m.name = gm.name;
    const tinygltf::PbrMetallicRoughness& pbr = gm.pbrMetallicRoughness;
    if (pbr.baseColorFactor.size() == 4) {
        m.baseColor = glm::vec3(pbr.baseColorFactor[0], pbr.baseColorFactor[1], pbr.baseColorFactor[2]);
    }
    for (int c = 0; c < 3; ++c) {
        checkFactor(m.baseColor[c], 0.0f, 1.0f, file, element, "baseColorFactor");
    }
    m.metallic = float(pbr.metallicFactor);
    m.roughness = float(pbr.roughnessFactor);
    checkFactor(m.metallic, 0.0f, 1.0f, file, element, "metallicFactor");
    checkFactor(m.roughness, 0.0f, 1.0f, file, element, "roughnessFactor");
    m.baseColorTexture = textures.get(pbr.baseColorTexture.index, true, element + ".baseColorTexture");
    m.metallicRoughnessTexture =
        textures.get(pbr.metallicRoughnessTexture.index, false, element + ".metallicRoughnessTexture");
    if (gm.emissiveFactor.size() == 3) {
        m.emission = glm::vec3(gm.emissiveFactor[0], gm.emissiveFactor[1], gm.emissiveFactor[2]);
    }
    for (int c = 0; c < 3; ++c) {
        // Above 1 is invalid core glTF but common (e.g. the NVIDIA Cornell box); accepted as written.
        checkFactor(m.emission[c], 0.0f, 3.4e38f, file, element, "emissiveFactor");
    }
    m.emissiveTexture = textures.get(gm.emissiveTexture.index, true, element + ".emissiveTexture");
    if (const tinygltf::Value* ext = extension(gm, "KHR_materials_emissive_strength")) {
        float strength = float(numberOr(*ext, "emissiveStrength", 1.0));
        checkFactor(strength, 0.0f, 3.4e38f, file, element, "emissiveStrength");
        m.emission *= strength;
    }
    if (const tinygltf::Value* ext = extension(gm, "KHR_materials_specular")) {
        m.specularWeight = float(numberOr(*ext, "specularFactor", 1.0));
        m.specularColor = vec3Or(*ext, "specularColorFactor", glm::vec3(1.0f));
        checkFactor(m.specularWeight, 0.0f, 1.0f, file, element, "specularFactor");
    }
    if (const tinygltf::Value* ext = extension(gm, "KHR_materials_ior")) {
        m.ior = float(numberOr(*ext, "ior", 1.5));
        checkFactor(m.ior, 1.0f, 10.0f, file, element, "ior");
    }
    m.doubleSided = gm.doubleSided;
    return m;
}

}  // namespace

std::uint32_t convertMaterials(const tinygltf::Model& model, const std::string& file, Scene& scene) {
    TextureTable textures(model, file, scene);
    for (std::size_t i = 0; i < model.materials.size(); ++i) {
        const std::string element = "materials[" + std::to_string(i) + "]";
        Material m = convertMaterial(model.materials[i], file, element, textures);
        if (m.roughness * m.roughness < HOLLOW_MIN_ALPHA && m.metallicRoughnessTexture == kNoTexture) {
            scene.warnings.push_back(file + ": " + element + ": roughness " + std::to_string(m.roughness) +
                                     " is rendered as GGX alpha " + std::to_string(HOLLOW_MIN_ALPHA) +
                                     " (near-mirror; perfect mirrors are not supported)");
        }
        scene.materials.push_back(m);
    }
    Material fallback;  // glTF default: white, metallic 1, roughness 1
    fallback.name = "glTF default material";
    scene.materials.push_back(fallback);
    return static_cast<std::uint32_t>(scene.materials.size() - 1);
}

}  // namespace hollow
