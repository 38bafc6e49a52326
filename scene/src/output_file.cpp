#include "drape_scene/output_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

namespace drape_scene {
namespace {

std::string systemError(const std::string& what, const std::string& path) {
  return what + " " + path + ": " + std::strerror(errno);
}

std::string directoryOf(const std::string& path) {
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  return parent.empty() ? std::string(".") : parent.string();
}

/// Creates a new, empty file next to path whose name no other writer uses; returns its descriptor
/// (or -1 with errno set) and its name in temporaryPath.
int createTemporaryFile(const std::string& path, std::string& temporaryPath) {
  static unsigned counter = 0;
  for (int attempt = 0; attempt < 100; ++attempt) {
    temporaryPath = path + ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
    const int descriptor = ::open(temporaryPath.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
    if (descriptor >= 0 || errno != EEXIST) return descriptor;
  }
  return -1;
}

bool writeAll(int descriptor, std::string_view text) {
  while (!text.empty()) {
    const ssize_t written = ::write(descriptor, text.data(), text.size());
    if (written < 0 && errno == EINTR) continue;
    if (written <= 0) return false;
    text.remove_prefix(static_cast<std::size_t>(written));
  }
  return true;
}

/// Makes the rename itself durable. A failure here leaves a complete file, so it is not reported.
void syncDirectory(const std::string& directory) {
  const int descriptor = ::open(directory.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (descriptor < 0) return;
  ::fsync(descriptor);
  ::close(descriptor);
}

/// Why an existing path must not be replaced, or empty when it may (or does not exist). A rename
/// over a device, a pipe or a socket would replace the node itself with a regular file (as root,
/// `--dump /dev/full` did), and over a read-only file would ignore that the user made it read-only.
std::string whyNotReplaceable(const std::string& path) {
  struct stat status {};
  if (::stat(path.c_str(), &status) != 0) return "";
  if (S_ISDIR(status.st_mode)) return "cannot write " + path + ": it is a directory";
  if (!S_ISREG(status.st_mode)) return "cannot write " + path + ": it is not a regular file";
  // Root passes access(W_OK) for any file, so the permission bits are looked at too.
  if ((status.st_mode & (S_IWUSR | S_IWGRP | S_IWOTH)) == 0 || ::access(path.c_str(), W_OK) != 0)
    return "cannot write " + path + ": it is read-only";
  return "";
}

}  // namespace

std::string checkOutputPath(const std::string& path) {
  if (path.empty()) return "the output path is empty";
  if (std::string problem = whyNotReplaceable(path); !problem.empty()) return problem;
  // Creating (and removing) a file is the only reliable test: permissions, read-only mounts and
  // missing directories all show up here, before any long work is done.
  std::string probePath;
  const int descriptor = createTemporaryFile(path, probePath);
  if (descriptor < 0) return systemError("cannot create a file in", directoryOf(path));
  ::close(descriptor);
  ::unlink(probePath.c_str());
  return "";
}

std::string writeFileAtomically(const std::string& path, std::string_view text) {
  if (std::string problem = whyNotReplaceable(path); !problem.empty()) return problem;
  std::string temporaryPath;
  const int descriptor = createTemporaryFile(path, temporaryPath);
  if (descriptor < 0) return systemError("cannot create a file in", directoryOf(path));
  std::string error;
  if (!writeAll(descriptor, text))
    error = systemError("cannot write", temporaryPath);
  else if (::fsync(descriptor) != 0)
    error = systemError("cannot flush", temporaryPath);
  if (::close(descriptor) != 0 && error.empty()) error = systemError("cannot close", temporaryPath);
  if (error.empty() && ::rename(temporaryPath.c_str(), path.c_str()) != 0)
    error = systemError("cannot rename " + temporaryPath + " to", path);
  if (!error.empty()) {
    ::unlink(temporaryPath.c_str());
    return error;
  }
  syncDirectory(directoryOf(path));
  return "";
}

}  // namespace drape_scene
