#pragma once
// A shaper applied to a sampled signal (`fa.shape_samples`): the commands of a run are shaped as
// functions of time by command/shaped_command.hpp; this is the same convolution on a grid.

#include <span>
#include <vector>

#include "flexarm/shaping/shaper.hpp"

namespace flexarm::shaping {

/// Shapes samples x_k = x(k dt): y_k = sum_i A_i x(k dt - t_i), where x between samples is the
/// straight line through its neighbours (so impulse times need not fall on the grid and the
/// timing stays exact), x before the first sample is the first sample and after the last one
/// the last. With `extend`, the result is longer than the input by ceil(t_N / dt) samples, so
/// that every delayed copy of a signal that ends at rest is complete; otherwise it is as long.
[[nodiscard]] std::vector<double> shapeSamples(std::span<const double> samples, double dt,
                                               const Shaper& sequence, bool extend = true);

}  // namespace flexarm::shaping
