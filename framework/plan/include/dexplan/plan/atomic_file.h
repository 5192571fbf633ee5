#pragma once
/// @file
/// Writing files whole or not at all, one file or a set of them: what plan files, bench records and reports are
/// written with; and output folders, checked and created with messages that say what is wrong with them.

#include <string>
#include <vector>

namespace dexplan {

/// Writes `text` to `path` through a temporary file in the same folder and a rename, so that the file is either
/// complete or absent. @throws InputError naming the file, the reason and what to do when it cannot be written.
void WriteFileAtomically(const std::string& path, const std::string& text);

/// One file of a set that is written together: its name in the set's folder, and its content.
struct OutputFile {
  std::string name;
  std::string text;
};

/// Writes `files` into `folder` (created if needed) as one set: all of them into a temporary folder inside
/// `folder` first, then each renamed into place. When any of them cannot be written or moved, none is: the files
/// moved so far are put back as they were, and the temporary folder is removed. Once the set is in place, the
/// files named in `stale` (left by an earlier run, not part of this set) are removed.
/// @throws InputError naming the file or folder, the reason and what to do.
void WriteFilesAtomically(const std::string& folder, const std::vector<OutputFile>& files,
                          const std::vector<std::string>& stale = {});

/// Why `folder` cannot be made an output folder, without creating anything: an empty path, a name longer than the
/// system allows, a part of it (or itself) that is a file, or a nearest existing folder that cannot be written
/// into. Empty when nothing is known to be wrong with it.
std::string OutputFolderProblem(const std::string& folder);

/// Throws InputError("<OutputFolderProblem>; <what_to_do>") when the folder cannot be an output folder.
void CheckOutputFolder(const std::string& folder, const std::string& what_to_do);

/// Creates `folder` and its parents, where they are not there yet.
/// @throws InputError naming the folder, why it cannot be created, and `what_to_do`.
void CreateOutputFolder(const std::string& folder, const std::string& what_to_do);

}  // namespace dexplan
