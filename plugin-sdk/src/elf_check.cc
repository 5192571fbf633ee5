#include "dexplan/sdk/elf_check.h"

#include <elf.h>
#include <link.h>
#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <limits>
#include <optional>
#include <sstream>
#include <vector>

#include "dexplan/sdk/plugin.h"

// The ELF header of this library itself, as the linker places it in memory.
extern "C" const ElfW(Ehdr) __ehdr_start __attribute__((visibility("hidden")));

DEXPLAN_SDK_NAMESPACE_BEGIN

namespace {

// A library can be loaded into this process only when it has the class, byte order and processor of this one.
unsigned char HostClass() { return __ehdr_start.e_ident[EI_CLASS]; }
unsigned char HostData() { return __ehdr_start.e_ident[EI_DATA]; }
std::uint16_t HostMachine() { return __ehdr_start.e_machine; }

std::string MachineName(std::uint16_t machine) {
  switch (machine) {
    case EM_X86_64: return "x86-64";
    case EM_386: return "32-bit x86";
    case EM_AARCH64: return "AArch64 (64-bit ARM)";
    case EM_ARM: return "32-bit ARM";
    case EM_RISCV: return "RISC-V";
    case EM_PPC64: return "64-bit PowerPC";
    case EM_PPC: return "32-bit PowerPC";
    case EM_S390: return "s390";
    case EM_MIPS: return "MIPS";
    default: return "processor number " + std::to_string(machine);
  }
}

std::string TypeName(std::uint16_t type) {
  switch (type) {
    case ET_REL: return "an object file (.o), not a shared library: link it into one with dexplan_add_plugin()";
    case ET_EXEC: return "an executable, not a shared library";
    case ET_CORE: return "a core dump, not a shared library";
    default: return "an ELF file of type " + std::to_string(type) + ", not a shared library";
  }
}

// Reads pieces of a file at given offsets; the file size is known up front, so every read is checked against it
// by the caller before it is made.
class Reader {
 public:
  explicit Reader(const std::string& path) {
    struct stat info {};
    if (::stat(path.c_str(), &info) != 0) {
      error_ = std::strerror(errno);
      return;
    }
    if (!S_ISREG(info.st_mode)) {
      error_ = S_ISDIR(info.st_mode) ? "it is a directory" : "it is not a regular file";
      return;
    }
    in_.open(path, std::ios::binary);
    if (!in_) {
      error_ = std::strerror(errno);
      return;
    }
    size_ = static_cast<std::uint64_t>(info.st_size);
  }
  const std::string& error() const { return error_; }
  std::uint64_t size() const { return size_; }

  bool Read(std::uint64_t offset, std::uint64_t length, void* out) {
    in_.clear();
    in_.seekg(static_cast<std::streamoff>(offset));
    in_.read(static_cast<char*>(out), static_cast<std::streamsize>(length));
    return static_cast<std::uint64_t>(in_.gcount()) == length;
  }
  std::vector<char> ReadBytes(std::uint64_t offset, std::uint64_t length) {
    std::vector<char> bytes(length);
    if (length > 0 && !Read(offset, length, bytes.data())) bytes.clear();
    return bytes;
  }

