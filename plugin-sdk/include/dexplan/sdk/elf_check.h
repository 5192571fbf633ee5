#pragma once
/// @file
/// Whether a file can be a plugin library of this machine, judged from its ELF headers alone, before anything maps
/// or runs it. dlopen() trusts a file's headers: a library cut short (an interrupted copy, a full disk) is mapped
/// past its end and the process dies with SIGBUS when the loader touches the missing pages. PluginLibrary::Load
/// checks every file with CheckLibraryFile first, and the plugin host checks the libraries it finds in its
/// folders, so a damaged, foreign or unrelated file is reported by name instead.

#include <cstdint>
#include <string>

#include "dexplan/sdk/export.h"
#include "dexplan/sdk/version.h"

DEXPLAN_SDK_NAMESPACE_BEGIN

/// What CheckLibraryFile found.
enum class LibraryFileStatus : std::uint8_t {
  kPluginLibrary,      ///< a complete shared library of this machine that defines the dexplan entry point
  kUnreadable,         ///< it cannot be opened or read (permissions, a directory, an I/O error)
  kNotElf,             ///< it does not start with the ELF magic number: text, an archive, random bytes
  kOtherMachine,       ///< an ELF file of another class (32/64-bit), byte order or processor than this process
  kNotSharedLibrary,   ///< an ELF file that is not a shared library: an executable, an object file, a core dump
  kDamaged,            ///< its headers are inconsistent, or it is shorter than its headers say (truncated)
  kNoEntryPoint,       ///< a complete shared library whose dynamic symbols lack the dexplan entry point
};

/// The verdict on one file, with the reason in words.
struct DEXPLAN_SDK_API LibraryFileCheck {
  LibraryFileStatus status = LibraryFileStatus::kPluginLibrary;
  /// Why the file cannot be a plugin library, as the end of a sentence about it ("it is not an ELF file: it holds
  /// text, \"hello\""); empty when status is kPluginLibrary.
  std::string problem;
  bool ok() const { return status == LibraryFileStatus::kPluginLibrary; }
};

/// Reads the ELF header, the program and section headers and the dynamic symbol table of `path` (never mapping or
/// running it) and checks: the ELF magic; the class, byte order and processor of this process; the type (a shared
/// object, ET_DYN); that the file is as long as its program headers, its section headers, every segment and every
/// section with contents say; and that the dynamic symbols define the entry point `dexplan_plugin_library`.
/// A file without section headers (stripped of them) passes the entry-point test here and is left to dlopen.
DEXPLAN_SDK_API LibraryFileCheck CheckLibraryFile(const std::string& path);

DEXPLAN_SDK_NAMESPACE_END
