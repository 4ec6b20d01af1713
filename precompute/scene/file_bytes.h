// A whole file's bytes in one read (sized from the file, no stream copies): skeleton caches of tens of
// MB, films and glTF files.
#pragma once
#include <optional>
#include <string>

namespace hollow {

// nullopt when the file cannot be opened or read to its end.
std::optional<std::string> readFileBytes(const std::string& path);

}  // namespace hollow
