#include "dexplan/plan/atomic_file.h"

#include <fcntl.h>
#include <linux/magic.h>
#include <sys/stat.h>
#include <sys/vfs.h>
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstring>
#include <filesystem>
#include <system_error>

#include "dexplan/sdk/errors.h"

namespace dexplan {

namespace fs = std::filesystem;

namespace {

// What a user can do about a failed write, by its errno.
std::string WhatToDo(int error) {
  switch (error) {
    case ENOSPC:
    case EDQUOT: return "free some space on that disk, or write elsewhere";
    case EACCES:
    case EPERM: return "write into a folder you may write to";
    case EROFS: return "that file system is read-only: write elsewhere";
    case EISDIR: return "a folder has the file's name: remove it, or write elsewhere";
    case ENAMETOOLONG: return "give a shorter name";
    default: return "check the path and the disk, or write elsewhere";
  }
}

[[noreturn]] void FailWrite(const std::string& path, int error) {
  throw InputError("cannot write " + path + ": " + std::strerror(error) + "; " + WhatToDo(error));
}

// Writes `text` into the file `path` (created or truncated). Returns 0, or the errno of the first failure (close
// included: some file systems report a full disk only there).
int WriteWholeFile(const std::string& path, const std::string& text) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd < 0) return errno;
  const char* data = text.data();
  std::size_t left = text.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, data, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int error = errno;
      ::close(fd);
      return error;
    }
    data += n;
    left -= static_cast<std::size_t>(n);
  }
  if (::close(fd) != 0) return errno;
  return 0;
}

std::string TempName(const std::string& name) { return "." + name + ".tmp." + std::to_string(getpid()); }

}  // namespace

void WriteFileAtomically(const std::string& path, const std::string& text) {
  const fs::path target(path);
  const std::string temp = (target.parent_path() / TempName(target.filename().string())).string();
  if (const int error = WriteWholeFile(temp, text); error != 0) {
    ::unlink(temp.c_str());
    FailWrite(path, error);
  }
  if (::rename(temp.c_str(), path.c_str()) != 0) {
    const int error = errno;  // before unlink, which may set it again
    ::unlink(temp.c_str());
    FailWrite(path, error);
  }
}

void WriteFilesAtomically(const std::string& folder, const std::vector<OutputFile>& files,
                          const std::vector<std::string>& stale) {
  CreateOutputFolder(folder, "give another output folder");
  const fs::path dir(folder);
  const fs::path temp = dir / TempName("dexplan-files");
  const fs::path fresh = temp / "new";
  const fs::path kept = temp / "old";
  std::error_code ec;
  fs::remove_all(temp, ec);  // left by a run of the same process id that was killed
  auto remove_temp = [&] {
    std::error_code ignored;
    fs::remove_all(temp, ignored);
  };
  for (const fs::path& d : {temp, fresh, kept}) {
    if (::mkdir(d.c_str(), 0777) != 0) {
      const int error = errno;
      remove_temp();
      FailWrite(d.string(), error);
    }
  }
  for (const OutputFile& f : files) {
    if (const int error = WriteWholeFile((fresh / f.name).string(), f.text); error != 0) {
      remove_temp();
      FailWrite((dir / f.name).string(), error);
    }
  }
  // A folder in a file's place would stop its rename half way through the set: refuse before moving any.
  for (const OutputFile& f : files) {
    if (fs::is_directory(dir / f.name, ec)) {
      remove_temp();
      FailWrite((dir / f.name).string(), EISDIR);
    }
  }
  // Into place one by one, each old file kept (a hard link) until the whole set is in, so that a failure can put
  // every one back.
  struct Moved {
    fs::path target, old;
    bool had_old;
  };
  std::vector<Moved> moved;
  for (const OutputFile& f : files) {
    const fs::path target = dir / f.name;
    const fs::path old = kept / f.name;
    const bool had_old = ::link(target.c_str(), old.c_str()) == 0;
    if (::rename((fresh / f.name).c_str(), target.c_str()) != 0) {
      const int error = errno;
      for (auto m = moved.rbegin(); m != moved.rend(); ++m) {
        if (m->had_old) {
          ::rename(m->old.c_str(), m->target.c_str());
        } else {
          ::unlink(m->target.c_str());
        }
      }
      remove_temp();
      FailWrite(target.string(), error);
    }
    moved.push_back({target, old, had_old});
  }
  for (const std::string& name : stale) ::unlink((dir / name).c_str());
  remove_temp();
}

std::string OutputFolderProblem(const std::string& folder) {
  if (folder.empty()) return "the output folder is an empty path";
  std::error_code ec;
  const fs::path p = fs::absolute(fs::path(folder), ec).lexically_normal();
  if (ec) return "cannot use " + folder + " as a folder: " + ec.message();
  for (const fs::path& part : p) {
    if (part.native().size() > NAME_MAX) {
      return "the name '" + part.native().substr(0, 24) + "...' in " + folder + " is " +
             std::to_string(part.native().size()) + " bytes long, more than the " + std::to_string(NAME_MAX) +
             " a file name may have";
    }
  }
  if (p.native().size() >= PATH_MAX) {
    return "the folder " + folder + " is " + std::to_string(p.native().size()) + " bytes long, more than the " +
           std::to_string(PATH_MAX - 1) + " a path may have";
  }
  // The nearest part of the path that exists: a folder that can be written into, or the problem.
  fs::path at = p;
  struct stat st {};
  while (::stat(at.c_str(), &st) != 0) {
    if (errno != ENOENT && errno != ENOTDIR) return "cannot look into " + at.string() + ": " + std::strerror(errno);
    if (at == at.root_path() || !at.has_relative_path()) return "cannot find any part of " + folder;
    at = at.parent_path();
  }
  if (!S_ISDIR(st.st_mode)) {
    const std::string what = S_ISREG(st.st_mode) ? " is a file, not a folder" : " is not a folder";
    if (at == p) return folder + what;
    return at.string() + what + ", so " + folder + " cannot be made in it";
  }
  struct statfs fsinfo {};
  if (::statfs(at.c_str(), &fsinfo) == 0 &&
      (fsinfo.f_type == PROC_SUPER_MAGIC || fsinfo.f_type == SYSFS_MAGIC)) {
    return folder + " is in a kernel file system (" + at.string() + "), where no files can be made";
  }
  if (::access(at.c_str(), W_OK | X_OK) != 0) {
    if (at == p) return "cannot write into " + folder + ": " + std::strerror(errno);
    return "cannot make " + folder + ": " + at.string() + " cannot be written into (" + std::strerror(errno) + ")";
  }
  return std::string();
}

void CheckOutputFolder(const std::string& folder, const std::string& what_to_do) {
  const std::string problem = OutputFolderProblem(folder);
  if (!problem.empty()) throw InputError(problem + "; " + what_to_do);
}

void CreateOutputFolder(const std::string& folder, const std::string& what_to_do) {
  CheckOutputFolder(folder, what_to_do);
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (ec) throw InputError("cannot create the folder " + folder + ": " + ec.message() + "; " + what_to_do);
}

}  // namespace dexplan
