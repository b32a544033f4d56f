#include "reliefseg/texture/texture_features.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <optional>

#include "detail/parallel.h"
#include "reliefseg/core/errors.h"
#include "reliefseg/core/geometry.h"
#include "reliefseg/core/topology.h"
#include "reliefseg/texture/ball_statistics.h"

namespace reliefseg {

namespace {

constexpr std::array<const char*, kMeasureCount> kMeasureNames = {"integral",
                                                                  "mean",
                                                                  "variance",
                                                                  "1st-order energy",
                                                                  "1st-order entropy",
                                                                  "2nd-order energy",
                                                                  "2nd-order entropy",
                                                                  "2nd-order contrast",
                                                                  "2nd-order homogeneity"};
constexpr std::array<const char*, kLocalPropertyCount> kPropertyNames = {
    "planarity", "mean curvature", "normal difference"};
constexpr std::array<const char*, 3> kBallNames = {"r/4", "r/2", "r"};

/// The connected components and each one's vertices: the bins and the co-occurrence
/// direction are set per component, so that a vertex's features do not depend on parts of the
/// mesh it is not connected to (a second scan 150 mm away changed the bird's).
struct ComponentVertices {
  Components components;
  std::vector<std::vector<Vertex>> members;

  explicit ComponentVertices(const SurfaceMesh& mesh)
      : components(connected_components(mesh)), members(components.count) {
    for (Vertex v : mesh.vertices()) members[components.vertex_component[v]].push_back(v);
  }
};

/// Bins of each vertex's value: linear between the 1st and 99th percentiles over its component.
std::vector<std::uint8_t> bin_values(const VertexData<double>& values, int bins,
                                     const ComponentVertices& components) {
  std::vector<std::uint8_t> result(values.size(), 0);
  std::vector<double> sorted;
  for (const std::vector<Vertex>& component : components.members) {
    sorted.clear();
    for (Vertex v : component) sorted.push_back(values[v]);
    if (sorted.empty()) continue;
    const std::size_t lo_rank = sorted.size() / 100,
                      hi_rank = sorted.size() - 1 - sorted.size() / 100;
    std::nth_element(sorted.begin(), sorted.begin() + std::ptrdiff_t(lo_rank), sorted.end());
    const double lo = sorted[lo_rank];
    std::nth_element(sorted.begin(), sorted.begin() + std::ptrdiff_t(hi_rank), sorted.end());
    const double hi = sorted[hi_rank];
    if (!(hi > lo)) continue;
    for (Vertex v : component) {
      const double t = (values[v] - lo) / (hi - lo) * bins;
      result[v.idx()] = std::uint8_t(std::clamp(int(std::floor(t)), 0, bins - 1));
    }
  }
  return result;
}

/// Each vertex's co-occurrence partner: the 1-ring neighbour w minimising |(w - v) - d|, with
/// d along its component's bounding-box diagonal (paper 000 §4.1.2), as long as the
/// component's mean edge.
std::vector<Index> partners(const SurfaceMesh& mesh, const ComponentVertices& components) {
  const std::size_t count = components.members.size();
  std::vector<double> length(count, 0);
  std::vector<std::size_t> edges(count, 0);
  const EdgeData<double> lengths = edge_lengths(mesh);
  for (Edge e : mesh.edges()) {
    const Index c = components.components.vertex_component[mesh.from_vertex(mesh.halfedge(e, 0))];
    length[c] += lengths[e];
    ++edges[c];
  }
  std::vector<Index> result(mesh.n_vertices(), kInvalidIndex);
  for (std::size_t c = 0; c < count; ++c) {
    if (edges[c] == 0) continue;
    Eigen::AlignedBox3d box;
    for (Vertex v : components.members[c]) box.extend(mesh.position(v));
    const Vec3 d = box.diagonal().normalized() * (length[c] / double(edges[c]));
    for (Vertex v : components.members[c]) {
      double best = std::numeric_limits<double>::infinity();
      for (Halfedge h : mesh.outgoing_halfedges(v)) {
        const Vertex w = mesh.to_vertex(h);
        const double miss = (mesh.position(w) - mesh.position(v) - d).squaredNorm();
        if (miss < best) best = miss, result[v.idx()] = w.idx();
      }
    }
  }
  return result;
}

/// What to compute: needed[property][ball] is a bit set of measures.
using Needs = std::array<std::array<unsigned, 3>, kLocalPropertyCount>;
using Values = std::array<std::array<std::array<double, kMeasureCount>, 3>, kLocalPropertyCount>;
/// moments[property][batch position]: each property's moments over each batch centre's balls.
using BatchMoments =
    std::array<std::array<BallCollector::Moments, BallCollector::kBatch>, kLocalPropertyCount>;

constexpr unsigned bit(Measure m) {
  return 1U << int(m);
}
constexpr unsigned kMoments = bit(Measure::Mean) | bit(Measure::Variance);
constexpr unsigned kHistograms = ~(bit(Measure::Integral) | kMoments);

/// The measures asked of one property on any ball.
unsigned any_ball(const std::array<unsigned, 3>& needs) {
  return needs[0] | needs[1] | needs[2];
}

class FeatureComputer {
 public:
  /// Prepares only what `features` need: their properties, the bins of those with histogram
  /// measures, the co-occurrence partners if a second-order measure is asked.
  FeatureComputer(const SurfaceMesh& mesh, const TextureFeatureOptions& options, double radius,
                  std::span<const FeatureId> features)
      : mesh_(mesh), options_(options), radius_(radius) {
    for (const FeatureId& f : features) needs_[int(f.property)][f.ball] |= bit(f.measure);
    std::array<bool, kLocalPropertyCount> used{};
    bool pairs = false;
    for (int p = 0; p < kLocalPropertyCount; ++p) {
      const unsigned all = any_ball(needs_[p]);
      used[p] = all != 0;
      lists_ |= (all & ~kMoments) != 0;
      pairs |= (all >> int(Measure::CoEnergy)) != 0;  // the second-order measures come last
    }
    props_ = local_properties(mesh, used);
    std::optional<ComponentVertices> components;
    for (int p = 0; p < kLocalPropertyCount; ++p) {
      if (any_ball(needs_[p]) & kHistograms) {
        if (!components) components.emplace(mesh);
        bins_[p] = bin_values(props_[LocalProperty(p)], options.bins, *components);
      }
    }
    if (pairs) partner_ = partners(mesh, *components);  // second-order measures are histograms
  }

