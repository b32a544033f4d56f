#include "reliefseg/synth/grooved_letters.h"

#include <random>

#include "reliefseg/core/errors.h"
#include "shapes.h"
#include "textures.h"

namespace reliefseg {

namespace {

using synth_detail::Vec2;

bool in_box(const Vec2& p, double x0, double y0, double x1, double y1) {
  return p.x() >= x0 && p.x() <= x1 && p.y() >= y0 && p.y() <= y1;
}

/// Which block letter holds p: 1 = H (x 6-34), 2 = T (38-66), 3 = L (70-94), all y 10-60;
/// 0 = none. Strokes `w` wide.
int letter_at(const Vec2& p, double w) {
  constexpr double bottom = 10, top = 60, middle = 35;
  if (in_box(p, 6, bottom, 6 + w, top) || in_box(p, 34 - w, bottom, 34, top) ||
      in_box(p, 6, middle - w / 2, 34, middle + w / 2)) {
    return 1;
  }
  if (in_box(p, 38, top - w, 66, top) || in_box(p, 52 - w / 2, bottom, 52 + w / 2, top)) return 2;
  if (in_box(p, 70, bottom, 70 + w, top) || in_box(p, 70, bottom, 94, bottom + w)) return 3;
  return 0;
}

}  // namespace

GroovedLetters make_grooved_letters(const GroovedLettersOptions& options) {
  if (options.vertices < 1000) throw InvalidInput("grooved letters: at least 1000 vertices");
  if (!(options.groove_period > 0) || !(options.groove_depth > 0) || !(options.stroke > 0) ||
      !(options.stroke <= 12) || !(options.noise >= 0)) {
    throw InvalidInput(
        "grooved letters: period, depth and stroke must be > 0 (stroke <= 12 mm), noise >= 0");
  }
  GroovedLetters scene;
  scene.mesh = synth_detail::make_patch(options.vertices, options.seed);
  std::mt19937_64 random(options.seed);
  std::normal_distribution<double> noise(0.0, options.noise);
  SceneSpec grooves;
  grooves.texture = TextureKind::Grooves;
  grooves.texture_period = options.groove_period;
  grooves.texture_depth = options.groove_depth;
  scene.letter.resize(scene.mesh.n_vertices());
  for (const Vertex v : scene.mesh.vertices()) {
    Vec3& position = scene.mesh.position(v);
    const Vec2 p = position.head<2>();
    const int letter = letter_at(p, options.stroke);
    scene.letter[v.idx()] = letter;
    position.z() = (letter ? 0.0 : synth_detail::texture_height(grooves, p, options.seed)) +
                   (options.noise > 0 ? noise(random) : 0.0);
  }
  return scene;
}

}  // namespace reliefseg
