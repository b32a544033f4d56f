// The texture features, the classification and the relief extraction in Python.

#include <pybind11/stl.h>

#include <optional>

#include "python_support.h"
#include "reliefseg/reuse/height_map.h"
#include "reliefseg/reuse/relief_base.h"
#include "reliefseg/reuse/relief_transfer.h"
#include "reliefseg/scan/proxy_classification.h"
#include "reliefseg/scan/proxy_extraction.h"
#include "reliefseg/texture/texture_features.h"
#include "reports.h"

namespace reliefseg::python {

namespace {

const SurfaceMesh& mesh_of(const Mesh& m) {
  return m.built.mesh;
}

/// The features named "all", a comma list ("F_69,F_71") or a list of names.
std::vector<FeatureId> features_from_python(const py::object& features) {
  if (features.is_none()) return {};
  if (py::isinstance<py::str>(features)) {
    const std::string list = features.cast<std::string>();
    return list == "all" ? std::vector<FeatureId>{} : parse_features(list);
  }
  std::string list;
  for (const py::handle name : features)
    list += (list.empty() ? "" : ",") + py::str(name).cast<std::string>();
  return parse_features(list);
}

std::vector<Vertex> vertices_from_python(const Mesh& mesh, const py::object& vertices) {
  std::vector<Vertex> out;
  for (const py::handle v : vertices) {
    const long long i = v.cast<long long>();
    if (i < 0 || std::size_t(i) >= mesh.built.mesh.n_vertices()) {
      throw InvalidInput(
          fmt::format("vertices: vertex {} outside 0..{}", i, mesh.built.mesh.n_vertices() - 1));
    }
    out.push_back(Vertex(Index(i)));
  }
  return out;
}

py::dict features(const Mesh& mesh, double radius, const py::object& names,
                  const py::object& vertices, const std::string& balls) {
  const TextureFeatureOptions options{.radius = radius,
                                      .neighbourhood = enum_from<Neighbourhood>(balls, "balls"),
                                      .features = features_from_python(names)};
  std::optional<std::vector<Vertex>> at;
  if (!vertices.is_none()) at = vertices_from_python(mesh, vertices);
  FeatureMatrix f = without_gil([&] {
    return at ? texture_features(mesh_of(mesh), options, *at)
              : texture_features(mesh_of(mesh), options);
  });
  py::list columns;
  for (const FeatureId& id : f.features) columns.append(id.name());
  std::vector<Index> rows;
  for (Vertex v : f.vertices) rows.push_back(v.idx());
  py::dict d;
  d["values"] = to_numpy(std::move(f.values));
  d["features"] = columns;
  d["vertices"] = to_numpy(std::move(rows));
  d["radius"] = f.radius;
  return d;
}

ClassificationOptions classification_options(const py::kwargs& kw) {
  ClassificationOptions o;
  for (const auto& [key, value] : kw) {
    const std::string k = py::str(key);
    if (k == "select") {
      o.strategy = enum_from<FeatureStrategy>(value.cast<std::string>(), "select");
    } else if (k == "svm_search") {
      o.tuning = value.cast<bool>() ? SvmTuning::GridSearch : SvmTuning::Defaults;
    } else if (k == "regions") {
      o.regions = enum_from<RegionFilter>(value.cast<std::string>(), "regions");
    } else if (k == "region_gap") {
      o.region_gap = value.cast<double>();
    } else if (k == "radius") {
      o.texture.radius = value.cast<double>();
    } else if (k == "balls") {
      o.texture.neighbourhood = enum_from<Neighbourhood>(value.cast<std::string>(), "balls");
    } else if (k == "seed") {
      o.seed = value.cast<std::uint64_t>();
    } else if (k == "folds") {
      o.folds = value.cast<int>();
    } else if (k == "search_samples") {
      o.search_samples = value.cast<std::size_t>();
    } else if (k == "training_samples") {
      o.max_training_samples = value.cast<std::size_t>();
    } else if (k != "progress" && k != "proxy") {
      throw py::type_error("unexpected keyword argument '" + k + "'");
    }
  }
  if (kw.contains("progress")) o.progress = progress_from_python(kw["progress"]);
  return o;
}

py::dict classification_to_python(ReliefClassification r, const ClassificationOptions& options) {
  py::dict d;
  d["report"] = to_python(cli::classification_json(r, options));
  py::list problems;
  for (const std::string& p : cli::classification_problems(r)) problems.append(p);
  d["problems"] = problems;
  py::list names;
  for (const FeatureId& id : r.features) names.append(id.name());
  d["features"] = names;
  d["radius"] = r.radius;
  d["texture_period"] = r.texture_period.period;
  d["training_kappa"] = r.training_kappa;
  d["cv_kappa"] = r.cv_kappa;
  std::vector<Index> outliers;
  for (Vertex v : r.outliers) outliers.push_back(v.idx());
  d["outliers"] = to_numpy(std::move(outliers));
  d["labels"] = to_numpy(std::move(r.labels));
  d["decision_values"] = to_numpy(std::move(r.decision_values));
  return d;
}

ProxyOptions proxy_options(const py::kwargs& kw) {
  ProxyOptions proxy;
  if (kw.contains("proxy")) proxy.enabled = kw["proxy"].cast<bool>();
  return proxy;
}

/// The proxy the work ran on, or None.
py::object proxy_mesh(ProxyUse&& proxy) {
  return proxy.mesh ? as_mesh(std::move(*proxy.mesh)) : py::object(py::none());
}

py::dict classify(const Mesh& mesh, const py::object& spots, const py::kwargs& kw) {
  const ClassificationOptions options = classification_options(kw);
  const ProxyOptions proxy = proxy_options(kw);
  const TrainingSpots given = spots_from_python(spots);
  ScanClassification scan =
      without_gil([&] { return classify_scan(mesh_of(mesh), given, options, proxy); });
  py::dict d = classification_to_python(std::move(scan.classification), options);
  d["report"]["proxy"] = to_python(cli::proxy_json(scan.proxy));
  d["proxy"] = proxy_mesh(std::move(scan.proxy));
  return d;
}

ExtractionOptions extraction_options(const std::string& method, const py::kwargs& kw) {
  ExtractionOptions o;
  o.method = enum_from<ExtractionMethod>(method, "method");
  py::kwargs classifier;
  for (const auto& [key, value] : kw) {
    const std::string k = py::str(key);
    if (k == "relief_height") {
      o.boundary.relief_height = value.cast<double>();
    } else if (k == "max_foot_shift") {
      o.boundary.foot.max_shift = value.cast<double>();
    } else if (k == "wall_reach") {
      o.boundary.optimisation.wall.reach = value.cast<double>();
    } else if (k == "smooth_iterations") {
      o.smoothed.smoothing_iterations = value.cast<int>();
    } else if (k == "smoothing") {
      o.smoothed.scheme = enum_from<SmoothingScheme>(value.cast<std::string>(), "smoothing");
    } else if (k != "progress" && k != "proxy") {
      classifier[key] = value;
    }
  }
  o.classification = classification_options(classifier);
  o.boundary.texture_radius = o.classification.texture.radius;
  if (kw.contains("progress")) o.progress = progress_from_python(kw["progress"]);
  return o;
}

py::dict extract(const Mesh& mesh, const py::object& contours, const py::object& spots,
                 const std::string& method, const py::kwargs& kw) {
  const ExtractionOptions options = extraction_options(method, kw);
  const std::vector<Curve> curves = curves_from_python(contours);
  std::optional<TrainingSpots> given;
  if (!spots.is_none()) given = spots_from_python(spots);
  if (!given && options.method == ExtractionMethod::Classify) {
    throw InvalidInput("the classification approach needs training spots (spots=...)");
  }
  const ProxyOptions proxy = proxy_options(kw);
  ScanExtraction scan = without_gil(
      [&] { return extract_relief_from_scan(mesh_of(mesh), given, curves, options, proxy); });
  ReliefExtraction& x = scan.relief;
  py::dict d;
  nlohmann::json report =
      cli::extraction_json(x, options, mesh_of(mesh).n_vertices(), given.has_value());
  report["proxy"] = cli::proxy_json(scan.proxy);
  d["report"] = to_python(report);
  d["problems"] = to_python(report["problems"]);
  d["method"] = x.failure ? py::object(py::none()) : py::object(py::str(cli::name_of(x.method)));
  d["failure"] = x.failure ? py::object(py::str(x.failure->message)) : py::object(py::none());
  d["failure_reason"] =
      x.failure ? to_python(nlohmann::json(x.failure->reason)) : py::object(py::none());
  d["relief_height"] = x.boundary.relief_height;
  d["against_normals"] = x.against_normals;
  d["proxy"] = proxy_mesh(std::move(scan.proxy));
  if (x.failure) {
    d["labels"] = py::none();
    d["boundary"] = py::list();
    d["relief"] = py::none();
    d["background"] = py::none();
    return d;
  }
  std::vector<Curve> boundary;
  for (const Contour& c : x.boundary.final) boundary.push_back(to_curve(c.curve));
  d["boundary"] = curves_to_python(boundary);
  d["relief"] = as_mesh(std::move(x.cut.relief.mesh));
  d["background"] = as_mesh(std::move(x.cut.background.mesh));
  d["labels"] = to_numpy(std::move(x.labels));
  return d;
}

py::dict relief_base(const Mesh& mesh,
                     const py::array_t<int, py::array::c_style | py::array::forcecast>& labels,
                     double texture_period, double cutoff_periods, double margin_periods,
                     double pixel) {
  const SurfaceMesh& input = mesh.built.mesh;
  if (labels.ndim() != 1 || std::size_t(labels.size()) != input.n_vertices()) {
    throw InvalidInput(fmt::format("labels: expected one 0/1 per vertex ({})", input.n_vertices()));
  }
  std::vector<std::uint8_t> relief_labels(input.n_vertices());
  for (std::size_t v = 0; v < relief_labels.size(); ++v) {
    const int label = labels.data()[v];
    if (label != 0 && label != 1) {
      throw InvalidInput(fmt::format("labels: {} at vertex {} is neither 0 nor 1", label, v));
    }
    relief_labels[v] = std::uint8_t(label);
  }
  const ReliefBaseOptions options{.texture_period = texture_period,
                                  .cutoff_periods = cutoff_periods,
                                  .margin_periods = margin_periods};
  struct Result {
    ReliefBase base;
    BuiltMesh relief;
    BaseUnder under;
    HeightMap map;
  };
  Result r = without_gil([&] {
    Result out{.base = estimate_relief_base(input, relief_labels, options),
               .relief = relief_faces(input, relief_labels)};
    out.under = base_under(out.relief.mesh, ClosestPointQuery(input), out.base);
    out.map = make_height_map(out.under.base, out.under.height, {.pixel = pixel});
    return out;
  });
  SurfaceMesh filled = input;
  for (Vertex v : filled.vertices()) filled.position(v) = r.base.base[v];
  py::dict d;
  d["relief"] = as_mesh(std::move(r.relief.mesh));
  d["base"] = as_mesh(std::move(r.under.base));
  d["filled"] = as_mesh(std::move(filled));
  d["height"] = to_numpy(std::move(r.under.height));
  d["height_map"] = to_numpy(std::move(r.map.values), {r.map.height, r.map.width});
  d["pixel"] = r.map.pixel;
  d["distortion"] = to_python(cli::distortion_json(r.map.distortion));
  d["texture_period"] = r.base.texture_period;
  d["period_measured"] = r.base.period_measured;
  d["cutoff"] = r.base.cutoff;
  d["problems"] = r.base.problems;
  return d;
}

Vec3 point_from_python(const std::vector<double>& p, std::string_view what) {
  if (p.size() != 3) throw InvalidInput(fmt::format("{}: expected 3 coordinates", what));
  return Vec3(p[0], p[1], p[2]);
}

py::dict transfer(const py::array_t<double, py::array::c_style | py::array::forcecast>& heights,
                  double pixel, const Mesh& target, const std::vector<double>& at,
                  const std::optional<std::vector<double>>& direction, double rotate, double scale,
                  double height_scale, double blend, double sharp_angle) {
  if (heights.ndim() != 2) {
    throw InvalidInput("height_map: expected a 2D array (rows top first, NaN outside the relief)");
  }
  HeightMap map{.width = int(heights.shape(1)), .height = int(heights.shape(0)), .pixel = pixel};
  map.values.assign(heights.data(), heights.data() + heights.size());
  ReliefTransferOptions options{.at = point_from_python(at, "at"),
                                .rotate = rotate,
                                .scale = scale,
                                .height_scale = height_scale,
                                .blend = blend,
                                .sharp_angle = sharp_angle};
  if (direction) options.direction = point_from_python(*direction, "direction");
  ReliefTransfer t = without_gil([&] { return transfer_relief(target.built.mesh, map, options); });
  std::vector<double> points;
  points.reserve(2 * t.map_point.size());
  for (const Eigen::Vector2d& p : t.map_point) points.insert(points.end(), {p.x(), p.y()});
  py::dict d;
  d["labels"] = to_numpy(std::vector<int>(t.labels.begin(), t.labels.end()));
  d["height"] = to_numpy(std::move(t.height));
  d["map_point"] = to_numpy(std::move(points), {py::ssize_t(t.map_point.size()), 2});
  d["mesh"] = as_mesh(std::move(t.mesh));
  d["anchor"] = std::vector<double>{t.anchor.x(), t.anchor.y(), t.anchor.z()};
  d["normal"] = std::vector<double>{t.normal.x(), t.normal.y(), t.normal.z()};
  d["added_vertices"] = t.added_vertices;
  d["distortion"] = to_python(cli::distortion_json(t.distortion));
  return d;
}

}  // namespace

void bind_relief(py::module_& m) {
  m.def("texture_features", &features, py::arg("mesh"), py::kw_only(), py::arg("radius") = 0.0,
        py::arg("features") = py::none(), py::arg("vertices") = py::none(),
        py::arg("balls") = "geodesic", R"(The multi-scale texture features of paper 000 §4.1.

As `reliefseg features`. radius: the largest ball's r (0: 8 mean edge lengths of the parts
the vertices lie on); features: "all" (default), "F_69,F_13" or a list of names; vertices:
the rows wanted (default: every vertex); balls: "geodesic" or "euclidean".

Returns a reliefseg.Features: values (#rows by #features float64, Fortran order: the library's
matrix, not a copy), features (their names), vertices (the rows' vertex ids), radius (the r
used).)");
  m.def("classify", &classify, py::arg("mesh"), py::arg("spots"),
        R"(Relief or background for every vertex, from training spots (paper 000 §4.2).

As `reliefseg classify`. spots: a spots.json path, or a dict in its layout
({"relief": [{"center": [x, y, z], "radius": r}, ...], "background": [...]}).
Keywords: select ("sffs", "all", "kappa"), svm_search (bool), regions ("marked", "all"),
region_gap, radius, balls, seed, folds, search_samples, training_samples, progress (a
callable given each stage's name), proxy (False: as --no-proxy).

Returns a reliefseg.Classification: labels (int per vertex, 1 = relief), decision_values,
features (the selected ones' names), radius, texture_period, training_kappa, cv_kappa,
outliers (vertex ids), problems (warnings), report (as classification.json), proxy (the
remeshed scan it ran on, a Mesh, or None).)");
  m.def("extract", &extract, py::arg("mesh"), py::arg("contours"), py::kw_only(),
        py::arg("spots") = py::none(), py::arg("method") = "auto",
        R"(The relief cut out of the scan along a snake moved from rough contours (paper 000).

As `reliefseg extract`. contours: a contour.json path, a dict in its layout, or a list of
(n, 3) point arrays (closed curves) and {"closed": bool, "points": ...} dicts; spots: as for
classify (needed by method "classify", optional for "auto"); method: "auto", "smooth" or
"classify". Keywords: relief_height, max_foot_shift, wall_reach, smooth_iterations,
smoothing ("laplacian", "taubin"), progress, proxy (False: as --no-proxy), and classify's
keywords.

Returns a reliefseg.Extraction: labels (int per vertex, 1 = relief), boundary (the final
curves), relief and background (Mesh), method, relief_height, against_normals, problems
(warnings), report (as report.json), proxy (the remeshed scan it ran on, a Mesh, or None). A
result that fails its own checks (the CLI's exit 4) has failure and failure_reason set and
labels, relief and background None; bad input raises ValueError.)");
  m.def("relief_base", &relief_base, py::arg("mesh"), py::arg("labels"), py::kw_only(),
        py::arg("texture_period") = 0.0, py::arg("cutoff_periods") = 4.0,
        py::arg("margin_periods") = 0.25, py::arg("pixel") = 0.0,
        R"(The surface under a segmented relief, its heights and their height map.

As `reliefseg relief-base` (docs/relief_base.md). labels: one 0/1 per vertex (1 = relief);
texture_period: model units, 0 measures it; pixel: the height map's, 0 takes the relief's mean
edge length.

Returns a reliefseg.ReliefBase: relief (Mesh: the faces with three relief corners), base (Mesh:
the same faces at the base), filled (Mesh: the input with the fit in place), height (per relief
vertex), height_map (float32 rows top first, NaN outside the relief), pixel, distortion,
texture_period, period_measured, cutoff, problems (what the fit cannot vouch for).)");
  m.def("transfer", &transfer, py::arg("height_map"), py::arg("pixel"), py::arg("target"),
        py::arg("at"), py::kw_only(), py::arg("direction") = py::none(), py::arg("rotate") = 0.0,
        py::arg("scale") = 1.0, py::arg("height_scale") = 1.0, py::arg("blend") = 0.0,
        py::arg("sharp_angle") = 40.0,
        R"(A height map's relief placed on another surface.

As `reliefseg transfer` (docs/relief_base.md). height_map: a 2D array as relief_base gives
(rows top first, NaN outside the relief); pixel: its pixel in model units; at: the point the
relief's centre goes to (the target's point nearest it); direction: place it where the ray from
`at` along this meets the target instead.

Returns a reliefseg.Transfer: mesh (the target with the relief), labels (1 where the relief or
its blend moved a vertex), height (how far each vertex moved), map_point ((n, 2): the map point,
in pixels, each vertex took its height from; NaN beyond the footprint), anchor, normal,
added_vertices, distortion.)");
}

}  // namespace reliefseg::python