  FeatureMatrix run(std::vector<FeatureId> features, std::vector<Vertex> vertices) const {
    int largest = 0;
    for (const FeatureId& f : features) largest = std::max(largest, f.ball);
    FeatureMatrix result{
        .features = std::move(features), .vertices = std::move(vertices), .radius = radius_};
    result.values.resize(Eigen::Index(result.vertices.size()),
                         Eigen::Index(result.features.size()));
    // Only the largest ball asked for is traversed.
    const double traversal = radius_ * (largest == 2 ? 1.0 : largest == 1 ? 0.5 : 0.25);
    const std::vector<std::vector<std::size_t>> batches = nearby_batches(mesh_, result.vertices);
    const std::int64_t n = std::int64_t(batches.size());
    detail::ParallelErrors errors;
#pragma omp parallel
    {
      std::optional<BallCollector> collector;
      std::vector<BallHistograms> histograms;
      errors.run([&] {
        collector.emplace(mesh_, options_.neighbourhood, traversal);
        histograms.assign(kLocalPropertyCount, BallHistograms(options_.bins));
      });
      BatchMoments moments{};
      Values values{};
      std::vector<Vertex> centres;
#pragma omp for schedule(dynamic, 16)
      for (std::int64_t b = 0; b < n; ++b) {
        errors.run([&] {
          const std::vector<std::size_t>& batch = batches[std::size_t(b)];
          centres.clear();
          for (std::size_t row : batch) centres.push_back(result.vertices[row]);
          collector->collect(centres);
          const std::span<const Balls> balls =
              lists_ ? collector->balls() : std::span<const Balls>();
          for (int p = 0; p < kLocalPropertyCount; ++p)
            if (any_ball(needs_[p]) & kMoments)
              collector->moments(props_[LocalProperty(p)],
                                 (any_ball(needs_[p]) & bit(Measure::Variance)) != 0, moments[p]);
          for (std::size_t i = 0; i < batch.size(); ++i) {
            evaluate(centres[i], lists_ ? &balls[i] : nullptr, moments, i, 2 - largest, histograms,
                     values);
            for (std::size_t c = 0; c < result.features.size(); ++c) {
              const FeatureId& f = result.features[c];
              result.values(Eigen::Index(batch[i]), Eigen::Index(c)) =
                  values[int(f.property)][f.ball][int(f.measure)];
            }
          }
        });
      }
    }
    errors.rethrow();
    return result;
  }

