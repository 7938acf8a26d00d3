#pragma once

// The model's containers are bound as Python classes with reference semantics (bind_vector/bind_map in
// bind_model.cc), not converted to lists and dicts: every translation unit that may cast them must see
// this before any nanobind STL caster, so include it first.
#include <nanobind/nanobind.h>

#include <map>
#include <utility>
#include <vector>

#include "plucker/colmap/scene/reconstruction.h"

NB_MAKE_OPAQUE(std::vector<plucker::colmap::Point2D>)
NB_MAKE_OPAQUE(std::vector<plucker::colmap::TrackElement>)
NB_MAKE_OPAQUE(std::vector<plucker::colmap::LineTrackElement>)
NB_MAKE_OPAQUE(std::map<plucker::colmap::camera_t, plucker::colmap::Camera>)
NB_MAKE_OPAQUE(std::map<plucker::colmap::image_t, plucker::colmap::Image>)
NB_MAKE_OPAQUE(std::map<plucker::colmap::point3D_t, plucker::colmap::Point3D>)
NB_MAKE_OPAQUE(
    std::map<std::pair<plucker::colmap::image_t, plucker::colmap::segment_t>, plucker::colmap::LineSegment2D>)
NB_MAKE_OPAQUE(std::map<plucker::colmap::line3D_t, plucker::colmap::Line3D>)
