#pragma once
// The geometry of seed 1's task: two parallel lines of a given length, exactly `spacing` apart,
// from a taught start point S and end point E on the work surface (2-D, surface frame, metres).
//
// Line 1 starts at S, line 2 ends at E, both along the unit direction u. With d = |E - S|,
// w = (E - S) / d and w_perp = w rotated by +90 degrees:
//   a = sqrt(d^2 - spacing^2)           (the along-line component of E - S)
//   u = (a w - spacing w_perp) / d,  n = u rotated by +90 degrees
// so that E - S = a u + spacing n: the lines are `spacing` apart whatever d is (d >= spacing).
//   p1 = S, p2 = S + length u, p3 = E - length u, p4 = E.
#include <Eigen/Core>

namespace testbed::tasks {

struct ParallelLines {
  Eigen::Vector2d p1, p2;     // line 1: p1 -> p2
  Eigen::Vector2d p3, p4;     // line 2: p3 -> p4
  Eigen::Vector2d direction;  // u
  Eigen::Vector2d normal;     // n: from line 1 towards line 2
};

// Throws std::invalid_argument (naming both distances) when |E - S| < spacing, or for
// non-positive length or spacing.
ParallelLines parallel_lines(const Eigen::Vector2d& start, const Eigen::Vector2d& end,
                             double length_m, double spacing_m);

}  // namespace testbed::tasks
