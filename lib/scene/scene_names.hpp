#pragma once
// The names scene files give to the scene's enumerations: one table each, shared by the reader and
// the writer, so that a scene written back reads as the same scene.
#include <algorithm>
#include <string_view>
#include <utility>

#include "scene/scene.hpp"

namespace hardpack::scene_names {

inline constexpr std::pair<std::string_view, SizeDistribution::Kind> distributions[] = {
    {"monodisperse", SizeDistribution::Kind::monodisperse},
    {"bidisperse", SizeDistribution::Kind::bidisperse},
    {"uniform", SizeDistribution::Kind::uniform},
    {"list", SizeDistribution::Kind::list}};
inline constexpr std::pair<std::string_view, Scene::ProtocolKind> protocols[] = {
    {"ls", Scene::ProtocolKind::ls}, {"mc", Scene::ProtocolKind::mc}, {"nve", Scene::ProtocolKind::nve},
    {"soft", Scene::ProtocolKind::soft}, {"deposition", Scene::ProtocolKind::deposition}};
inline constexpr std::pair<std::string_view, JammingFinish> finishes[] = {
    {"linear_programming", JammingFinish::linear_programming},
    {"slow_compression", JammingFinish::slow_compression},
    {"none", JammingFinish::none}};
inline constexpr std::pair<std::string_view, LengthUnit> length_units[] = {
    {"final_mean_diameter", LengthUnit::final_mean_diameter}, {"initial_mean_diameter", LengthUnit::initial_mean_diameter}};
inline constexpr std::pair<std::string_view, QueueKind> queues[] = {{"calendar", QueueKind::calendar},
                                                                    {"heap", QueueKind::heap}};

template <class Value, std::size_t N>
std::string_view name_of(Value value, const std::pair<std::string_view, Value> (&names)[N]) {
  return std::ranges::find_if(names, [&](const auto& entry) { return entry.second == value; })->first;
}

}  // namespace hardpack::scene_names
