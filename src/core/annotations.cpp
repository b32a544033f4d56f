#include "reliefseg/core/annotations.h"

#include <fmt/format.h>

#include <nlohmann/json.hpp>
#include <optional>

#include "reliefseg/core/closest_point.h"
#include "reliefseg/core/dijkstra.h"
#include "reliefseg/core/errors.h"
#include "reliefseg/core/geometry.h"
#include "reliefseg/core/io.h"

namespace reliefseg {

namespace {

using nlohmann::json;

json parse_json(std::string_view text, std::string_view name) {
  try {
    return json::parse(text);
  } catch (const json::parse_error& e) {
    throw InvalidInput(fmt::format("{}: invalid JSON at byte {}", name, e.byte));
  } catch (const json::exception& e) {  // a number out of range (1e999)
    const std::string what = e.what();
    throw InvalidInput(fmt::format("{}: invalid JSON: {}", name, what.substr(what.find("] ") + 2)));
  }
}

[[noreturn]] void fail(std::string_view name, const std::string& item, const std::string& message) {
  throw InvalidInput(fmt::format("{}: {}: {}", name, item, message));
}

Vec3 point_of(const json& j, std::string_view name, const std::string& item) {
  if (!j.is_array() || j.size() != 3) fail(name, item, "expected [x, y, z]");
  Vec3 p;
  for (int k = 0; k < 3; ++k) {
    if (!j[k].is_number()) fail(name, item, "coordinates must be numbers");
    p[k] = j[k].get<double>();
  }
  if (!p.allFinite()) fail(name, item, "coordinates must be finite");
  return p;
}

std::vector<Spot> spots_of(const json& root, const char* kind, std::string_view name) {
  std::vector<Spot> spots;
  if (!root.contains(kind)) return spots;
  const json& list = root[kind];
  if (!list.is_array()) fail(name, kind, "expected a list of spots");
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string item = fmt::format("{}[{}]", kind, i);
    const json& j = list[i];
    if (!j.is_object()) fail(name, item, "expected an object");
    Spot spot;
    if (j.contains("vertex") && j.contains("center")) {
      fail(name, item, "has both 'vertex' and 'center': give one");
    }
    if (j.contains("vertex")) {
      if (!j["vertex"].is_number_unsigned()) fail(name, item, "'vertex' must be a vertex id");
      const auto id = j["vertex"].get<std::uint64_t>();
      if (id >= std::uint64_t(kInvalidIndex)) {
        fail(name, item, fmt::format("vertex id {} is out of range", id));
      }
      spot.vertex = Index(id);
    } else if (j.contains("center")) {
      spot.center = point_of(j["center"], name, item + ".center");
    } else {
      fail(name, item, "needs 'center' or 'vertex'");
    }
    if (!j.contains("radius") || !j["radius"].is_number() || !(j["radius"].get<double>() > 0)) {
      fail(name, item, "'radius' must be a positive number");
    }
    spot.radius = j["radius"].get<double>();
    spots.push_back(spot);
  }
  return spots;
}

json spot_json(const Spot& spot) {
  json j{{"radius", spot.radius}};
  if (spot.vertex) {
    j["vertex"] = *spot.vertex;
  } else {
    j["center"] = {spot.center[0], spot.center[1], spot.center[2]};
  }
  return j;
}

/// Snaps p to the surface, refusing points too far from it.
ClosestPoint snap(const ClosestPointQuery& query, const Vec3& p, double unit,
                  const std::string& item) {
  const ClosestPoint hit = query.closest(p);
  if (hit.distance > kMaxSnapDistance * unit) {
    throw InvalidInput(fmt::format(
        "{}: point ({:.6g}, {:.6g}, {:.6g}) is {:.1f} mean edge lengths from the mesh (more than "
        "{})",
        item, p[0], p[1], p[2], hit.distance / unit, kMaxSnapDistance));
  }
  return hit;
}

}  // namespace

TrainingSpots parse_spots(std::string_view text, std::string_view name) {
  const json root = parse_json(text, name);
  if (!root.is_object())
    fail(name, "top level", "expected {\"relief\": [...], \"background\": [...]}");
  return {spots_of(root, "relief", name), spots_of(root, "background", name)};
}

std::vector<Curve> parse_curves(std::string_view text, std::string_view name) {
  const json root = parse_json(text, name);
  if (!root.is_object() || !root.contains("contours") || !root["contours"].is_array()) {
    fail(name, "top level", "expected {\"contours\": [...]}");
  }
  std::vector<Curve> curves;
  const json& list = root["contours"];
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string item = fmt::format("contours[{}]", i);
    const json& j = list[i];
    if (!j.is_object() || !j.contains("points") || !j["points"].is_array()) {
      fail(name, item, "expected {\"closed\": bool, \"points\": [[x, y, z], ...]}");
    }
    Curve curve;
    if (j.contains("closed")) {
      if (!j["closed"].is_boolean()) fail(name, item, "'closed' must be true or false");
      curve.closed = j["closed"].get<bool>();
    }
    for (std::size_t k = 0; k < j["points"].size(); ++k) {
      curve.points.push_back(point_of(j["points"][k], name, fmt::format("{}.points[{}]", item, k)));
    }
    curves.push_back(std::move(curve));
  }
  return curves;
}