 private:
  std::ifstream in_;
  std::string error_;
  std::uint64_t size_ = 0;
};

// True when [offset, offset + length) lies inside a file of `size` bytes (without overflowing).
bool Inside(std::uint64_t offset, std::uint64_t length, std::uint64_t size) {
  return offset <= size && length <= size - offset;
}

// The end of [offset, offset + length) for messages, saturated instead of wrapping.
std::uint64_t EndOf(std::uint64_t offset, std::uint64_t length) {
  const std::uint64_t most = std::numeric_limits<std::uint64_t>::max();
  return length > most - offset ? most : offset + length;
}

// Words for the first bytes of a file that is not ELF.
std::string DescribeStart(const std::vector<char>& head, std::uint64_t size) {
  if (size == 0) return "it is empty";
  if (head.size() >= 8 && std::memcmp(head.data(), "!<arch>\n", 8) == 0) {
    return "it is a static library (an ar archive), not a shared library";
  }
  bool text = true;
  for (char c : head) {
    const auto u = static_cast<unsigned char>(c);
    text = text && (u == '\t' || u == '\n' || u == '\r' || (u >= 0x20 && u < 0x7f));
  }
  std::ostringstream out;
  if (text) {
    std::string first(head.begin(), head.end());
    first = first.substr(0, first.find_first_of("\r\n"));
    if (first.size() > 40) first = first.substr(0, 40) + "...";
    out << "it holds text (\"" << first << "\")";
  } else {
    out << "it starts with the bytes";
    for (std::size_t i = 0; i < head.size() && i < 4; ++i) {
      out << " " << std::hex << std::setw(2) << std::setfill('0')
          << static_cast<unsigned>(static_cast<unsigned char>(head[i]));
    }
    out << ", not the ELF magic number 7f 45 4c 46";
  }
  return out.str();
}

LibraryFileCheck Verdict(LibraryFileStatus status, std::string problem) {
  LibraryFileCheck check;
  check.status = status;
  check.problem = std::move(problem);
  return check;
}

LibraryFileCheck Damaged(const std::string& what) {
  return Verdict(LibraryFileStatus::kDamaged, "it is damaged: " + what);
}

LibraryFileCheck Truncated(std::uint64_t size, const std::string& what, std::uint64_t end) {
  return Damaged("it is cut short: the file has " + std::to_string(size) + " bytes, but " + what + " ends at byte " +
                 std::to_string(end));
}

// Reads the table of `count` entries of type T at `offset` (the program or the section headers): entries of T's
// size, the whole table inside the file. A problem is returned as the verdict.
template <class T>
std::optional<LibraryFileCheck> ReadTable(Reader& file, std::uint64_t offset, std::uint16_t count,
                                          std::uint16_t entry_size, const std::string& what, std::vector<T>& table) {
  if (entry_size != sizeof(T)) {
    return Damaged("its " + what + "s are " + std::to_string(entry_size) + " bytes each, not " +
                   std::to_string(sizeof(T)));
  }
  const std::uint64_t bytes = std::uint64_t{count} * sizeof(T);
  table.resize(count);
  if (!Inside(offset, bytes, file.size()) || !file.Read(offset, bytes, table.data())) {
    return Truncated(file.size(), "its " + what + " table", EndOf(offset, bytes));
  }
  return std::nullopt;
}

// The dynamic symbol table, looked up for the entry point. `sections` are inside the file (checked before).
bool DefinesEntryPoint(Reader& file, const std::vector<ElfW(Shdr)>& sections) {
  for (const ElfW(Shdr)& symtab : sections) {
    if (symtab.sh_type != SHT_DYNSYM) continue;
    if (symtab.sh_entsize != sizeof(ElfW(Sym)) || symtab.sh_link >= sections.size()) return false;
    const ElfW(Shdr)& strtab = sections[symtab.sh_link];
    const std::vector<char> names = file.ReadBytes(strtab.sh_offset, strtab.sh_size);
    const std::vector<char> raw = file.ReadBytes(symtab.sh_offset, symtab.sh_size);
    const std::size_t count = raw.size() / sizeof(ElfW(Sym));
    const std::string wanted = DEXPLAN_ENTRY_POINT;
    for (std::size_t i = 0; i < count; ++i) {
      ElfW(Sym) symbol;
      std::memcpy(&symbol, raw.data() + i * sizeof(ElfW(Sym)), sizeof(symbol));
      if (symbol.st_shndx == SHN_UNDEF || symbol.st_name >= names.size()) continue;
      const std::size_t room = names.size() - symbol.st_name;
      if (room > wanted.size() && std::memcmp(names.data() + symbol.st_name, wanted.c_str(), wanted.size() + 1) == 0) {
        return true;
      }
    }
    return false;
  }
  return false;
}

}  // namespace

