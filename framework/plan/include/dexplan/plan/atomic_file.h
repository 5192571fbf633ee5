#pragma once
/// @file
/// Writing a file whole or not at all: what plan files, bench records and reports are written with.

#include <string>

namespace dexplan {

/// Writes `text` to `path` through a temporary file in the same folder and a rename, so that the file is either
/// complete or absent. @throws InputError when the folder cannot be written.
void WriteFileAtomically(const std::string& path, const std::string& text);

}  // namespace dexplan
