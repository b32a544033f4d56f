#pragma once

// The name of every enum value the CLI reads or reports, one table per enum: they drive both
// the options' choices (one_of in cli.h) and the JSON reports (nlohmann's to_json).

#include <algorithm>
#include <cctype>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>

#include "reliefseg/core/mesh_builder.h"
#include "reliefseg/learn/feature_selection.h"
#include "reliefseg/parts/fs_embedding.h"
#include "reliefseg/parts/partition.h"
#include "reliefseg/relief/relief_extraction.h"
#include "reliefseg/texture/neighbourhoods.h"

namespace reliefseg {

NLOHMANN_JSON_SERIALIZE_ENUM(NonManifoldPolicy, {{NonManifoldPolicy::Split, "split"},
                                                 {NonManifoldPolicy::Refuse, "refuse"}})
NLOHMANN_JSON_SERIALIZE_ENUM(Neighbourhood, {{Neighbourhood::Geodesic, "geodesic"},
                                             {Neighbourhood::Euclidean, "euclidean"}})
NLOHMANN_JSON_SERIALIZE_ENUM(FeatureStrategy, {{FeatureStrategy::All, "all"},
                                               {FeatureStrategy::Sffs, "sffs"},
                                               {FeatureStrategy::Kappa, "kappa"}})
NLOHMANN_JSON_SERIALIZE_ENUM(SvmTuning, {{SvmTuning::Defaults, "defaults"},
                                         {SvmTuning::GridSearch, "grid search"}})
NLOHMANN_JSON_SERIALIZE_ENUM(RegionFilter,
                             {{RegionFilter::None, "all"}, {RegionFilter::Marked, "marked"}})
NLOHMANN_JSON_SERIALIZE_ENUM(SelectionStep::Move, {{SelectionStep::Move::Add, "add"},
                                                   {SelectionStep::Move::Remove, "remove"}})
NLOHMANN_JSON_SERIALIZE_ENUM(SmoothingScheme, {{SmoothingScheme::Laplacian, "laplacian"},
                                               {SmoothingScheme::Taubin, "taubin"}})
NLOHMANN_JSON_SERIALIZE_ENUM(ExtractionMethod, {{ExtractionMethod::Classify, "classify"},
                                                {ExtractionMethod::Smooth, "smooth"},
                                                {ExtractionMethod::Auto, "auto"}})
NLOHMANN_JSON_SERIALIZE_ENUM(FailureReason,
                             {{FailureReason::Collapsed, "collapsed"},
                              {FailureReason::WholeMesh, "whole mesh"},
                              {FailureReason::Unsettled, "unsettled"},
                              {FailureReason::NoStep, "no step"},
                              {FailureReason::NoReliefBeside, "no relief beside"},
                              {FailureReason::NotRaised, "not raised"},
                              {FailureReason::StepBelowTexture, "step below texture"},
                              {FailureReason::TooManyParts, "too many parts"},
                              {FailureReason::MissingParts, "missing parts"},
                              {FailureReason::ReliefLeftOut, "relief left out"},
                              {FailureReason::StepMissing, "step missing"},
                              {FailureReason::SpotsContradict, "spots contradict"},
                              {FailureReason::HoleOutside, "hole outside"},
                              {FailureReason::ContourOnRelief, "contour on relief"},
                              {FailureReason::SidesDisagree, "sides disagree"}})
NLOHMANN_JSON_SERIALIZE_ENUM(FsNormals, {{FsNormals::Auto, "auto"},
                                         {FsNormals::OneRing, "one-ring"},
                                         {FsNormals::QuadricFit, "quadric"},
                                         {FsNormals::Patch, "patch"}})
NLOHMANN_JSON_SERIALIZE_ENUM(TextureSampling,
                             {{TextureSampling::FsMesh, "fs"}, {TextureSampling::Input, "input"}})

namespace cli {

/// The name an enum value has in its table above.
template <typename Enum>
std::string name_of(Enum value) {
  return nlohmann::json(value).template get<std::string>();
}

/// The values of an enum, by their names in its table. The table maps a value it lacks to its
/// first name, so the values from 0 up whose names lead back to them are the table's.
template <typename Enum>
std::map<std::string, Enum> names_of() {
  std::map<std::string, Enum> names;
  for (std::underlying_type_t<Enum> i = 0; i < 64; ++i) {
    const auto value = static_cast<Enum>(i);
    const std::string name = name_of(value);
    if (nlohmann::json(name).template get<Enum>() == value) names.emplace(name, value);
  }
  return names;
}

/// The value named `name` (in any case) in Enum's table; none if no value has that name.
template <typename Enum>
std::optional<Enum> from_name(std::string name) {
  std::ranges::transform(name, name.begin(), [](unsigned char c) { return std::tolower(c); });
  const std::map<std::string, Enum> names = names_of<Enum>();
  const auto it = names.find(name);
  if (it == names.end()) return std::nullopt;
  return it->second;
}

/// Enum's names in alphabetical order, joined by `separator`.
template <typename Enum>
std::string names_joined(std::string_view separator) {
  std::string list;
  for (const auto& entry : names_of<Enum>()) {
    if (!list.empty()) list += separator;
    list += entry.first;
  }
  return list;
}

}  // namespace cli
}  // namespace reliefseg
