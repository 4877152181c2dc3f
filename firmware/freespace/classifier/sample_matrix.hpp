// How colour samples are laid out for the mixture code.
#pragma once

#include <Eigen/Core>

namespace autochroma::freespace {

// Samples as d rows by N columns, one column a sample. Row-major, so each
// feature dimension is contiguous across the samples: the E- and M-steps run
// along rows in SIMD. Assigning any Eigen matrix of that shape converts.
using SampleMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
// A SampleMatrix or a block of its columns (middleCols, leftCols), without a copy.
using SampleView = Eigen::Ref<const SampleMatrix, 0, Eigen::OuterStride<>>;
using SampleBlock = Eigen::Ref<SampleMatrix, 0, Eigen::OuterStride<>>;

// Columns per block when a pass over many samples is split so that its
// K x block intermediates stay in the L2 cache.
inline constexpr Eigen::Index kSampleBlock = 2048;

}  // namespace autochroma::freespace
