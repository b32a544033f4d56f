#include "reliefseg/parts/kmeans_segmentation.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <random>
#include <vector>

#include "detail/parallel.h"
#include "reliefseg/core/errors.h"

namespace reliefseg {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// The target's faces renumbered 0 .. n-1 with the graph's lengths between them.
struct LocalGraph {
  std::vector<Index> neighbours;  // 3 per face, kInvalidIndex where the target ends
  std::vector<double> lengths;
  std::vector<Index> local;  // per graph face, its local id (kInvalidIndex outside)
  std::size_t size() const { return neighbours.size() / 3; }
};

LocalGraph local_graph(const FaceGraph& graph, std::span<const Index> target) {
  LocalGraph g;
  std::vector<Index>& local = g.local;
  local.assign(graph.n_faces(), kInvalidIndex);
  for (std::size_t i = 0; i < target.size(); ++i) {
    if (target[i] >= graph.n_faces())
      throw InvalidInput("k-means: a target face is not in the graph");
    if (local[target[i]] != kInvalidIndex) throw InvalidInput("k-means: a target face is repeated");
    local[target[i]] = Index(i);
  }
  g.neighbours.assign(3 * target.size(), kInvalidIndex);
  g.lengths.assign(3 * target.size(), 0);
  for (std::size_t i = 0; i < target.size(); ++i) {
    for (int j = 0; j < 3; ++j) {
      const Index n = graph.neighbours[3 * target[i] + j];
      if (n == kInvalidIndex || local[n] == kInvalidIndex) continue;
      g.neighbours[3 * i + j] = local[n];
      g.lengths[3 * i + j] = graph.lengths[3 * target[i] + j];
    }
  }
  return g;
}

/// Dijkstra on the local graph; the workspace is reused, so one instance per thread.
class Dijkstra {
 public:
  explicit Dijkstra(const LocalGraph& g)
      : g_(g), distance_(g.size(), kInf), origin_(g.size(), -1) {}

  /// Distances from the sources (each labelled by its position in `sources`) over the faces
  /// `allowed` accepts; when `settle` > 0, stops once that many faces are settled.
  template <class Allowed>
  void run(std::span<const Index> sources, Allowed allowed, std::size_t settle = 0) {
    std::fill(distance_.begin(), distance_.end(), kInf);
    std::fill(origin_.begin(), origin_.end(), -1);
    Heap heap;
    for (std::size_t s = 0; s < sources.size(); ++s) {
      distance_[sources[s]] = 0;
      origin_[sources[s]] = int(s);
      heap.push({0.0, sources[s]});
    }
    std::size_t settled = 0;
    while (!heap.empty()) {
      const auto [d, f] = heap.top();
      heap.pop();
      if (d > distance_[f]) continue;
      if (settle > 0 && ++settled >= settle) break;
      for (int j = 0; j < 3; ++j) {
        const Index n = g_.neighbours[3 * f + j];
        if (n == kInvalidIndex || !allowed(n)) continue;
        const double nd = d + g_.lengths[3 * f + j];
        if (nd < distance_[n]) {
          distance_[n] = nd;
          origin_[n] = origin_[f];
          heap.push({nd, n});
        }
      }
    }
  }
  const std::vector<double>& distance() const { return distance_; }
  const std::vector<int>& origin() const { return origin_; }