 private:
  /// Fills values[property][ball][measure] for what needs_ asks of batch centre `i`, the
  /// histograms growing with the balls in one pass. The collector's balls are r / 2^shift
  /// times smaller than the features' (it traversed only the largest ball asked for), so
  /// feature ball k is the collector's ball k + shift. `balls` is null when no measure needs
  /// the lists.
  void evaluate(Vertex v, const Balls* balls, const BatchMoments& moments, std::size_t i, int shift,
                std::vector<BallHistograms>& histograms, Values& values) const {
    std::array<bool, kLocalPropertyCount> binned{};
    for (int p = 0; p < kLocalPropertyCount; ++p) {
      binned[p] = !bins_[p].empty();
      if (binned[p]) histograms[std::size_t(p)].reset();
    }
    std::size_t next = 0;
    for (int ball = 0; ball + shift < 3; ++ball) {
      const std::size_t k = std::size_t(ball + shift);
      const std::size_t end = balls ? balls->end[k] : 0;
      for (; next < end; ++next) {
        const Index w = balls->vertices[next].idx();
        const Index partner = partner_.empty() ? kInvalidIndex : partner_[w];
        for (int p = 0; p < kLocalPropertyCount; ++p) {
          if (binned[p])
            histograms[std::size_t(p)].add(bins_[p][w],
                                           partner != kInvalidIndex ? bins_[p][partner] : -1);
        }
      }
      const std::span<const Vertex> members =
          balls ? std::span<const Vertex>(balls->vertices.data() + 1, end > 0 ? end - 1 : 0)
                : std::span<const Vertex>();
      for (int p = 0; p < kLocalPropertyCount; ++p) {
        const unsigned wanted = needs_[p][ball];
        for (int m = 0; m < kMeasureCount; ++m) {
          if (!(wanted & bit(Measure(m)))) continue;
          switch (Measure(m)) {
            case Measure::Integral:
              values[p][ball][m] = integral(LocalProperty(p), v, members);
              break;
            case Measure::Mean:
              values[p][ball][m] = moments[p][i][k].mean();
              break;
            case Measure::Variance:
              values[p][ball][m] = moments[p][i][k].variance();
              break;
            default:
              values[p][ball][m] = histograms[std::size_t(p)].value(Measure(m));
          }
        }
      }
    }
  }

  double integral(LocalProperty p, Vertex v, std::span<const Vertex> members) const {
    switch (p) {
      case LocalProperty::Planarity:
        return planarity(mesh_, props_.normals, v, members);
      case LocalProperty::MeanCurvature:
        return mean_curvature(mesh_, props_.normals, v, members);
      case LocalProperty::NormalDifference:
        return normal_difference(props_.normals, v, members);
    }
    return 0;
  }

