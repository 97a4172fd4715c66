#pragma once
// The candidate floe of the paper's packing algorithm (Metrikin 2014, Sec. 4.3.2): the size sub-intervals
// of Fig. 12/14, the narrowness correction of Algorithm 2, and the random convex polygon of Fig. 13 (or the
// axis-aligned rectangle), scaled to the sub-interval's smallest size and to its area.
#include "kernels/random.hpp"
#include "kernels/types/scenario.hpp"

#include <Eigen/Core>

namespace icetank::icefield {

// A floe size interval [d_min, d_max] per axis (length along x, width along y of the floe's own frame) [m].
struct SizeInterval {
  Eigen::Vector2d d_min_m = Eigen::Vector2d::Zero();
  Eigen::Vector2d d_max_m = Eigen::Vector2d::Zero();
};

// Sub-interval i = 1 .. n_size of [d_min, d_max] as in Fig. 14: i = 1 is the largest,
// d_cur_min = d_min + (n_size - i) (d_max - d_min) / n_size, d_cur_max = d_min + (n_size - i + 1) (...).
SizeInterval sizeSubInterval(const Eigen::Vector2d& d_min_m, const Eigen::Vector2d& d_max_m, int n_size, int i);

// Algorithm 2 (interval narrowness correction): limits the side ratio of both bounds to d_lim (>= 1).
SizeInterval correctNarrowness(SizeInterval interval, double d_lim);

// Fig. 13: a random convex polygon with n_ver >= 3 vertices in the unit square, counter-clockwise, written to
// `out` (room for n_ver points). Spacing t (unit-square units, 0 <= t < 0.5) is kept free next to the
// corners of each edge a new point is drawn on. Returns n_ver.
int randomConvexPolygonInUnitSquare(int n_ver, double t, CounterRng& rng, Eigen::Vector2d* out);

// The candidate polygon of Sec. 4.3.2 centred on its bounding box at the origin, in the floe's own frame:
// rectangles are size_m.x() x size_m.y(); polygons come from Fig. 13, scaled to that bounding box and then
// uniformly to the area size_m.x() * size_m.y(). Writes 4 (rectangle) or n_ver points to `out`; returns the
// count. Counter-clockwise.
int makeCandidatePolygon(IceFieldSpec::Shape shape, int n_ver, double t, const Eigen::Vector2d& size_m,
                         CounterRng& rng, Eigen::Vector2d* out);

// Largest N_ver accepted (the placement loops keep the posed candidate on the stack).
inline constexpr int kMaxCandidateVertices = 64;

// Most vertices any candidate can have (rectangles have 4); buffers of this size never overflow.
inline int candidateCapacity(IceFieldSpec::Shape shape, int n_ver) {
  return shape == IceFieldSpec::Shape::Rectangular ? 4 : (n_ver < 4 ? 4 : n_ver);
}

}  // namespace icetank::icefield
