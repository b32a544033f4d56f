#include "reliefseg/core/io.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <random>

#include "readers.h"
#include "reliefseg/core/errors.h"
#include "welder.h"

namespace reliefseg {

MeshFormat format_from_path(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  if (ext == ".off") return MeshFormat::Off;
  if (ext == ".obj") return MeshFormat::Obj;
  if (ext == ".ply") return MeshFormat::Ply;
  if (ext == ".stl") return MeshFormat::Stl;
  throw InvalidInput(fmt::format("{}: unknown mesh format '{}' (expected .off, .obj, .ply or .stl)",
                                 path.string(), ext));
}

PolygonSoup parse_mesh(std::string_view bytes, MeshFormat format, std::string_view name) {
  switch (format) {
    case MeshFormat::Off:
      return io_detail::parse_off(bytes, name);
    case MeshFormat::Obj:
      return io_detail::parse_obj(bytes, name);
    case MeshFormat::Ply:
      return io_detail::parse_ply(bytes, name);
    case MeshFormat::Stl:
      return io_detail::parse_stl(bytes, name);
  }
  throw InvalidInput(fmt::format("{}: unknown mesh format", name));
}

BuiltMesh read_mesh_from_memory(std::string_view bytes, MeshFormat format, std::string_view name,
                                const ReadOptions& options) {
  PolygonSoup soup = parse_mesh(bytes, format, name);
  // An OBJ reader skips what it does not know, so any text reads as an OBJ without faces.
  if (soup.n_faces() == 0) {
    throw InvalidInput(fmt::format("{}: no faces: an empty mesh, or not a mesh at all", name));
  }
  if (options.weld) io_detail::weld_positions(soup);  // every reader checks its indices
  return build_mesh(std::move(soup),
                    {.non_manifold = options.non_manifold, .source = std::string(name)});
}

namespace {

/// Refuses a directory, and a FIFO, socket or device, whose opening or reading can block for
/// ever; a path that does not exist is left to the opening, which names the error.
void check_regular_file(const std::filesystem::path& path) {
  std::error_code ec;
  const std::filesystem::file_status status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status) || std::filesystem::is_regular_file(status)) return;
  throw InvalidInput(fmt::format("{}: {}", path.string(),
                                 std::filesystem::is_directory(status)
                                     ? "is a directory"
                                     : "is not a regular file (a FIFO, socket or device)"));
}

/// A read-only, private memory map of a whole file, faulted in at once.
class MappedFile {
 public:
  explicit MappedFile(const std::filesystem::path& path) {
    check_regular_file(path);
    fd_ = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd_ < 0) {
      throw InvalidInput(fmt::format("{}: cannot open ({})", path.string(), std::strerror(errno)));
    }
    struct stat st {};
    if (::fstat(fd_, &st) != 0) {
      ::close(fd_);
      throw InvalidInput(fmt::format("{}: cannot stat ({})", path.string(), std::strerror(errno)));
    }
    size_ = std::size_t(st.st_size);
    if (size_ == 0) return;
    data_ = ::mmap(nullptr, size_, PROT_READ, MAP_PRIVATE | MAP_POPULATE, fd_, 0);
    if (data_ == MAP_FAILED) {
      ::close(fd_);
      throw InvalidInput(fmt::format("{}: cannot map ({})", path.string(), std::strerror(errno)));
    }
  }
  ~MappedFile() {
    if (data_ != MAP_FAILED && size_ > 0) ::munmap(data_, size_);
    ::close(fd_);
  }
  MappedFile(const MappedFile&) = delete;
  MappedFile& operator=(const MappedFile&) = delete;

  std::string_view bytes() const {
    return size_ == 0 ? std::string_view()
                      : std::string_view(static_cast<const char*>(data_), size_);
  }

 private:
  int fd_ = -1;
  void* data_ = MAP_FAILED;
  std::size_t size_ = 0;
};

}  // namespace

BuiltMesh read_mesh(const std::filesystem::path& path, const ReadOptions& options) {
  const MeshFormat format = format_from_path(path);
  const MappedFile file(path);
  return read_mesh_from_memory(file.bytes(), format, path.string(), options);
}

std::string read_file(const std::filesystem::path& path) {
  check_regular_file(path);
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw InvalidInput(fmt::format("{}: cannot open ({})", path.string(), std::strerror(errno)));
  }
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  if (size < 0) throw InvalidInput(fmt::format("{}: cannot determine its size", path.string()));
  std::string bytes(std::size_t(size), '\0');
  in.seekg(0);
  if (!in.read(bytes.data(), size)) {
    throw InvalidInput(fmt::format("{}: read failed", path.string()));
  }
  return bytes;
}

namespace {

/// Creates and opens a new file `.NAME.tmp-XXXXXX` beside `path` (NAME cut so that the whole
/// stays within the system's 255 bytes), mode 0666 less the umask as for any new file.
/// \return the descriptor, or -1 with errno set.
int create_temporary(const std::filesystem::path& dir, const std::filesystem::path& path,
                     std::string& temp) {
  constexpr std::size_t kNameMax = 255, kSuffix = 12;  // "." + ".tmp-XXXXXX"
  static constexpr char kChars[] = "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789";
  thread_local std::mt19937_64 random{std::random_device{}()};
  const std::string name = path.filename().string().substr(0, kNameMax - kSuffix);
  for (int attempt = 0; attempt < 100; ++attempt) {
    std::string suffix(6, ' ');
    for (char& c : suffix) c = kChars[random() % (sizeof kChars - 1)];
    temp = fmt::format("{}/.{}.tmp-{}", dir.string(), name, suffix);
    const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd >= 0 || errno != EEXIST) return fd;
  }
  return -1;  // errno is EEXIST
}

}  // namespace

void write_file_atomically(const std::filesystem::path& path, std::string_view content) {
  const std::filesystem::path dir = path.has_parent_path() ? path.parent_path() : ".";
  std::string temp;
  const int fd = create_temporary(dir, path, temp);
  auto fail = [&](const char* what) {
    const int error = errno;
    if (fd >= 0) ::close(fd);
    ::unlink(temp.c_str());
    throw IoError(fmt::format("{}: {} failed ({})", path.string(), what, std::strerror(error)));
  };
  if (fd < 0) {
    throw IoError(fmt::format("{}: cannot create a file in {} ({})", path.string(), dir.string(),
                              std::strerror(errno)));
  }
  std::size_t written = 0;
  while (written < content.size()) {
    const ssize_t n = ::write(fd, content.data() + written, content.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) fail("write");
    written += std::size_t(n);
  }
  if (::fsync(fd) != 0) fail("fsync");
  if (::close(fd) != 0) {
    ::unlink(temp.c_str());
    throw IoError(fmt::format("{}: close failed ({})", path.string(), std::strerror(errno)));
  }
  if (std::rename(temp.c_str(), path.c_str()) != 0) {
    const int error = errno;
    ::unlink(temp.c_str());
    throw IoError(fmt::format("{}: rename failed ({})", path.string(), std::strerror(error)));
  }
}

}  // namespace reliefseg