TrainingSpots read_spots(const std::filesystem::path& path) {
  return parse_spots(read_file(path), path.string());
}

std::vector<Curve> read_curves(const std::filesystem::path& path) {
  return parse_curves(read_file(path), path.string());
}

void write_spots(const std::filesystem::path& path, const TrainingSpots& spots) {
  json root{{"relief", json::array()}, {"background", json::array()}};
  for (const Spot& s : spots.relief) root["relief"].push_back(spot_json(s));
  for (const Spot& s : spots.background) root["background"].push_back(spot_json(s));
  write_file_atomically(path, root.dump(2) + "\n");
}

std::string format_curves(const std::vector<Curve>& curves) {
  json root{{"contours", json::array()}};
  for (const Curve& c : curves) {
    json points = json::array();
    for (const Vec3& p : c.points) points.push_back({p[0], p[1], p[2]});
    root["contours"].push_back({{"closed", c.closed}, {"points", std::move(points)}});
  }
  return root.dump(1) + "\n";
}

void write_curves(const std::filesystem::path& path, const std::vector<Curve>& curves) {
  write_file_atomically(path, format_curves(curves));
}

SpotVertices resolve_spots(const SurfaceMesh& mesh, const TrainingSpots& spots) {
  return resolve_spots(ClosestPointQuery(mesh), spots);
}

SpotVertices resolve_spots(const ClosestPointQuery& query, const TrainingSpots& spots) {
  if (spots.relief.empty()) throw InvalidInput("no relief spots given");
  if (spots.background.empty()) throw InvalidInput("no background spots given");
  const SurfaceMesh& mesh = query.mesh();
  const double unit = mean_edge_length(mesh);
  BoundedDijkstra dijkstra(mesh);
  auto resolve = [&](const std::vector<Spot>& list, const char* kind) {
    std::vector<Vertex> result;
    std::vector<char> taken(mesh.n_vertices(), 0);
    for (std::size_t i = 0; i < list.size(); ++i) {
      const Spot& spot = list[i];
      const std::string item = fmt::format("{} spot {}", kind, i);
      std::vector<Reached> seeds;
      if (spot.vertex) {
        if (*spot.vertex >= mesh.n_vertices()) {
          throw InvalidInput(fmt::format("{}: vertex {} out of range (the mesh has {} vertices)",
                                         item, *spot.vertex, mesh.n_vertices()));
        }
        seeds.push_back({Vertex(*spot.vertex), 0.0});
      } else {
        const ClosestPoint hit = snap(query, spot.center, unit, item);
        for (Vertex v : mesh.face_vertices(hit.point.face)) {
          seeds.push_back({v, (mesh.position(v) - hit.position).norm()});
        }
      }
      std::size_t covered = 0;
      for (const Reached& r : dijkstra.run(seeds, spot.radius)) {
        ++covered;
        if (!taken[r.vertex.idx()]) result.push_back(r.vertex);
        taken[r.vertex.idx()] = 1;
      }
      if (covered == 0) {
        throw InvalidInput(fmt::format("{} (radius {:.6g}) covers no vertex", item, spot.radius));
      }
    }
    return result;
  };
  return {resolve(spots.relief, "relief"), resolve(spots.background, "background")};
}

void check_curves(const ClosestPointQuery& surface, const std::vector<Curve>& curves) {
  if (curves.empty()) throw InvalidInput("no contour given");
  const double unit = mean_edge_length(surface.mesh());
  std::optional<MeshBorder> border;  // made for the first open contour
  for (std::size_t i = 0; i < curves.size(); ++i) {
    const Curve& c = curves[i];
    // Points that repeat their predecessor (within a millionth of an edge; a closed contour's
    // first point follows its last) count once; a non-finite one is left to the snapping below
    // to name.
    const auto repeats = [&](std::size_t k, std::size_t previous) {
      return (c.points[k] - c.points[previous]).norm() <= 1e-6 * unit;
    };
    std::size_t distinct = 0;
    for (std::size_t k = 0; k < c.points.size(); ++k) distinct += k == 0 || !repeats(k, k - 1);
    if (c.closed && distinct > 1 && repeats(0, c.points.size() - 1)) --distinct;
    const std::size_t needed = c.closed ? 3 : 2;
    if (distinct < needed) {
      throw InvalidInput(
          fmt::format("contour {}: a{} contour needs at least {} distinct points, it has {}", i,
                      c.closed ? " closed" : "n open", needed, distinct));
    }
    for (std::size_t k = 0; k < c.points.size(); ++k) {
      snap(surface, c.points[k], unit, fmt::format("contour {} point {}", i, k));
    }
    if (c.closed) continue;
    if (!border) border.emplace(surface.mesh());
    if (border->empty()) {
      throw InvalidInput(fmt::format(
          "contour {} is open, but the mesh has no border for its ends: close the contour", i));
    }
    for (const bool last : {false, true}) {
      const Vec3& end = last ? c.points.back() : c.points.front();
      const double distance = (border->nearest(end) - end).norm();
      if (distance > kMaxSnapDistance * unit) {
        throw InvalidInput(fmt::format(
            "contour {}: an open contour runs from the mesh's border to its border, but its {} "
            "point is {:.1f} mean edge lengths from it (more than {})",
            i, last ? "last" : "first", distance / unit, kMaxSnapDistance));
      }
    }
  }
}

}  // namespace reliefseg
