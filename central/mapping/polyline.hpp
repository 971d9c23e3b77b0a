// Closed-contour simplification (pure; no OpenCV): Ramer-Douglas-Peucker (the
// algorithm behind cv::approxPolyDP) returning vertex indices, followed by an
// optional least-squares refit of every edge.
//
// Why the refit: RDP keeps contour points as vertices, so an edge runs from
// one boundary cell to another and is skewed by up to a cell where the
// contour cuts a corner (hole contours always do). Refitting each edge to the
// whole chain of contour cells it replaces puts it on the wall face, and
// adjacent fitted lines meet at the true corner. A refitted vertex is used
// only if it lies within `eps` of the RDP vertex, so the result never strays
// further from the contour than plain RDP plus eps.
#pragma once

#include <span>
#include <vector>

#include "shared/core/geometry.hpp"

namespace pecman::mapping {

/// Indices (ascending) of the RDP vertices of the closed contour `pts` with
/// tolerance `eps` (same units as pts). One index for a single point (or a
/// contour whose points all coincide).
std::vector<std::size_t> rdpClosed(std::span<const core::Vec2> pts, double eps);

/// Polygon vertices of the closed contour (see the file comment). One vertex:
/// a point; two: a single segment (a contour that goes there and back).
std::vector<core::Vec2> simplifyClosed(std::span<const core::Vec2> pts, double eps, bool refit);

}  // namespace pecman::mapping
