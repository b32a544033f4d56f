// reliefseg's feature-sensitive remeshing against CGAL's uniform isotropic_remeshing
// (Polygon_mesh_processing), side by side in one run on the same inputs and face targets
// (issue 8). Both run 10 rounds of split, collapse, flip and relaxation; CGAL's target edge
// length is the one that tiles the input's area with the target count of equilateral
// triangles. Prints a markdown table; the best of REPEAT (default 3) runs each.
// Built only with -DRELIEFSEG_BENCH=ON where Debian's libcgal-dev is installed.
#include <CGAL/Polygon_mesh_processing/remesh.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "cgal_mesh.h"
#include "reliefseg/core/geometry.h"
#include "reliefseg/core/io.h"
#include "reliefseg/parts/fs_remeshing.h"
#include "reliefseg/synth/relief_scene.h"

namespace {

using reliefseg::bench::CgalMesh;
using reliefseg::bench::to_cgal;
namespace PMP = CGAL::Polygon_mesh_processing;
using namespace reliefseg;

template <class F>
double best_seconds(int repeat, F&& run) {
  double best = 1e300;
  for (int i = 0; i < repeat; ++i) {
    const auto start = std::chrono::steady_clock::now();
    run();
    best = std::min(
        best, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  return best;
}

void compare(const std::string& name, const SurfaceMesh& mesh, std::size_t target, int repeat) {
  double area = 0;
  for (Face f : mesh.faces()) area += face_area(mesh, f);
  const double length = std::sqrt(4 * area / (std::sqrt(3.0) * double(target)));
  std::size_t ours = 0, theirs = 0;
  const double ours_s = best_seconds(
      repeat, [&] { ours = fs_remesh(mesh, {.target_faces = target}).mesh.mesh.n_faces(); });
  const CgalMesh input = to_cgal(mesh);
  double theirs_s = 1e300;
  for (int i = 0; i < repeat; ++i) {
    CgalMesh m = input;  // copied outside the timing
    const auto start = std::chrono::steady_clock::now();
    PMP::isotropic_remeshing(faces(m), length, m, CGAL::parameters::number_of_iterations(10));
    theirs_s = std::min(
        theirs_s, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    theirs = m.number_of_faces();
  }
  std::printf("| %s | %zu | %zu | %.3f s (%zu faces) | %.3f s (%zu faces) | %.1fx |\n",
              name.c_str(), mesh.n_faces(), target, ours_s, ours, theirs_s, theirs,
              theirs_s / ours_s);
}

}  // namespace

int main(int argc, char** argv) {
  const int repeat = std::getenv("REPEAT") ? std::atoi(std::getenv("REPEAT")) : 3;
  const std::string data = argc > 1 ? argv[1] : RELIEFSEG_DATA_DIR;
  std::printf(
      "| input | faces | target | reliefseg fs_remesh (R^6, w = 0.05) | "
      "CGAL isotropic_remeshing (R^3) | CGAL / reliefseg |\n|---|---|---|---|---|---|\n");
  for (const char* scene : {"bird-dimples", "vase-bird"}) {
    compare(std::string(scene) + " (synthetic, 100k vertices)",
            make_scene(find_scene(scene), {.vertices = 100000}).mesh, 10000, repeat);
  }
  for (const char* mesh : {"bunny00.off", "armadillo.off", "fandisk.off"}) {
    compare(mesh, read_mesh(data + "/meshes/" + mesh).mesh, 10000, repeat);
  }
}
