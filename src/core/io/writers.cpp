#include <fmt/format.h>

#include <cstring>

#include "reliefseg/core/errors.h"
#include "reliefseg/core/io.h"

namespace reliefseg {

namespace {

template <class T>
void append_binary(std::string& out, const T& value) {
  char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  out.append(bytes, sizeof(T));
}

std::string ply(const SurfaceMesh& mesh, const WriteOptions& options) {
  std::string out = fmt::format(
      "ply\nformat binary_little_endian 1.0\ncomment written by reliefseg\n"
      "element vertex {}\nproperty double x\nproperty double y\nproperty double z\n",
      mesh.n_vertices());
  if (!options.vertex_colors.empty()) {
    out += "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  }
  if (!options.vertex_labels.empty()) out += "property int label\n";
  out += fmt::format("element face {}\nproperty list uchar int vertex_indices\n", mesh.n_faces());
  if (!options.face_colors.empty()) {
    out += "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  }
  if (!options.face_labels.empty()) out += "property int label\n";
  out += "end_header\n";
  out.reserve(out.size() + mesh.n_vertices() * 31 + mesh.n_faces() * 13);
  for (Vertex v : mesh.vertices()) {
    for (int k = 0; k < 3; ++k) append_binary(out, mesh.position(v)[k]);
    if (!options.vertex_colors.empty()) {
      const Rgb& c = options.vertex_colors[v.idx()];
      out.push_back(char(c.r));
      out.push_back(char(c.g));
      out.push_back(char(c.b));
    }
    if (!options.vertex_labels.empty())
      append_binary(out, std::int32_t(options.vertex_labels[v.idx()]));
  }
  for (Face f : mesh.faces()) {
    out.push_back(char(3));
    for (Vertex v : mesh.face_vertices(f)) append_binary(out, std::int32_t(v.idx()));
    if (!options.face_colors.empty()) {
      const Rgb& c = options.face_colors[f.idx()];
      out.push_back(char(c.r));
      out.push_back(char(c.g));
      out.push_back(char(c.b));
    }
    if (!options.face_labels.empty())
      append_binary(out, std::int32_t(options.face_labels[f.idx()]));
  }
  return out;
}

std::string off(const SurfaceMesh& mesh) {
  fmt::memory_buffer out;
  fmt::format_to(std::back_inserter(out), "OFF\n{} {} 0\n", mesh.n_vertices(), mesh.n_faces());
  for (Vertex v : mesh.vertices()) {
    const Vec3& p = mesh.position(v);
    fmt::format_to(std::back_inserter(out), "{} {} {}\n", p[0], p[1], p[2]);
  }
  for (Face f : mesh.faces()) {
    const auto [a, b, c] = mesh.face_vertices(f);
    fmt::format_to(std::back_inserter(out), "3 {} {} {}\n", a.idx(), b.idx(), c.idx());
  }
  return fmt::to_string(out);
}

std::string obj(const SurfaceMesh& mesh) {
  fmt::memory_buffer out;
  fmt::format_to(std::back_inserter(out), "# written by reliefseg\n");
  for (Vertex v : mesh.vertices()) {
    const Vec3& p = mesh.position(v);
    fmt::format_to(std::back_inserter(out), "v {} {} {}\n", p[0], p[1], p[2]);
  }
  for (Face f : mesh.faces()) {
    const auto [a, b, c] = mesh.face_vertices(f);
    fmt::format_to(std::back_inserter(out), "f {} {} {}\n", a.idx() + 1, b.idx() + 1, c.idx() + 1);
  }
  return fmt::to_string(out);
}

void check_attribute(std::size_t size, std::size_t elements, const char* what,
                     const std::filesystem::path& path) {
  if (size != 0 && size != elements) {
    throw InvalidInput(
        fmt::format("{}: {} {} given for {} elements", path.string(), size, what, elements));
  }
}

}  // namespace

void write_mesh(const std::filesystem::path& path, const SurfaceMesh& mesh,
                const WriteOptions& options) {
  const MeshFormat format = format_from_path(path);
  check_attribute(options.vertex_colors.size(), mesh.n_vertices(), "vertex colours", path);
  check_attribute(options.vertex_labels.size(), mesh.n_vertices(), "vertex labels", path);
  check_attribute(options.face_colors.size(), mesh.n_faces(), "face colours", path);
  check_attribute(options.face_labels.size(), mesh.n_faces(), "face labels", path);
  const bool attributes = !options.vertex_colors.empty() || !options.vertex_labels.empty() ||
                          !options.face_colors.empty() || !options.face_labels.empty();
  if (attributes && format != MeshFormat::Ply) {
    throw InvalidInput(
        fmt::format("{}: colours and labels can only be written to PLY", path.string()));
  }
  switch (format) {
    case MeshFormat::Ply:
      return write_file_atomically(path, ply(mesh, options));
    case MeshFormat::Off:
      return write_file_atomically(path, off(mesh));
    case MeshFormat::Obj:
      return write_file_atomically(path, obj(mesh));
    case MeshFormat::Stl:
      throw InvalidInput(
          fmt::format("{}: writing STL is not supported (it loses shared "
                      "vertices); use .ply, .off or .obj",
                      path.string()));
  }
}

}  // namespace reliefseg
