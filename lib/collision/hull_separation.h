#pragma once
/// A proof that two point sets' convex hulls are apart: a plane between them, found by GJK (Gilbert, Johnson
/// and Keerthi's distance algorithm) on their Minkowski difference. Frames: the points of each set in its own
/// body frame, placed in the world W by a pose. Metres.
#include <vector>

#include "core/pose.h"

namespace anthroplan {

/// True only when a direction n (world frame) is found with
///   min over a of n . (X_WA a)  -  max over b of n . (X_WB b)  >  margin_m * |n|,
/// each side evaluated over every point: then every point of conv(A) and every point of conv(B) lie more than
/// margin_m apart along n, so the hulls (and whatever they hold) do not touch. False means "not proven" (the
/// hulls overlap, touch, or lie closer than the search resolves). `direction_W`, when given and nonzero, is
/// the first direction tried (a direction that separated the two before: one support pass then proves it
/// again) and receives the separating direction found. Cost: O(|A| + |B|) per iteration, at most 48
/// iterations. @pre both sets non-empty.
bool hulls_apart(const std::vector<Vec3>& points_A, const Pose& X_WA, const std::vector<Vec3>& points_B,
                 const Pose& X_WB, double margin_m, Vec3* direction_W = nullptr);

/// The same search, which also says when the hulls certainly overlap: `overlap` only when four points of the
/// Minkowski difference A - B (differences of the posed points) span a tetrahedron that holds the ball of
/// radius margin_m around the origin, so that conv(A) and conv(B) share a point (for convex shapes whose
/// vertices these are, the shapes do). `unknown` when neither is proven.
enum class HullRelation { apart, overlap, unknown };
HullRelation hull_relation(const std::vector<Vec3>& points_A, const Pose& X_WA, const std::vector<Vec3>& points_B,
                           const Pose& X_WB, double margin_m, Vec3* direction_W = nullptr);

/// A lower bound (m) of the distance between conv(A) and conv(B): the largest gap along a unit direction
/// that the search finds, min over A minus max over B (each over every point), run until it converges.
/// Within about 1e-6 of the exact hull distance when the hulls are apart; <= 0 when they touch or overlap.
/// With `point_A_W` and `normal_W`: the point of A least along the direction of that gap, and the unit
/// direction (from B towards A).
double hull_distance_lower_bound(const std::vector<Vec3>& points_A, const Pose& X_WA,
                                 const std::vector<Vec3>& points_B, const Pose& X_WB, Vec3* point_A_W = nullptr,
                                 Vec3* normal_W = nullptr);

}  // namespace anthroplan
