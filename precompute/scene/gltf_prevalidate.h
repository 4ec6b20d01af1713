// Checks a glTF file's buffer views against its buffers before tinygltf reads it: tinygltf (Debian's
// 2.5) hands an image's buffer view to stb_image without a bounds check, so a view past the end of its
// buffer reads out of bounds (found by fuzzing). Malformed JSON is left for tinygltf to report.
#pragma once
#include <string>

namespace hollow {

// Throws InputError naming the file and the buffer view or image.
void checkBufferViewsBeforeParsing(const std::string& path);

}  // namespace hollow
