// Errors on bad input carry the file, the element and what was expected, and end the command non-zero.
#pragma once
#include <stdexcept>
#include <string>

namespace hollow {

class InputError : public std::runtime_error {
public:
    InputError(const std::string& file, const std::string& element, const std::string& reason)
        : std::runtime_error(file + ": " + element + ": " + reason) {}
};

}  // namespace hollow
