// Every write into a state directory goes through here: atomically
// (base/atomic_file.hpp: a temporary file, fsync, rename, directory fsync).
//
// For the kill test only, the environment variable AUTOCHROMA_TEST_STATE_CRASH
// makes this process die by SIGKILL inside its K-th write, counted from 1:
//   torn:K   after part of the bytes went to the temporary file, before the
//            rename: what a kill or power cut mid-write leaves on disk
//   after:K  once the K-th file is renamed into place, before the next one:
//            between the files of one save (a model written, its journal
//            entry not yet)
// Anything else in the variable is ignored. Nothing sets it but tests.
#pragma once

#include <cstdint>
#include <span>
#include <string>

#include "base/expected.hpp"

namespace autochroma::state {

inline constexpr const char* kCrashVariable = "AUTOCHROMA_TEST_STATE_CRASH";

base::Status writeStateFile(const std::string& path, std::span<const uint8_t> bytes);

}  // namespace autochroma::state
