#include "reliefseg/snake/pinch_split.h"

#include <fmt/format.h>

#include <algorithm>

#include "reliefseg/core/errors.h"

namespace reliefseg {

namespace {

constexpr std::size_t kMinPart = 6;  ///< snaxels in each part of a split
constexpr std::size_t kTries = 8;    ///< pinches tried per curve, nearest first

struct Pinch {
  std::size_t a, b;  ///< a snaxel on each strand, a < b
  double distance;
};

class Splitter {
 public:
  Splitter(const SnakeCurve& curve, const SurfaceMesh& mesh, const VertexData<Vec3>& normals,
           double gap)
      : curve_(curve),
        n_(curve.size()),
        gap_(gap),
        frames_(snaxel_frames(curve, mesh, normals, SnakeSide::Enclosed)) {}

  /// The pinches, nearest first: pairs of snaxels at least kMinPart apart along the curve,
  /// within the gap, facing each other, with background between them.
  std::vector<Pinch> pinches(const std::function<bool(const Vec3&)>& background) const {
    std::vector<Pinch> out;
    for (std::size_t a = 0; a < n_; ++a) {
      for (std::size_t b = a + kMinPart; b + kMinPart <= a + n_ && b < n_; ++b) {
        const Vec3 ab = curve_.position(b) - curve_.position(a);
        const double d = ab.norm();
        if (d < gap_ && ab.dot(frames_[a].inward) > 0 && ab.dot(frames_[b].inward) < 0 &&
            background(0.5 * (curve_.position(a) + curve_.position(b)))) {
          out.push_back({a, b, d});
        }
      }
    }
    std::sort(out.begin(), out.end(),
              [](const Pinch& x, const Pinch& y) { return x.distance < y.distance; });
    return out;
  }

  /// The two parts of the curve either side of the double strand through `pinch`: the strand
  /// followed both ways while its sides stay within the gap.
  std::pair<SnakeCurve, SnakeCurve> parts(const Pinch& pinch) const {
    // Forward: a runs ahead along the curve, b back; backward the opposite.
    std::size_t a1 = pinch.a, b1 = pinch.b, a0 = pinch.a, b0 = pinch.b;
    while (follow(a1, b1, +1)) {
    }
    while (follow(a0, b0, -1)) {
    }
    return {span(a1, b1), span(b0, a0)};
  }

 private:
  std::size_t ahead(std::size_t from, std::size_t to) const { return (to + n_ - from) % n_; }
  /// The next snaxel forward (direction > 0) or back.
  std::size_t step(std::size_t i, int direction) const {
    return direction > 0 ? (i + 1) % n_ : (i + n_ - 1) % n_;
  }

  /// Moves (a, b) one snaxel along the strand (a by `direction`, b the other way, or only
  /// one of them where the two sides are sampled apart) while the sides stay within the gap
  /// and both parts keep kMinPart snaxels.
  bool follow(std::size_t& a, std::size_t& b, int direction) const {
    const std::size_t na = step(a, direction), nb = step(b, -direction);
    std::size_t best_a = a, best_b = b;
    double best = gap_;
    for (const auto& [x, y] : {std::pair{na, nb}, std::pair{na, b}, std::pair{a, nb}}) {
      const double d = (curve_.position(x) - curve_.position(y)).norm();
      if (d < best) best = d, best_a = x, best_b = y;
    }
    if (best_a == a && best_b == b) return false;
    // The part between the strands, forward from a to b (or from b to a going backward).
    const std::size_t inner = direction > 0 ? ahead(best_a, best_b) : ahead(best_b, best_a);
    if (inner + 1 < kMinPart) return false;
    a = best_a, b = best_b;
    return true;
  }

  /// Snaxels from..to forward, closed.
  SnakeCurve span(std::size_t from, std::size_t to) const {
    SnakeCurve part{.closed = true};
    for (std::size_t i = from;; i = (i + 1) % n_) {
      part.snaxels.push_back(curve_.snaxels[i]);
      if (i == to) break;
    }
    return part;
  }

  const SnakeCurve& curve_;
  std::size_t n_;
  double gap_;
  std::vector<SnaxelFrame> frames_;
};

}  // namespace

std::vector<SnakeCurve> split_pinches(const SnakeCurve& curve, const SurfaceMesh& mesh,
                                      const VertexData<Vec3>& vertex_normals, double gap,
                                      const std::function<bool(const Vec3&)>& background,
                                      const std::function<bool(const SnakeCurve&)>& keep) {
  if (!curve.closed) throw InvalidInput("only a closed snake can pinch itself");
  if (!(gap > 0)) throw InvalidInput(fmt::format("pinch gap {} is not positive", gap));
  std::vector<SnakeCurve> done, todo{curve};
  while (!todo.empty()) {
    SnakeCurve c = std::move(todo.back());
    todo.pop_back();
    bool split = false;
    if (c.size() >= 2 * kMinPart) {
      const Splitter splitter(c, mesh, vertex_normals, gap);
      const std::vector<Pinch> pinches = splitter.pinches(background);
      for (std::size_t t = 0; t < std::min(kTries, pinches.size()) && !split; ++t) {
        auto [first, second] = splitter.parts(pinches[t]);
        if (first.size() < kMinPart || second.size() < kMinPart) continue;
        if (!keep(first) || !keep(second)) continue;
        todo.push_back(std::move(first));
        todo.push_back(std::move(second));
        split = true;
      }
    }
    if (!split) done.push_back(std::move(c));
  }
  return done;
}

}  // namespace reliefseg
