#pragma once
// Error types shared by every layer. An InputError is the user's fault (a bad file, argument or
// parameter): front ends print its message and exit with status 2. Anything else is a bug.
#include <stdexcept>
#include <string>

namespace tactus {

class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace tactus
