// Writes a file so that readers see either the old content or the new, never a
// mix: the bytes go to a temporary file in the same directory, which is fsynced
// and then renamed over the target, and the directory is fsynced so the rename
// survives a power cut. Learnt colour maps must not be lost to a crash mid-save.
#pragma once

#include <cstdint>
#include <span>
#include <string>

#include "base/expected.hpp"

namespace autochroma::base {

Status writeFileAtomically(const std::string& path, std::span<const uint8_t> bytes);

// Reads a whole file. The error names the path and the OS reason.
Expected<std::string> readFile(const std::string& path);

}  // namespace autochroma::base