 private:
  using Item = std::pair<double, Index>;
  using Heap = std::priority_queue<Item, std::vector<Item>, std::greater<>>;
  const LocalGraph& g_;
  std::vector<double> distance_;
  std::vector<int> origin_;
};

const auto kEverywhere = [](Index) { return true; };

/// Farthest-point seeds: `first`, then each next the face farthest from its nearest seed.
std::vector<Index> farthest_seeds(const LocalGraph& g, Index first, std::size_t count,
                                  std::vector<double>& seed_distances) {
  Dijkstra dijkstra(g);
  std::vector<double> nearest(g.size(), kInf);
  std::vector<Index> seeds{first};
  seed_distances.assign({kInf});
  while (seeds.size() < count) {
    dijkstra.run(std::span(&seeds.back(), 1), kEverywhere);
    for (std::size_t f = 0; f < g.size(); ++f)
      nearest[f] = std::min(nearest[f], dijkstra.distance()[f]);
    Index best = kInvalidIndex;
    for (std::size_t f = 0; f < g.size(); ++f) {
      if (nearest[f] > 0 && (best == kInvalidIndex || nearest[f] > nearest[best])) best = Index(f);
    }
    if (best == kInvalidIndex) break;  // every face is a seed
    seeds.push_back(best);
    seed_distances.push_back(nearest[best]);
  }
  return seeds;
}

void check(const KMeansOptions& o, std::size_t target) {
  if (target == 0) throw InvalidInput("k-means: the target has no faces");
  if (o.k > target) throw InvalidInput("k-means: more regions asked for than the target has faces");
  if (o.max_k < 2) throw InvalidInput("k-means: max_k must be at least 2");
  if (o.max_iterations < 1) throw InvalidInput("k-means: max_iterations must be at least 1");
  if (o.probes < 1) throw InvalidInput("k-means: probes must be at least 1");
}

/// One k-means run from the given representatives (local ids); objective = the sum over faces of
/// the distance to their representative.
struct Clustering {
  std::vector<int> labels;
  std::vector<Index> representatives;
  double objective = 0;
  int iterations = 0;
  bool converged = false;
};

Clustering lloyd(const LocalGraph& g, std::vector<Index> reps, const KMeansOptions& options) {
  const std::size_t n = g.size(), k = reps.size();
  Clustering result;
  Dijkstra assign(g);
  std::vector<int>& labels = result.labels;
  labels.assign(n, 0);
  std::vector<std::size_t> sizes(k);
  const auto assign_faces = [&] {
    assign.run(reps, kEverywhere);
    std::fill(sizes.begin(), sizes.end(), 0);
    for (std::size_t f = 0; f < n; ++f) {
      labels[f] = std::max(0, assign.origin()[f]);
      ++sizes[labels[f]];
    }
  };
  std::vector<std::vector<Index>> members(k);
  for (int iteration = 1; iteration <= options.max_iterations; ++iteration) {
    result.iterations = iteration;
    assign_faces();
    for (auto& m : members) m.clear();
    for (std::size_t f = 0; f < n; ++f) members[labels[f]].push_back(Index(f));
    // Probes: every region's sample (the same for the same representative), scored in
    // parallel, one Dijkstra each inside the region.
    std::vector<std::pair<int, Index>> probes;
    for (std::size_t r = 0; r < k; ++r) {
      std::vector<Index> sample = members[r];
      if (sample.size() > options.probes) {
        std::mt19937_64 rng(options.seed * 1000003 + reps[r]);
        std::shuffle(sample.begin(), sample.end(), rng);
        sample.resize(options.probes);
      }
      for (const Index p : sample) probes.push_back({int(r), p});
    }
    // Each probe's distances to its region's faces, summed afterwards in probe order so that
    // the result does not depend on how the threads shared the probes.
    std::vector<std::vector<double>> reached(probes.size());
    detail::ParallelErrors errors;
#pragma omp parallel
    {
      std::optional<Dijkstra> dijkstra;
      errors.run([&] { dijkstra.emplace(g); });
#pragma omp for schedule(dynamic)
      for (std::size_t i = 0; i < probes.size(); ++i) {
        errors.run([&] {
          const int r = probes[i].first;
          dijkstra->run(
              std::span(&probes[i].second, 1), [&](Index f) { return labels[f] == r; }, sizes[r]);
          reached[i].reserve(members[r].size());
          for (const Index f : members[r]) reached[i].push_back(dijkstra->distance()[f]);
        });
      }
    }
    errors.rethrow();
    std::vector<double> cost(n, 0);
    for (std::size_t i = 0; i < probes.size(); ++i) {
      const std::vector<Index>& region = members[probes[i].first];
      for (std::size_t j = 0; j < region.size(); ++j) cost[region[j]] += reached[i][j];
    }
    bool moved = false;
    for (std::size_t r = 0; r < k; ++r) {
      Index medoid = reps[r];
      for (const Index f : members[r]) {
        if (cost[f] < cost[medoid] - 1e-12 * std::abs(cost[medoid])) medoid = f;
      }
      moved = moved || medoid != reps[r];
      reps[r] = medoid;
    }
    if (!moved) {
      result.converged = true;
      break;
    }
  }
  assign_faces();
  for (std::size_t f = 0; f < n; ++f) {
    if (std::isfinite(assign.distance()[f])) result.objective += assign.distance()[f];
  }
  result.representatives = std::move(reps);
  return result;
}

}  // namespace

std::size_t automatic_k(std::span<const double> seed_distances, std::size_t max_k) {
  // The largest drop's k alone was short of the humans' part count by 1 or more on 94 of
  // psb-train's 129 models; the tolerance is psb-train's best (docs/partition.md).
  constexpr double kNearDrop = 0.15;
  double lowest = kInf;
  for (std::size_t k = 2; k <= max_k && k < seed_distances.size(); ++k) {
    lowest = std::min(lowest, seed_distances[k] / seed_distances[k - 1]);
  }
  std::size_t best = std::min<std::size_t>(2, seed_distances.size());
  for (std::size_t k = 2; k <= max_k && k < seed_distances.size(); ++k) {
    if (seed_distances[k] / seed_distances[k - 1] <= (1 + kNearDrop) * lowest) best = k;
  }
  return best;
}

KMeansResult kmeans_segmentation(const FaceGraph& graph, std::span<const Index> target,
                                 const KMeansOptions& options) {
  check(options, target.size());
  const LocalGraph g = local_graph(graph, target);
  const std::size_t n = g.size();
  KMeansResult result;
  Clustering clustering;
  if (!options.seeds.empty()) {
    const std::vector<Index>& local = g.local;
    std::vector<Index> reps;
    for (const Index s : options.seeds) {
      if (s >= graph.n_faces() || local[s] == kInvalidIndex) {
        throw InvalidInput("k-means: a seed face is not in the target");
      }
      if (std::find(reps.begin(), reps.end(), local[s]) != reps.end()) {
        throw InvalidInput("k-means: a seed face is given twice");
      }
      reps.push_back(local[s]);
    }
    clustering = lloyd(g, std::move(reps), options);
  } else {
    std::mt19937_64 rng(options.seed);
    const Index first = Index(std::uniform_int_distribution<std::size_t>(0, n - 1)(rng));
    const std::size_t count = options.k > 0 ? options.k : std::min(n, options.max_k + 1);
    std::vector<Index> reps = farthest_seeds(g, first, count, result.seed_distances);
    if (options.k == 0) reps.resize(automatic_k(result.seed_distances, options.max_k));
    clustering = lloyd(g, std::move(reps), options);
  }
  result.labels = std::move(clustering.labels);
  result.iterations = clustering.iterations;
  result.converged = clustering.converged;
  result.objective = clustering.objective;
  for (const Index r : clustering.representatives) result.representatives.push_back(target[r]);
  return result;
}

}  // namespace reliefseg
