#pragma once
// Internal to the normals module: the area of a triangle inside a disk at a kernel rim, where one
// or two corners are inside (the common case, without the general boundary walk of
// triangle_disk_area), and the circular segment it needs.

#include <algorithm>
#include <cmath>

#include "front_propagation.h"

namespace lq {
namespace detail {

using front::cross2;
using front::sq;

// θ - sin θ for the arc from e to i (counter-clockwise, both on the circle of radius r, r2 = r²):
// the circular segment between the chord and the arc is r²/2 (θ - sin θ). Short minor arcs (the
// common case at a kernel rim) use the series in x = sin(θ/2) = chord / 2r,
//   θ - sin θ = 2 (asin x - x sqrt(1 - x²)) = 2 (2/3 x³ + 1/5 x⁵ + 3/28 x⁷ + 5/72 x⁹ + 35/704 x¹¹ + ...),
// to a relative error below 1e-11 for x < 0.1; other arcs use atan2.
inline double theta_minus_sin(double ex, double ey, double ix, double iy, double r2) {
  const double cr = cross2(ex, ey, ix, iy);
  if (cr >= 0) {
    const double x2 = (sq(ix - ex) + sq(iy - ey)) / (4 * r2);
    if (x2 < 0.01) {
      const double x = std::sqrt(x2);
      return 2 * x * x2 *
             (2.0 / 3 + x2 * (1.0 / 5 + x2 * (3.0 / 28 + x2 * (5.0 / 72 + x2 * (35.0 / 704)))));
    }
  }
  const double s = cr / r2;
  double th = std::atan2(s, (ex * ix + ey * iy) / r2);
  if (th < 0) th += 2 * M_PI;
  return th - s;
}

// Area of the counter-clockwise triangle P (relative to the disk center) inside the disk of
// radius² r2, when n_in (1 or 2) of its corners are inside (d2: their squared distances). False
// when the case is not the simple one (one corner inside and the opposite edge dipping into the
// disk): the caller then walks the boundary in general.
inline bool rim_clip_area(const double P[3][2], const double d2[3], int n_in, double r2,
                          double& out) {
  {
    // The common case at a kernel rim, without the general walk: rotate so that corner 0 is the
    // odd one out (the only corner inside, or the only one outside); the circle then crosses
    // edges 0-1 and 2-0 once each (and edge 1-2 not at all when two corners are inside; when one
    // is, edge 1-2 may dip into the disk: the general walk below handles that).
    const bool in0 = d2[0] <= r2, in1 = d2[1] <= r2;
    const int odd = n_in == 1 ? (in0 ? 0 : in1 ? 1 : 2) : (!in0 ? 0 : !in1 ? 1 : 2);
    const double* q0 = P[odd];
    const double* q1 = P[(odd + 1) % 3];
    const double* q2 = P[(odd + 2) % 3];
    const double e0 = d2[odd], e1 = d2[(odd + 1) % 3], e2 = d2[(odd + 2) % 3];
    bool simple = true;
    if (n_in == 1) {  // does edge 1-2 (both outside) reach into the disk?
      const double dx = q2[0] - q1[0], dy = q2[1] - q1[1];
      const double A = dx * dx + dy * dy, B = q1[0] * dx + q1[1] * dy;
      simple = !(B < 0 && B > -A && e1 - B * B / A < r2);
    }
    if (simple) {
      // Crossing of the segment from the inside point `in` to the outside point `out`.
      auto crossing = [r2](const double* pin, double din, const double* pout, double out[2]) {
        const double dx = pout[0] - pin[0], dy = pout[1] - pin[1];
        const double A = dx * dx + dy * dy, B = pin[0] * dx + pin[1] * dy, C = din - r2;
        const double root = std::sqrt(std::max(0.0, B * B - A * C));
        // t = (-B + root) / A, written without cancellation (C <= 0, so B + root >= 0).
        const double t = B + root > 0 ? -C / (B + root) : 0.0;
        out[0] = pin[0] + t * dx;
        out[1] = pin[1] + t * dy;
      };
      double X[2], Y[2], area2;  // X: where the boundary leaves the disk, Y: where it re-enters
      if (n_in == 1) {           // corner 0 inside: leaves on edge 0-1, re-enters on edge 2-0
        crossing(q0, e0, q1, X);
        crossing(q0, e0, q2, Y);
        area2 = cross2(q0[0], q0[1], X[0], X[1]) + cross2(X[0], X[1], Y[0], Y[1]) +
                cross2(Y[0], Y[1], q0[0], q0[1]);
      } else {  // corner 0 outside: re-enters on edge 0-1, leaves on edge 2-0
        crossing(q1, e1, q0, Y);
        crossing(q2, e2, q0, X);
        area2 = cross2(Y[0], Y[1], q1[0], q1[1]) + cross2(q1[0], q1[1], q2[0], q2[1]) +
                cross2(q2[0], q2[1], X[0], X[1]) + cross2(X[0], X[1], Y[0], Y[1]);
      }
      const double area = 0.5 * area2 + 0.5 * r2 * theta_minus_sin(X[0], X[1], Y[0], Y[1], r2);
      out = std::max(0.0, area);
      return true;
    }
  }
  return false;
}

}  // namespace detail
}  // namespace lq
