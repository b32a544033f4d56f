#include "reliefseg/core/io.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <map>
#include <utility>

#include "reliefseg/core/errors.h"
#include "reliefseg/core/geometry.h"
#include "reliefseg/synth/primitives.h"
#include "test_support.h"

namespace reliefseg {
namespace {

namespace fs = std::filesystem;

class TempDir {
 public:
  TempDir()
      : path_(fs::temp_directory_path() / fs::path("reliefseg-io-" + std::to_string(::getpid()))) {
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() { fs::remove_all(path_); }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

std::string error_of(const fs::path& path) {
  try {
    read_mesh(path);
  } catch (const InvalidInput& e) {
    return e.what();
  }
  return "";
}

TEST(ReadMesh, EveryLayoutOfTheCubeGivesTheSameClosedMesh) {
  std::size_t files = 0;
  for (const auto& entry : fs::directory_iterator(test::test_data_dir() / "valid")) {
    SCOPED_TRACE(entry.path().string());
    const BuiltMesh built = read_mesh(entry.path());
    test::expect_valid_connectivity(built.mesh);
    EXPECT_EQ(built.mesh.n_vertices(), 8u);
    EXPECT_EQ(built.mesh.n_faces(), 12u);
    EXPECT_TRUE(built.report.is_manifold());
    double area = 0;
    for (double a : face_areas(built.mesh).raw()) area += a;
    EXPECT_NEAR(area, 6.0, 1e-12);
    // Outward winding survives every reader: the signed volume is +1.
    double volume = 0;
    for (Face f : built.mesh.faces()) {
      const auto [a, b, c] = built.mesh.face_vertices(f);
      volume +=
          built.mesh.position(a).dot(built.mesh.position(b).cross(built.mesh.position(c))) / 6;
    }
    EXPECT_NEAR(volume, 1.0, 1e-12);
    EXPECT_EQ(built.mesh.position(Vertex(6)), Vec3(1, 1, 1));  // input order is kept
    ++files;
  }
  EXPECT_EQ(files, 9u);
}

TEST(ReadMesh, QuadsAreTriangulatedAndMappedBack) {
  const BuiltMesh built = read_mesh(test::test_data_dir() / "valid" / "cube.off");
  EXPECT_EQ(built.report.input_faces, 6u);
  EXPECT_EQ(built.report.triangulated_polygons, 6u);
  EXPECT_EQ(built.input_face[11], 5u);
}

TEST(ReadMesh, StlIsWeldedByPosition) {
  const BuiltMesh built = read_mesh(test::test_data_dir() / "valid" / "cube_binary.stl");
  EXPECT_EQ(built.report.welded_corners, 36u - 8u);
}

TEST(ReadMesh, EveryMalformedFileGivesOneErrorLineNamingIt) {
  std::size_t files = 0;
  for (const auto& entry : fs::directory_iterator(test::test_data_dir() / "malformed")) {
    SCOPED_TRACE(entry.path().string());
    const std::string message = error_of(entry.path());
    ASSERT_FALSE(message.empty()) << "no error";
    EXPECT_EQ(message.rfind(entry.path().string(), 0), 0u) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    ++files;
  }
  EXPECT_GE(files, 40u);
}

TEST(ReadMesh, FuzzerFindingsLoadOrAreRefused) {
  // Inputs that once crashed a reader (tests/data/regressions): now a mesh or one error line.
  std::size_t files = 0;
  for (const auto& entry : fs::directory_iterator(test::test_data_dir() / "regressions")) {
    SCOPED_TRACE(entry.path().string());
    try {
      test::expect_valid_connectivity(read_mesh(entry.path()).mesh);
    } catch (const InvalidInput& e) {
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
    }
    ++files;
  }
  EXPECT_GE(files, 1u);
}

TEST(ReadMesh, MessagesSayWhatIsWrongAndWhere) {
  const std::map<std::string, std::string> expected = {
      {"huge_counts.off", ":2: header claims 1000000000000 vertices"},
      {"huge_count_binary.ply", "header claims more records than the 36 bytes"},
      {"truncated_faces.off", ":6: file ends after 1 of 2 faces"},
      {"index_out_of_range.off", ":6: face 0: vertex index 3 out of range [0, 3)"},
      {"nan.off", ": 1 vertex has NaN or infinite coordinates (first: vertex 1)"},
      {"out_of_range.obj", ":5: vertex index 4 out of range (the file has 3 vertices)"},
      {"bad_list_length.ply", ": byte 206: unexpected end of file"},
      {"binary_index_out_of_range.ply", ": byte 218: vertex index -7 out of range"},
      {"count_mismatch.stl", "binary STL claims 1000 triangles but holds only 12"},
      {"repeated_index.off", "face 0 repeats vertex 1"},
  };
  for (const auto& [file, fragment] : expected) {
    const std::string message = error_of(test::test_data_dir() / "malformed" / file);
    EXPECT_NE(message.find(fragment), std::string::npos) << file << ": " << message;
  }
}

TEST(ReadMesh, TextWithoutFacesIsNoMesh) {
  // An OBJ reader skips lines it does not know: any text, or an OFF that declares nothing,
  // read as a mesh without faces and was accepted.
  for (const auto& [bytes, format] :
       {std::pair{std::string("Name:\tbash\nState:\tR (running)\n"), MeshFormat::Obj},
        std::pair{std::string("v 0 0 0\nv 1 0 0\n"), MeshFormat::Obj},
        std::pair{std::string("OFF\n0 0 0\n"), MeshFormat::Off}}) {
    try {
      read_mesh_from_memory(bytes, format, "m");
      ADD_FAILURE() << "accepted: " << bytes;
    } catch (const InvalidInput& e) {
      EXPECT_NE(std::string(e.what()).find("m: no faces"), std::string::npos) << e.what();
    }
  }
}

std::string memory_error(const std::string& bytes, MeshFormat format) {
  try {
    read_mesh_from_memory(bytes, format, "m");
  } catch (const InvalidInput& e) {
    return e.what();
  }
  return "";
}

TEST(ReadMesh, RefusesOffOfOtherDimensionsAndStlWithoutItsEnd) {
  const std::string triangle = " 3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  EXPECT_NE(memory_error("4OFF" + triangle, MeshFormat::Off).find("4 or n dimensions"),
            std::string::npos);
  EXPECT_NE(memory_error("nOFF" + triangle, MeshFormat::Off).find("4 or n dimensions"),
            std::string::npos);
  EXPECT_NE(memory_error("XOFF" + triangle, MeshFormat::Off).find("expected 'OFF' header"),
            std::string::npos);
  for (const char* keyword : {"OFF", "COFF", "NOFF", "CNOFF", "STOFF"}) {
    EXPECT_EQ(memory_error(keyword + triangle, MeshFormat::Off), "") << keyword;
  }
  const std::string facet =
      "solid a\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\n"
      "endloop\nendfacet\n";
  EXPECT_EQ(memory_error(facet + "endsolid a\n", MeshFormat::Stl), "");
  EXPECT_NE(memory_error(facet, MeshFormat::Stl).find("without 'endsolid'"), std::string::npos);
}

TEST(ReadMesh, PlyAsciiRecordsMayRunOverSeveralLines) {
  const std::string header =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
  const BuiltMesh one_line =
      read_mesh_from_memory(header + "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", MeshFormat::Ply, "m");
  const BuiltMesh wrapped =
      read_mesh_from_memory(header + "0 0\n0\n1\n0 0\n0 1 0\n3\n0 1\n2\n", MeshFormat::Ply, "m");
  ASSERT_EQ(wrapped.mesh.n_faces(), 1u);
  for (Vertex v : one_line.mesh.vertices()) {
    EXPECT_EQ(wrapped.mesh.position(v), one_line.mesh.position(v));
  }
  EXPECT_NE(memory_error(header + "0 0 0\n1 0 0\n0 1 0\n3 0 1\n", MeshFormat::Ply).find("expected"),
            std::string::npos);
}

TEST(ReadMesh, WeldingJoinsATriangleSoup) {
  // Two triangles of a square, each with its own three corners, as exporters write soups.
  const std::string soup =
      "OFF\n6 2 0\n0 0 0\n1 0 0\n1 1 0\n0 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 3 4 5\n";
  const BuiltMesh apart = read_mesh_from_memory(soup, MeshFormat::Off, "m");
  EXPECT_EQ(apart.mesh.n_vertices(), 6u);
  const BuiltMesh welded = read_mesh_from_memory(soup, MeshFormat::Off, "m", {.weld = true});
  EXPECT_EQ(welded.mesh.n_vertices(), 4u);
  EXPECT_EQ(welded.report.welded_corners, 2u);
  EXPECT_EQ(welded.mesh.n_edges(), 5u);
  EXPECT_EQ(welded.mesh.n_faces(), 2u);
  // An index out of range is named as without welding (each reader checks them).
  try {
    read_mesh_from_memory("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n", MeshFormat::Off, "m",
                          {.weld = true});
    ADD_FAILURE() << "accepted";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("face 0: vertex index 7 out of range [0, 3)"),
              std::string::npos)
        << e.what();
  }
}

TEST(ReadMesh, AFifoIsRefusedAtOnce) {
  // Opening a FIFO blocks until something writes to it: the program hung.
  const TempDir dir;
  const fs::path fifo = dir.path() / "mesh.off";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_NE(error_of(fifo).find("not a regular file"), std::string::npos);
  EXPECT_THROW(read_file(fifo), InvalidInput);
}

TEST(ReadMesh, MissingFilesAndUnknownFormatsAreBadInput) {
  EXPECT_THROW(read_mesh("/nonexistent/mesh.off"), InvalidInput);
  EXPECT_THROW(read_mesh(test::test_data_dir() / "make_fixtures.py"), InvalidInput);
  EXPECT_THROW(read_mesh(test::test_data_dir()), InvalidInput);
}

TEST(WriteMesh, RoundTripsEveryWrittenFormat) {
  const TempDir dir;
  const SurfaceMesh mesh = make_sphere(2, 1.7);
  for (const char* name : {"s.ply", "s.off", "s.obj"}) {
    const fs::path path = dir.path() / name;
    write_mesh(path, mesh);
    const BuiltMesh back = read_mesh(path);
    ASSERT_EQ(back.mesh.n_vertices(), mesh.n_vertices());
    ASSERT_EQ(back.mesh.n_faces(), mesh.n_faces());
    for (Vertex v : mesh.vertices()) EXPECT_EQ(back.mesh.position(v), mesh.position(v)) << name;
    for (Face f : mesh.faces()) EXPECT_EQ(back.mesh.face_vertices(f), mesh.face_vertices(f));
  }
}

TEST(WriteMesh, PlyCarriesColoursAndLabels) {
  const TempDir dir;
  const SurfaceMesh mesh = make_plane({.nx = 2, .ny = 2});
  std::vector<Rgb> colours(mesh.n_vertices(), Rgb{200, 10, 30});
  std::vector<int> labels(mesh.n_vertices(), 1);
  const fs::path path = dir.path() / "labelled.ply";
  write_mesh(path, mesh, {.vertex_colors = colours, .vertex_labels = labels});
  const std::string bytes = read_file(path);
  EXPECT_NE(bytes.find("property uchar red"), std::string::npos);
  EXPECT_NE(bytes.find("property int label"), std::string::npos);
  EXPECT_EQ(read_mesh(path).mesh.n_vertices(), mesh.n_vertices());
  EXPECT_THROW(write_mesh(dir.path() / "x.off", mesh, {.vertex_labels = labels}), InvalidInput);
  labels.pop_back();
  EXPECT_THROW(write_mesh(dir.path() / "y.ply", mesh, {.vertex_labels = labels}), InvalidInput);
}

TEST(WriteMesh, PlyCarriesFaceColoursAndLabels) {
  const TempDir dir;
  const SurfaceMesh mesh = make_plane({.nx = 3, .ny = 2});
  std::vector<Rgb> colours(mesh.n_faces(), Rgb{1, 2, 3});
  std::vector<int> labels(mesh.n_faces());
  for (std::size_t f = 0; f < labels.size(); ++f) labels[f] = int(f % 3);
  const fs::path path = dir.path() / "faces.ply";
  write_mesh(path, mesh, {.face_colors = colours, .face_labels = labels});
  const std::string bytes = read_file(path);
  const std::string header = bytes.substr(0, bytes.find("end_header"));
  // The face element carries the colours and the label after its corner list.
  EXPECT_NE(header.find("vertex_indices\nproperty uchar red\nproperty uchar green\n"
                        "property uchar blue\nproperty int label\n"),
            std::string::npos);
  const BuiltMesh back = read_mesh(path);
  ASSERT_EQ(back.mesh.n_faces(), mesh.n_faces());
  for (Face f : mesh.faces()) EXPECT_EQ(back.mesh.face_vertices(f), mesh.face_vertices(f));
  // Per face: 1 count byte, 3 ints, 3 colour bytes, 1 int.
  EXPECT_EQ(bytes.size(), bytes.find("end_header\n") + 11 + mesh.n_vertices() * 24 +
                              mesh.n_faces() * (1 + 12 + 3 + 4));
  EXPECT_THROW(write_mesh(dir.path() / "x.obj", mesh, {.face_labels = labels}), InvalidInput);
  colours.pop_back();
  EXPECT_THROW(write_mesh(dir.path() / "y.ply", mesh, {.face_colors = colours}), InvalidInput);
}

TEST(WriteMesh, FailuresLeaveNothingBehind) {
  const TempDir dir;
  const SurfaceMesh mesh = make_sphere(0);
  EXPECT_THROW(write_mesh(dir.path() / "missing" / "m.ply", mesh), IoError);
  EXPECT_THROW(write_mesh(dir.path() / "m.stl", mesh), InvalidInput);
  write_mesh(dir.path() / "m.ply", mesh);
  std::size_t entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir.path())) ++entries;
  EXPECT_EQ(entries, 1u);  // no temporary file left over
}