LibraryFileCheck CheckLibraryFile(const std::string& path) {
  Reader file(path);
  if (!file.error().empty()) return Verdict(LibraryFileStatus::kUnreadable, "it cannot be read: " + file.error());
  const std::uint64_t size = file.size();

  // The identification bytes: magic, class, byte order.
  const std::vector<char> head = file.ReadBytes(0, std::min<std::uint64_t>(size, 64));
  if (head.size() < SELFMAG || std::memcmp(head.data(), ELFMAG, SELFMAG) != 0) {
    return Verdict(LibraryFileStatus::kNotElf, "it is not an ELF file: " + DescribeStart(head, size));
  }
  if (head.size() < EI_NIDENT) return Truncated(size, "its ELF identification", EI_NIDENT);
  const auto elf_class = static_cast<unsigned char>(head[EI_CLASS]);
  const auto elf_data = static_cast<unsigned char>(head[EI_DATA]);
  if (elf_class != HostClass()) {
    if (elf_class != ELFCLASS32 && elf_class != ELFCLASS64) {
      return Damaged("its ELF class byte is " + std::to_string(elf_class));
    }
    return Verdict(LibraryFileStatus::kOtherMachine,
                   std::string("it is a ") + (elf_class == ELFCLASS32 ? "32" : "64") + "-bit library, and this " +
                       "process is " + (HostClass() == ELFCLASS32 ? "32" : "64") + "-bit");
  }
  if (elf_data != HostData()) {
    if (elf_data != ELFDATA2LSB && elf_data != ELFDATA2MSB) {
      return Damaged("its ELF byte-order byte is " + std::to_string(elf_data));
    }
    return Verdict(LibraryFileStatus::kOtherMachine, std::string("it is a ") +
                                                         (elf_data == ELFDATA2MSB ? "big" : "little") +
                                                         "-endian library, unlike this machine");
  }

  ElfW(Ehdr) header;
  if (!Inside(0, sizeof(header), size) || !file.Read(0, sizeof(header), &header)) {
    return Truncated(size, "its ELF header", sizeof(header));
  }
  if (header.e_type != ET_DYN) return Verdict(LibraryFileStatus::kNotSharedLibrary, "it is " + TypeName(header.e_type));
  if (header.e_machine != HostMachine()) {
    return Verdict(LibraryFileStatus::kOtherMachine, "it was built for " + MachineName(header.e_machine) +
                                                         ", and this machine is " + MachineName(HostMachine()));
  }

  // Program headers, and every segment they describe.
  if (header.e_phnum == 0) return Damaged("it has no program headers");
  std::vector<ElfW(Phdr)> segments;
  if (auto problem = ReadTable(file, header.e_phoff, header.e_phnum, header.e_phentsize, "program header", segments)) {
    return *problem;
  }
  bool dynamic = false;
  for (std::size_t i = 0; i < segments.size(); ++i) {
    const ElfW(Phdr)& s = segments[i];
    dynamic = dynamic || s.p_type == PT_DYNAMIC;
    if (!Inside(s.p_offset, s.p_filesz, size)) {
      return Truncated(size, std::string(s.p_type == PT_LOAD ? "its loadable segment " : "its segment ") +
                                 std::to_string(i) + " (of " + std::to_string(segments.size()) + ")",
                       EndOf(s.p_offset, s.p_filesz));
    }
  }
  if (!dynamic) {
    return Verdict(LibraryFileStatus::kNotSharedLibrary, "it has no dynamic section, so it is not a shared library");
  }

  // Section headers, every section with contents, and the entry point among the dynamic symbols.
  if (header.e_shnum == 0) return {};
  std::vector<ElfW(Shdr)> sections;
  if (auto problem = ReadTable(file, header.e_shoff, header.e_shnum, header.e_shentsize, "section header", sections)) {
    return *problem;
  }
  for (std::size_t i = 0; i < sections.size(); ++i) {
    const ElfW(Shdr)& s = sections[i];
    if (s.sh_type != SHT_NOBITS && !Inside(s.sh_offset, s.sh_size, size)) {
      return Truncated(size, "its section " + std::to_string(i) + " (of " + std::to_string(sections.size()) + ")",
                       EndOf(s.sh_offset, s.sh_size));
    }
  }
  if (!DefinesEntryPoint(file, sections)) {
    return Verdict(LibraryFileStatus::kNoEntryPoint,
                   "it is not a dexplan plugin library: it has no entry point '" DEXPLAN_ENTRY_POINT "'");
  }
  return {};
}

DEXPLAN_SDK_NAMESPACE_END
