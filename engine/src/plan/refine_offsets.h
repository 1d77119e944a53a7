#pragma once
/// \file refine_offsets.h
/// Private: a path moved only along its base's normals, x_k = b_k + d_k n_k, the
/// parametrisation of the CHOMP stage of plan_search_chomp(). The timing of every sample is
/// the base's; samples near a rest keep d_k = 0. The metric of the covariant step is the
/// bending energy of the offsets, sum_k w_k (d''_k)^2 over the base's arc length, so a step
/// A^-1 g bends the path smoothly and leaves it tangent to the base where it rejoins it.

#include "fleetbed/core/trajectory.h"

#include <Eigen/Core>

#include <vector>

namespace fleetbed {

/// Cholesky factor of a symmetric positive definite pentadiagonal matrix (bandwidth 2).
class PentadiagonalCholesky {
 public:
  /// Factorises the matrix with `diagonal` (size m), `first` (m - 1, entries (k, k + 1)) and
  /// `second` (m - 2, entries (k, k + 2)); false when it is not positive definite.
  bool factorize(const std::vector<double>& diagonal, const std::vector<double>& first,
                 const std::vector<double>& second);
  /// Solves A x = b in place (b of size m).
  void solve_in_place(double* b) const;
  int size() const { return static_cast<int>(l0_.size()); }

 private:
  std::vector<double> l0_, l1_, l2_;  // L(k, k), L(k, k - 1), L(k, k - 2)
};

/// A maximal run of movable samples first ... last of one path, with its metric block.
struct OffsetRun {
  int first = 0;
  int last = 0;
  PentadiagonalCholesky metric;
};

/// One vehicle's base path and which samples move.
struct OffsetPath {
  std::vector<Vec2> base;     ///< the base samples (m)
  std::vector<Vec2> normals;  ///< unit left normal of the base at each sample (zero if fixed)
  std::vector<bool> movable;
  std::vector<OffsetRun> runs;
};

/// Builds the offset path of `base` (a trajectory of at least two samples): sample k moves
/// when it is neither end and both its segments are at least `min_chord` long (m); the
/// normal is the left normal of the chord through its neighbours. False when a metric block
/// cannot be factorised.
bool make_offset_path(const Trajectory& base, double min_chord, OffsetPath& path);

/// The second difference over arc length of sample k's offset (0 < k < last) as coefficients
/// of d_{k-1}, d_k, d_{k+1} for the base chords h_prev, h_next (m), and its weight
/// (h_prev + h_next) / 2: d''_k = 2 ((d_{k+1} - d_k) / h_next - (d_k - d_{k-1}) / h_prev) /
/// (h_prev + h_next), the three-point rule on an uneven grid.
struct SecondDifference {
  double previous = 0.0;
  double centre = 0.0;
  double next = 0.0;
  double weight = 0.0;
};
SecondDifference offset_second_difference(double h_prev, double h_next);

/// The positions x_k = b_k + d_k n_k for the offsets `d` (one per sample).
std::vector<Vec2> offset_positions(const OffsetPath& path, const std::vector<double>& d);

/// The offset gradient of a cost whose position gradient is `position_gradient` (one per
/// sample): g_k = n_k . grad_x_k (zero where the sample is fixed), the chain rule of
/// x_k = b_k + d_k n_k.
std::vector<double> offset_gradient(const OffsetPath& path,
                                    const std::vector<Vec2>& position_gradient);

/// The covariant direction A^-1 g per run (zero outside runs).
std::vector<double> covariant_direction(const OffsetPath& path, const std::vector<double>& g);

}  // namespace fleetbed
