// `hollow compare`: the error of renders against a reference EXR, in the bench's metrics (8-bit MSE and
// relative MSE at the reference's exposure, bench/image_metrics.h), so that renders made by hand (other
// seeds, other spp) are measured as the bench measures its own. With the reference's two halves, also
// the error against the truth (the reference's own noise taken off).
#include <cstdio>
#include <memory>

#include "app/bench/image_metrics.h"
#include "app/commands/commands.h"
#include "scene/error.h"
#include "scene/exr_image.h"

namespace hollow {
namespace {

struct CompareArgs {
    std::vector<std::string> images;
    std::string reference;
    std::vector<std::string> halves;
};

// The EXR at path, refused naming both files unless it has the reference's size (the metrics would
// refuse it too, but without the names).
Image readSized(const std::string& path, const Image& reference, const std::string& referencePath) {
    Image image = readExr(path);
    if (image.width != reference.width || image.height != reference.height) {
        throw InputError(path, "size",
                         std::to_string(image.width) + "x" + std::to_string(image.height) + ", but " + referencePath +
                             " is " + std::to_string(reference.width) + "x" + std::to_string(reference.height));
    }
    return image;
}

int runCompare(const CompareArgs& a) {
    const Image reference = readExr(a.reference);
    const Tonemap tonemap = tonemapFor(reference);
    NoiseFloor floor;
    if (!a.halves.empty()) {
        floor = noiseFloorFromHalves(readSized(a.halves[0], reference, a.reference),
                                     readSized(a.halves[1], reference, a.reference), tonemap);
    }
    std::printf("reference %s: %ux%u, exposure %.4g", a.reference.c_str(), reference.width, reference.height,
                tonemap.exposure);
    if (!a.halves.empty()) std::printf(", noise floor 8-bit MSE %.4g, rel. MSE %.4g", floor.mse8Bit, floor.relativeMse);
    std::printf("\n");
    for (const std::string& path : a.images) {
        const Image image = readSized(path, reference, a.reference);
        const double mse = mse8Bit(image, reference, tonemap), relative = relativeMse(image, reference, tonemap);
        std::printf("%s: 8-bit MSE %.6g, rel. MSE %.6g", path.c_str(), mse, relative);
        if (!a.halves.empty()) {
            std::printf(" (against the truth: %.6g, %.6g)", errorAgainstTruth(mse, floor.mse8Bit),
                        errorAgainstTruth(relative, floor.relativeMse));
        }
        std::printf("\n");
    }
    return 0;
}

}  // namespace

Action addCompareCommand(CLI::App& app) {
    auto args = std::make_shared<CompareArgs>();
    CLI::App* cmd = app.add_subcommand(
        "compare", "Error of EXR renders against a reference, in the bench's metrics (8-bit MSE, relative MSE)");
    cmd->add_option("images", args->images, "EXR renders to measure, each against the reference")
        ->required()
        ->check(CLI::ExistingFile);
    cmd->add_option("--reference", args->reference,
                    "Reference EXR; its mean luminance sets the exposure of both metrics, as in the bench")
        ->required()
        ->check(CLI::ExistingFile);
    cmd->add_option("--halves", args->halves,
                    "The reference's two independent halves (bench's REF.half-a.exr and REF.half-b.exr): also "
                    "print each error against the truth, the reference's own noise taken off")
        ->expected(2)
        ->check(CLI::ExistingFile);
    return [args]() { return runCompare(*args); };
}

}  // namespace hollow