TEST(WriteFileAtomically, GivesTheModeTheUmaskAllows) {
  const TempDir dir;
  for (const mode_t mask : {mode_t(022), mode_t(077), mode_t(002)}) {
    const mode_t before = ::umask(mask);
    const fs::path file = dir.path() / fmt::format("m{:o}.txt", mask);
    write_file_atomically(file, "x");
    ::umask(before);
    struct stat st {};
    ASSERT_EQ(::stat(file.c_str(), &st), 0);
    EXPECT_EQ(st.st_mode & 0777, 0666 & ~mask) << fmt::format("umask {:o}", mask);
  }
}

TEST(WriteFileAtomically, WritesNamesUpToTheSystemsLimit) {
  // The temporary's name is the file's plus 12 bytes; it must not make a legal name too long.
  const TempDir dir;
  for (const std::size_t length : {200, 244, 250, 255}) {
    const fs::path file = dir.path() / std::string(length, 'a' + char(length % 26));
    write_file_atomically(file, "x");
    EXPECT_EQ(read_file(file), "x") << length;
  }
  std::size_t entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir.path())) ++entries;
  EXPECT_EQ(entries, 4u);  // no temporary file left over
  EXPECT_THROW(write_file_atomically(dir.path() / std::string(256, 'b'), "x"), IoError);
}

}  // namespace
}  // namespace reliefseg