  const SurfaceMesh& mesh_;
  const TextureFeatureOptions& options_;
  double radius_;
  Needs needs_{};
  bool lists_ = false;  // whether any measure asked needs the balls' vertex lists
  LocalProperties props_;
  std::array<std::vector<std::uint8_t>, kLocalPropertyCount> bins_;  // empty: no histograms
  std::vector<Index> partner_;
};

}  // namespace

FeatureId FeatureId::from_index(int index) {
  if (index < 0 || index >= kFeatureCount)
    throw InvalidInput(fmt::format("feature id {} out of range 0-80", index));
  return {Measure(index / 9), LocalProperty(index % 9 / 3), index % 3};
}

std::string FeatureId::name() const {
  return fmt::format("F_{}{}", int(measure) + 1, 3 * int(property) + ball + 1);
}

std::string FeatureId::description() const {
  return fmt::format("{} of {}, ball {}", kMeasureNames[std::size_t(measure)],
                     kPropertyNames[std::size_t(property)], kBallNames[std::size_t(ball)]);
}

std::vector<FeatureId> all_features() {
  std::vector<FeatureId> result;
  for (int i = 0; i < kFeatureCount; ++i) result.push_back(FeatureId::from_index(i));
  return result;
}

std::vector<FeatureId> parse_features(std::string_view list) {
  if (list == "all") return all_features();
  std::vector<FeatureId> result;
  while (!list.empty()) {
    const std::size_t comma = list.find(',');
    const std::string_view item = list.substr(0, comma);
    list = comma == std::string_view::npos ? std::string_view() : list.substr(comma + 1);
    int value = -1;
    if (item.size() == 4 && item.substr(0, 2) == "F_" && item[2] >= '1' && item[2] <= '9' &&
        item[3] >= '1' && item[3] <= '9') {
      value = 9 * (item[2] - '1') + (item[3] - '1');
    } else {
      const auto [end, ec] = std::from_chars(item.data(), item.data() + item.size(), value);
      if (ec != std::errc() || end != item.data() + item.size()) value = -1;
    }
    if (value < 0 || value >= kFeatureCount) {
      throw InvalidInput(
          fmt::format("feature '{}' is neither an id 0-80 nor a name F_11-F_99", item));
    }
    result.push_back(FeatureId::from_index(value));
  }
  if (result.empty()) throw InvalidInput("no feature given");
  return result;
}

double default_texture_radius(const SurfaceMesh& mesh, std::span<const Vertex> near) {
  return kDefaultRadiusEdges * mean_edge_length(mesh, near);
}

FeatureMatrix texture_features(const SurfaceMesh& mesh, const TextureFeatureOptions& options) {
  std::vector<Vertex> every;
  every.reserve(mesh.n_vertices());
  for (Vertex v : mesh.vertices()) every.push_back(v);
  return texture_features(mesh, options, every);
}

FeatureMatrix texture_features(const SurfaceMesh& mesh, const TextureFeatureOptions& options,
                               std::span<const Vertex> at) {
  if (mesh.n_faces() == 0) throw InvalidInput("texture features of a mesh without faces");
  if (options.bins < 2 || options.bins > 256)
    throw InvalidInput(fmt::format("bins must be 2-256, got {}", options.bins));
  if (options.radius < 0 || !std::isfinite(options.radius)) {
    throw InvalidInput(fmt::format("radius must be positive, got {}", options.radius));
  }
  for (Vertex v : at) {
    if (!v.is_valid() || v.idx() >= mesh.n_vertices()) {
      throw InvalidInput(
          fmt::format("vertex {} out of range (the mesh has {})", v.idx(), mesh.n_vertices()));
    }
  }
  // The default from the edges of the parts holding the vertices asked for.
  const double radius = options.radius > 0 ? options.radius : default_texture_radius(mesh, at);
  // The smallest ball's radius is r/4, and the balls compare squared distances.
  if (!(0.0625 * radius * radius > 0) || !std::isfinite(radius * radius)) {
    throw InvalidInput(
        options.radius > 0
            ? fmt::format("radius {:g} cannot be measured: its square is not a finite positive "
                          "number",
                          radius)
            : fmt::format("the default radius (8 mean edge lengths) is {:g}: the mesh's edges "
                          "have no measurable length",
                          radius));
  }
  std::vector<Vertex> vertices(at.begin(), at.end());
  std::vector<FeatureId> features = options.features.empty() ? all_features() : options.features;
  const FeatureComputer computer(mesh, options, radius, features);
  return computer.run(std::move(features), std::move(vertices));
}

}  // namespace reliefseg
