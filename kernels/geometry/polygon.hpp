#pragma once
// Closed-form properties of simple polygons and of the prisms they make when extruded (floes).
#include <Eigen/Core>

#include <vector>

namespace icetank {

using Polygon2 = std::vector<Eigen::Vector2d>;

// Signed area (positive for counter-clockwise), by the shoelace formula.
double signedArea(const Polygon2& p);

// Area centroid of a simple polygon (the first moments over the area).
Eigen::Vector2d centroid(const Polygon2& p);

// Second moments of area about the centroid: Ixx = ∫y² dA, Iyy = ∫x² dA, Ixy = ∫xy dA (signed-area formulas).
struct SecondMoments {
  double Ixx_m4 = 0, Iyy_m4 = 0, Ixy_m4 = 0;
};
SecondMoments secondMomentsAboutCentroid(const Polygon2& p);

// Mass properties of a polygon extruded to thickness h with uniform density: mass, principal moments about
// the centroid (x', y' in the waterplane, z vertical) and the angle of the principal x' axis to x.
struct PrismMassProperties {
  double area_m2 = 0;
  double mass_kg = 0;
  Eigen::Vector2d centroid_m = Eigen::Vector2d::Zero();
  Eigen::Vector3d principal_inertia_kgm2 = Eigen::Vector3d::Zero();
  double principal_angle_rad = 0;   // rotation from the polygon's frame to the principal frame, about z
};
PrismMassProperties prismMassProperties(const Polygon2& ccw_polygon, double thickness_m, double density_kgpm3);

// Metrikin Alg. 11, the one convexity test of icetank: convex when all cross products of consecutive edges
// have one sign (those within 1e-12 |e0| |e1| of zero, from collinear vertices, are skipped); every vertex is
// checked (the paper's loop skips the one before the last). Any winding; fewer than 3 vertices or all
// collinear: not convex.
bool isConvex(const Polygon2& p);
bool isCounterClockwise(const Polygon2& p);
double maxRadius(const Polygon2& p, const Eigen::Vector2d& about);

}  // namespace icetank
