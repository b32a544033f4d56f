#include "reliefseg/relief/relief_extraction.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "relief_detail.h"
#include "reliefseg/core/dijkstra.h"
#include "reliefseg/core/errors.h"
#include "reliefseg/core/topology.h"
#include "reliefseg/relief/contour_region.h"
#include "reliefseg/relief/marked_regions.h"
#include "reliefseg/relief/relief_height.h"

namespace reliefseg {

namespace {

void progress(const ExtractionOptions& options, std::string_view stage) {
  if (options.progress) options.progress(stage);
}

/// The fewest vertices of a classified relief region that a contour marks, and of classified
/// relief that counts as left out: those of a disc of radius r, and at least 20.
std::size_t disc_vertices(const SurfaceContext& at, double r) {
  const double vertex_area = std::sqrt(3.0) / 2 * at.edge * at.edge;  // two faces a vertex
  return std::max<std::size_t>(20, std::size_t(std::numbers::pi * r * r / vertex_area));
}

/// The relief spots, and for each closed contour round a relief with no relief spot inside, a
/// vertex of each region classified relief that it encloses at least disc_vertices of: a user
/// draws a contour round each relief and need not click a
/// spot on each. Smaller regions inside are the classifier's specks; round a relief with a spot,
/// the spot alone marks it, as in classify_relief.
std::vector<Vertex> relief_marks(const SurfaceContext& at, std::span<const Curve> curves,
                                 std::span<const int> raw, const SpotVertices& spots, double r) {
  std::vector<Vertex> marks = spots.relief;
  std::vector<Curve> closed;
  std::copy_if(curves.begin(), curves.end(), std::back_inserter(closed),
               [](const Curve& c) { return c.closed; });
  if (closed.empty()) return marks;
  const std::size_t smallest = disc_vertices(at, r);
  std::optional<Regions> regions;  // found for the first contour without a spot
  for (const Contour& contour : initial_contours(at, closed, 2 * at.edge, nullptr)) {
    if (contour.side != SnakeSide::Enclosed) continue;
    const std::span<const Contour> one(&contour, 1);
    const std::vector<double> at_spots = signed_contour_distance(at.mesh, one, spots.relief);
    if (std::any_of(at_spots.begin(), at_spots.end(), [](double d) { return d >= 0; })) continue;
    if (!regions) regions = label_regions(at.mesh, raw);
    const std::vector<int> inside = contour_region(at.mesh, one);
    std::vector<std::size_t> count(regions->count, 0);
    for (Vertex v : at.mesh.vertices()) {
      if (inside[v.idx()] && raw[v.idx()] && ++count[regions->vertex_region[v]] == smallest) {
        marks.push_back(v);
      }
    }
  }
  return marks;
}

void classify_and_trace(const SurfaceContext& at, const SpotVertices& spots,
                        std::span<const Curve> contours, const ExtractionOptions& options,
                        ReliefExtraction& result) {
  result.method = ExtractionMethod::Classify;
  ClassificationOptions classification = options.classification;
  classification.texture.radius = options.boundary.texture_radius;
  classification.progress = options.progress;
  // The marked-region filter runs here, where the contours can mark reliefs too.
  const bool marked = classification.regions == RegionFilter::Marked;
  classification.regions = RegionFilter::None;
  result.classification = classify_relief(at.mesh, spots, classification);
  if (marked) {
    ReliefClassification& c = *result.classification;
    c.labels = keep_marked_regions(at.mesh, c.labels,
                                   relief_marks(at, contours, c.labels, spots, c.radius),
                                   classification.region_gap * c.radius);
  }
  progress(options, "moving the snakes");
  BoundaryOptions boundary = options.boundary;
  boundary.texture_radius = result.classification->radius;
  ClassifiedBoundary traced = trace_classified_boundary(at, result.classification->labels, contours,
                                                        boundary, options.classified);
  result.boundary = std::move(traced.boundary);
  result.failure = std::move(traced.failure);
}

/// Regions of either side with fewer vertices than this are specks of a contour's wiggle (a
/// vertex just across it): they join the side around them, so the cut leaves no crumbs.
constexpr std::size_t kSpeckVertices = 10;

/// Moves the vertices of every speck to the other side of the zero set; returns how many.
/// A region with no other around it (a small loose component) is no speck.
std::size_t absorb_specks(const SurfaceMesh& mesh, VertexData<double>& distance) {
  std::vector<int> side(mesh.n_vertices());
  for (Vertex v : mesh.vertices()) side[v.idx()] = distance[v] >= 0;
  const Regions regions = label_regions(mesh, side);
  std::vector<std::size_t> size(regions.count, 0);
  for (Vertex v : mesh.vertices()) ++size[regions.vertex_region[v]];
  std::vector<char> surrounded(regions.count, 0);
  for (Halfedge h : mesh.halfedges()) {
    const Index from = regions.vertex_region[mesh.from_vertex(h)];
    if (from != regions.vertex_region[mesh.to_vertex(h)]) surrounded[from] = 1;
  }
  std::size_t moved = 0;
  for (Vertex v : mesh.vertices()) {
    const Index region = regions.vertex_region[v];
    if (size[region] >= kSpeckVertices || !surrounded[region]) continue;
    distance[v] = side[v.idx()] ? -std::max(std::abs(distance[v]), 1e-12) : std::abs(distance[v]);
    ++moved;
  }
  return moved;
}

/// The relief region some contours bound, specks absorbed, and its connected parts.
struct Region {
  VertexData<double> distance;  ///< signed contour distance, specks moved across zero
  std::vector<int> labels;      ///< 1 where the distance is not negative
  std::size_t specks = 0, parts = 0;
};

Region region_of(const SurfaceMesh& mesh, std::span<const Contour> contours) {
  Region r{.distance = signed_contour_distance(mesh, contours)};
  r.specks = absorb_specks(mesh, r.distance);
  r.labels.resize(mesh.n_vertices());
  for (Vertex v : mesh.vertices()) r.labels[v.idx()] = r.distance[v] >= 0;  // as the cut
  const Regions regions = label_regions(mesh, r.labels);
  std::vector<char> seen(regions.count, 0);
  for (Vertex v : mesh.vertices()) {
    if (r.labels[v.idx()] && !seen[regions.vertex_region[v]]) {
      seen[regions.vertex_region[v]] = 1;
      ++r.parts;
    }
  }
  return r;
}

/// One part per closed contour around a relief (not those in its holes), or one between open
/// contours.
std::size_t expected_parts(std::span<const Contour> contours) {
  return std::max<std::size_t>(
      1, std::size_t(std::count_if(contours.begin(), contours.end(), [](const Contour& c) {
        return c.side == SnakeSide::Enclosed;
      })));
}

/// The region the final contours bound. \throw InvalidInput if it is empty or everything.
Region final_region(const SurfaceMesh& mesh, const ReliefExtraction& result) {
  Region region = region_of(mesh, result.boundary.final);
  const std::size_t inside = std::size_t(std::count(region.labels.begin(), region.labels.end(), 1));
  if (inside == 0) {
    throw InvalidInput(
        "the contours collapsed: they enclose no vertex (start them around the "
        "relief, on the background)");
  }
  if (inside == mesh.n_vertices()) {
    throw InvalidInput("the contours enclose the whole mesh: no background is left");
  }
  return region;
}

/// A contour that lost its relief: the region has fewer parts than contours round reliefs.
std::optional<Failure> missing_parts(const Region& region, const ReliefExtraction& result) {
  const std::size_t expected = expected_parts(result.boundary.final);
  if (region.parts >= expected) return std::nullopt;
  return Failure{FailureReason::MissingParts,
                 fmt::format("the relief region has {} connected parts, fewer than the {} "
                             "contours round reliefs: a contour lost its relief{}",
                             region.parts, expected,
                             result.method == ExtractionMethod::Classify
                                 ? " (a relief spot on each relief may help)"
                                 : "")};
}

/// How far across the classification approach's final contours, in h, the relief's step is
/// looked for: a wall of 30 degrees is 1.7 h wide, and the foot may lie an h off.
constexpr double kStepWindow = 3;

/// The classification approach's final contours checked as the smoothing approach checks its
/// own: a step of the relief across them all along (BoundaryOptions::max_stepless), measured
/// within 2 r as the height estimate is, but at most kStepWindow h: the classifier's halo
/// reaches up to about r beyond the relief, and a contour left on its edge would otherwise see
/// the step from there (on the random family, results of kappa 0.74-0.92 with exit 0).
std::optional<Failure> check_classified(const SurfaceContext& at, const ReliefExtraction& result,
                                        std::span<const int> region,
                                        const ExtractionOptions& options) {
  try {
    const double r = result.classification->radius, h = result.boundary.relief_height;
    const double window = h > 0 ? std::min(2 * r, kStepWindow * h) : 2 * r;
    const ReliefStep step = estimate_relief_step(at, result.boundary.final, region, window);
    // A region below the background, by however little, is tried on the surface's other
    // side (extract_relief), whose own checks decide: on the proxy of the 300k-vertex bird
    // scene with its faces reversed the region lay 1.05 below against an h of 2.18, and the
    // other side gave the relief (slow test ProxyExtraction).
    if (h > 0 && step.height >= 0 && step.height < 0.5 * h) {
      return Failure{FailureReason::NoStep,
                     fmt::format("the region lies {:.3g} above the background beside it, against "
                                 "a relief height of {:.3g}: the final contours bound no relief",
                                 step.height, h)};
    }
    if (!(step.height > 0)) {
      return Failure{FailureReason::NotRaised,
                     fmt::format("the region lies {:.3g} below the background beside it (relief "
                                 "height {:.3g}), on the side the faces' normals point to",
                                 -step.height, h)};
    }
    return check_step_along(step, options.boundary.max_stepless);
  } catch (const InvalidInput&) {  // no snaxel sees both sides
    return Failure{FailureReason::NoReliefBeside, "the final contours have no relief beside them"};
  }
}

/// How far outside the final contours, in r, classified relief counts as left out: beyond the
/// band of about r / 2 where the classifier errs along the relief's boundary.
constexpr double kLeftOutDepth = 1.5;

/// Relief the (marked) classification found that the final region leaves out: at least
/// disc_vertices classified relief more than kLeftOutDepth r outside the final contours, most
/// often a lobe the snake did not follow past a narrow neck. Vertices within r of the mesh's
/// border do not count: their balls are cut by the border, so their features describe half a
/// neighbourhood, unlike any training spot's (on band-grooves at 60k vertices, 960 of the 981
/// vertices classified relief outside the band lay there).
std::optional<Failure> check_left_out(const SurfaceContext& at, const ReliefExtraction& result,
                                      const Region& region) {
  const ReliefClassification& c = *result.classification;
  std::vector<Vertex> border;
  for (Vertex v : at.mesh.vertices()) {
    if (at.mesh.is_boundary(v)) border.push_back(v);
  }
  std::vector<char> cut_ball(at.mesh.n_vertices(), 0);
  BoundedDijkstra from_border(at.mesh);
  for (const Reached& near : from_border.run(border, c.radius)) {
    cut_ball[near.vertex.idx()] = 1;
  }
  std::size_t left_out = 0;
  for (Vertex v : at.mesh.vertices()) {
    left_out +=
        c.labels[v.idx()] && !cut_ball[v.idx()] && region.distance[v] < -kLeftOutDepth * c.radius;
  }
  if (left_out < disc_vertices(at, c.radius)) return std::nullopt;
  return Failure{FailureReason::ReliefLeftOut,
                 fmt::format("{} vertices classified relief lie more than {} r outside the final "
                             "contours: the snake left part of the relief out (or the "
                             "classification is wrong there)",
                             left_out, kLeftOutDepth)};
}

/// The training spots a region contradicts: a connected group of relief spot vertices mostly
/// outside it, or of background spot vertices mostly inside. The spots are the user's word on
/// which side is which (a single open contour across a band took the background beyond the
/// band's far edge as relief, kappa 0.33); a spot that straddles the boundary passes.
std::optional<Failure> check_spots(const SurfaceMesh& mesh, const SpotVertices& spots,
                                   std::span<const int> region) {
  for (const auto& [vertices, relief] : {std::pair{&spots.relief, 1}, {&spots.background, 0}}) {
    std::vector<int> marked(mesh.n_vertices(), 0);
    for (Vertex v : *vertices) marked[v.idx()] = 1;
    const Regions groups = label_regions(mesh, marked);
    std::vector<std::size_t> size(groups.count, 0), across(groups.count, 0);
    for (Vertex v : mesh.vertices()) {
      if (!marked[v.idx()]) continue;
      ++size[groups.vertex_region[v]];
      across[groups.vertex_region[v]] += region[v.idx()] != relief;
    }
    std::size_t spots_across = 0, all = 0;
    for (Index g = 0; g < groups.count; ++g) {
      if (size[g] == 0) continue;  // a region of unmarked vertices
      ++all;
      spots_across += 2 * across[g] > size[g];
    }
    if (spots_across > 0) {
      return Failure{
          FailureReason::SpotsContradict,
          fmt::format("{} of the {} {} spots lie mostly {} the relief region: the contours do "
                      "not bound the relief the spots mark",
                      spots_across, all, relief ? "relief" : "background",
                      relief ? "outside" : "inside")};
    }
  }
  return std::nullopt;
}

/// The final contours nest otherwise than their sides say (misnested_contour), those of
/// collapsed holes left out (a sliver's pseudo-normals can put a far point inside it): most
/// often a contour round a relief the classification labelled background shrank past its
/// hole's contour (on a random scene, a wedge of background out to the patch's edge was
/// relief, kappa 0.40 with exit 0).
std::optional<Failure> check_nesting(const SurfaceContext& at, std::span<const Contour> contours,
                                     std::span<const std::size_t> collapsed) {
  std::vector<Contour> kept;
  for (std::size_t k = 0; k < contours.size(); ++k) {
    if (std::find(collapsed.begin(), collapsed.end(), k) == collapsed.end()) {
      kept.push_back(contours[k]);
    }
  }
  const std::optional<std::size_t> k = misnested_contour(at, kept);
  if (!k) return std::nullopt;
  return Failure{FailureReason::HoleOutside,
                 kept[*k].side == SnakeSide::Outside
                     ? "a hole's contour no longer lies inside the contour round its relief: that "
                       "contour shrank past it (the relief lost)"
                     : "a contour round a relief lies inside another: the contours do not nest "
                       "as they were drawn"};
}

/// The region's boundary runs farther than h from every contour for more than 5 h
/// (boundary_off_contours): nothing drew it, most often a band's open contours read on
/// contradicting sides (one with the relief towards the other and one away from it), or an open
/// contour that shrank to a stub. Chosen on training seeds: bands by smoothing without spots
/// (38 scenes of seeds 81-400 at 14k and 57k vertices), 15-48 h on six of the seven wrong
/// results (kappa 0.23-0.68; the seventh has both contours on the wrong side, which agree), at
/// most 0.24 h on the 48 right ones; 2.4 h on a right result with a folded closed contour (seed
/// 25 at 57k by classification, kappa 0.978).
std::optional<Failure> check_sides(const SurfaceMesh& mesh, const Region& region, double h) {
  const double off = boundary_off_contours(mesh, region.distance, h);
  if (off <= 5 * h) return std::nullopt;
  return Failure{FailureReason::SidesDisagree,
                 fmt::format("the relief region's boundary runs {:.3g} away from every contour "
                             "(farther than h = {:.3g}): the contours' sides contradict each "
                             "other (of two open contours, one has the relief towards the other "
                             "and one away), or an open contour shrank short of the border",
                             off, h)};
}

/// The cut along the final contours, and what the region they bound counts.
void cut_out(const SurfaceMesh& mesh, Region region, ReliefExtraction& result) {
  result.speck_vertices = region.specks;
  result.relief_components = region.parts;
  result.expected_components = expected_parts(result.boundary.final);
  result.labels = std::move(region.labels);
  result.cut = cut_along_zero_set(mesh, region.distance);
}

/// One attempt on `mesh`, the input or the input with its faces reversed; the cut is of
/// `input`, by the region's signed distance (the same vertices either way).
ReliefExtraction extract_on(const SurfaceMesh& mesh, const SurfaceMesh& input,
                            const std::optional<SpotVertices>& spots,
                            std::span<const Curve> contours, const ExtractionOptions& options) {
  ReliefExtraction result;
  const SurfaceContext at(mesh, contours);
  check_boundary_inputs(at, contours, options.boundary);
  if (options.method == ExtractionMethod::Classify) {
    if (!spots) throw InvalidInput("the classification approach needs training spots");
    classify_and_trace(at, *spots, contours, options, result);
  } else {
    progress(options, "smoothing and moving the snakes");
    result.method = ExtractionMethod::Smooth;
    result.smoothing = trace_smoothed_boundary(at, contours, options.boundary, options.smoothed);
    result.boundary = result.smoothing->boundary;
    const std::optional<Failure>& failure = result.smoothing->failure;
    const bool auto_fallback = options.method == ExtractionMethod::Auto && spots;
    if (failure && auto_fallback) {
      result.fallback = failure;
      classify_and_trace(at, *spots, contours, options, result);
    } else if (failure) {
      result.failure = failure;
      if (options.method == ExtractionMethod::Auto) {
        result.failure->message += " (no training spots to fall back on classification)";
      }
      return result;
    } else if (auto_fallback) {
      // A region in more parts than the contours round it is most often smoothing's snake
      // caught in what is left of the texture, on its way from a contour far from the relief,
      // and run over the relief or pinched into strands (docs/smoothing.md). Counted on the
      // optimised contours: the move out to the foot can join a strand to the rest.
      // Fewer parts: a contour lost its relief.
      const Region optimised = region_of(mesh, result.boundary.optimised);
      const std::size_t expected = expected_parts(result.boundary.optimised);
      if (optimised.parts != expected) {
        result.fallback = Failure{
            optimised.parts > expected ? FailureReason::TooManyParts : FailureReason::MissingParts,
            fmt::format("the relief region has {} connected parts, {} expected", optimised.parts,
                        expected)};
      } else {
        result.fallback = check_spots(mesh, *spots, optimised.labels);
        if (!result.fallback) {
          result.fallback = check_sides(mesh, optimised, result.boundary.relief_height);
        }
      }
      if (result.fallback) classify_and_trace(at, *spots, contours, options, result);
    }
  }
  if (result.failure) return result;  // the classification approach refused its contours
  progress(options, "cutting the relief out");
  const auto start = detail::Clock::now();
  Region region = final_region(mesh, result);
  result.failure = missing_parts(region, result);
  if (result.failure) return result;
  const bool classified = result.method == ExtractionMethod::Classify;
  if (classified) result.failure = check_left_out(at, result, region);
  if (!result.failure && spots) result.failure = check_spots(mesh, *spots, region.labels);
  if (!result.failure && classified) {
    result.failure = check_classified(at, result, region.labels, options);
  }
  result.collapsed_holes = collapsed_holes(at, result.boundary.final);
  if (!result.failure) {
    result.failure = check_nesting(at, result.boundary.final, result.collapsed_holes);
  }
  // Last: on the reversed surface's first try, an earlier check says that the relief stands
  // the other way (NotRaised), which tries the other side.
  if (!result.failure) result.failure = check_sides(mesh, region, result.boundary.relief_height);
  if (result.failure) return result;
  cut_out(input, std::move(region), result);
  result.region_seconds = detail::seconds_since(start);
  return result;
}

}  // namespace

void cut_relief_out(const SurfaceMesh& mesh, ReliefExtraction& result) {
  const auto start = detail::Clock::now();
  result.labels.clear();
  result.cut = {};
  // Found on the reversed surface, the contours' sides are those of its normals.
  const std::optional<SurfaceMesh> reversed =
      result.against_normals ? std::optional(reverse_orientation(mesh)) : std::nullopt;
  Region region = final_region(reversed ? *reversed : mesh, result);
  result.failure = missing_parts(region, result);
  if (result.failure) return;
  cut_out(mesh, std::move(region), result);
  result.region_seconds = detail::seconds_since(start);
}

ReliefExtraction extract_relief(const SurfaceMesh& mesh, const std::optional<SpotVertices>& spots,
                                std::span<const Curve> contours, const ExtractionOptions& options) {
  ReliefExtraction result = extract_on(mesh, mesh, spots, contours, options);
  const std::optional<Failure>& failure = result.failure;
  if (!failure ||
      (failure->reason != FailureReason::NotRaised && failure->reason != FailureReason::NoStep)) {
    return result;
  }
  // The region lies below the background on the side the faces' normals point to, or the
  // smoothed contours lie on no concave step (the only kind it counts): an engraving, or a
  // scan whose faces point inwards. On the surface with its faces reversed the relief stands
  // raised.
  progress(options, "trying the other side of the surface");
  const SurfaceMesh reversed = reverse_orientation(mesh);
  ReliefExtraction other;
  try {
    other = extract_on(reversed, mesh, spots, contours, options);
  } catch (const InvalidInput&) {  // the contours do not suit the other side either
    return result;
  }
  if (other.failure) return result;  // neither side gives a relief: the first side's failure
  other.against_normals = true;
  if (other.smoothing) other.smoothing->smoothed = reverse_orientation(other.smoothing->smoothed);
  return other;
}

}  // namespace reliefseg
