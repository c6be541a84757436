// src/core/mesh/polling_points.h — a vertex point map that polls a progress callback, so that a
// long CGAL algorithm with no progress hook of its own (the self-intersection test, O(n log n):
// about a second at 500k faces) can still be cancelled: CGAL reads vertex positions through the
// map all along the computation, and every 64k reads the map calls the callback, throwing
// OperationCancelled when it says stop. The exception unwinds out of CGAL; use it only on
// algorithms that work on the mesh read-only or on a copy. It can be written too (put), for an
// algorithm that moves the points of a scratch mesh (a primitive's remeshing), which a cancel may
// leave half done.
#pragma once
#include <boost/property_map/property_map.hpp>

#include <cstddef>
#include <memory>

#include "core/mesh/mesh.h"
#include "core/util/progress.h"

namespace easytoy {

struct PollingPointMap {
    using key_type = VertexId;
    using value_type = Point3;
    using reference = const Point3&;
    using category = boost::read_write_property_map_tag;

    PollingPointMap(const SurfaceMesh& sm, const Progress* progress, double fraction = 0)
        : points(sm.points()), progress(progress), fraction(fraction), reads(std::make_shared<std::size_t>(0)) {}

    SurfaceMesh::Property_map<VertexId, Point3> points;
    const Progress* progress;
    double fraction;  //!< what is reported: the share done when the algorithm starts
    std::shared_ptr<std::size_t> reads;  //!< shared by the copies CGAL makes of the map

    friend reference get(const PollingPointMap& m, key_type v) {
        if ((++*m.reads & 0xFFFF) == 0 && m.progress && *m.progress && !(*m.progress)(m.fraction))
            throw OperationCancelled();
        return m.points[v];
    }
    friend void put(const PollingPointMap& m, key_type v, const value_type& p) { m.points[v] = p; }
};

}  // namespace easytoy
