#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <string_view>

#include "reliefseg/core/mesh_builder.h"

namespace reliefseg {

enum class MeshFormat { Off, Obj, Ply, Stl };

/// The format named by a path's extension (.off, .obj, .ply, .stl; any case).
/// \throw InvalidInput for any other extension.
MeshFormat format_from_path(const std::filesystem::path& path);

struct ReadOptions {
  NonManifoldPolicy non_manifold = NonManifoldPolicy::Split;
  /// Merge vertices at exactly the same position before building: a triangle soup (every face
  /// with its own corners) becomes a connected mesh. STL is always welded.
  bool weld = false;
};

/// Parses a mesh file into a polygon soup (no validation beyond the file's own syntax).
/// OFF; OBJ (every `f` form, negative indices); PLY (ascii, binary little and big endian, any
/// property order and types, unknown elements and properties skipped); STL (ascii and binary,
/// welded by exact position). Counts in headers are checked against the data size before
/// anything is allocated.
/// \throw InvalidInput naming `name` and the line (text) or byte offset (binary) at fault.
PolygonSoup parse_mesh(std::string_view bytes, MeshFormat format, std::string_view name);

/// Reads, validates and builds a mesh (see build_mesh).
/// \throw InvalidInput if the file cannot be read, is malformed, has no face (an empty mesh, or
///        text that is no mesh: an OBJ reader skips what it does not know) or fails validation.
BuiltMesh read_mesh(const std::filesystem::path& path, const ReadOptions& options = {});

/// Same as read_mesh on bytes already in memory; `name` prefixes every message.
BuiltMesh read_mesh_from_memory(std::string_view bytes, MeshFormat format, std::string_view name,
                                const ReadOptions& options = {});

struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
};

struct WriteOptions {
  std::span<const Rgb> vertex_colors;  ///< empty, or one per vertex (PLY only)
  std::span<const int> vertex_labels;  ///< empty, or one per vertex (PLY only, property `label`)
  std::span<const Rgb> face_colors;    ///< empty, or one per face (PLY only)
  std::span<const int> face_labels;    ///< empty, or one per face (PLY only, property `label`)
};

/// Writes a mesh in the format of the path's extension, atomically (temp file + rename):
/// PLY as binary little endian with double coordinates, OFF and OBJ as text with round-trip
/// precision. STL is not written (it would lose the shared vertices).
/// \throw InvalidInput for an unsupported extension or attributes the format cannot hold;
///        IoError if the file cannot be written.
void write_mesh(const std::filesystem::path& path, const SurfaceMesh& mesh,
                const WriteOptions& options = {});

/// Writes `content` to `path` through a temporary file in the same folder and a rename, so
/// readers see either the old file or the whole new one. The file gets mode 0666 less the
/// umask, as any new file; the temporary's name (`.NAME.tmp-XXXXXX`, NAME cut to fit) is
/// never too long where `path`'s is not.
/// \throw IoError naming the path and the system's reason.
void write_file_atomically(const std::filesystem::path& path, std::string_view content);

/// The whole content of a file. \throw InvalidInput if it cannot be opened or read.
std::string read_file(const std::filesystem::path& path);

}  // namespace reliefseg
