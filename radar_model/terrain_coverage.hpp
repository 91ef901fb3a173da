#pragma once
// Whether a terrain mesh lies under a disc of the site's ENU frame: the landing radar sees the
// reference sphere wherever the mesh is missing (radar_model/terrain.hpp), silently, so a mesh
// laid out about the wrong point or too small must be refused before a run rather than found in
// its figures (issue 14: "terrain that does not cover the track: a clear error naming the key").
#include <optional>
#include <string>

#include <Eigen/Dense>

#include "radar_model/terrain.hpp"

namespace radar {

// The first point of the disc of `radius_m` about `centre_enu` (x east, y north) with no mesh
// under it, or nothing if the mesh covers the disc. Sampled with vertical rays from above the
// mesh at the centre and at 32 azimuths on the circles of radius/2 and radius: an extent check
// (a mesh offset, too small, or in another frame), not a search for small holes.
std::optional<Eigen::Vector2d> first_uncovered(const Terrain& terrain, const Eigen::Vector2d& centre_enu,
                                               double radius_m);

// "x -a..b m, y -c..d m": the mesh's horizontal extent, for error messages.
std::string extent_text(const Terrain& terrain);

}  // namespace radar
