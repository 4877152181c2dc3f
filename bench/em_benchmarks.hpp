// freespace_bench's GMM fitting benchmarks (em_benchmarks.cpp): our EM beside
// cv::ml::EM, and scikit-learn from scripts/sklearn-em-baseline, on the same
// 10^5 3-D colour samples.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "base/expected.hpp"
#include "bench_support.hpp"
#include "freespace/classifier/sample_matrix.hpp"

namespace autochroma::bench {

// The samples every EM benchmark fits: a five-colour floor, 3 x 10^5.
const freespace::SampleMatrix& emSamples();

// The summary lines of the EM benchmarks (ratios against cv::ml::EM).
std::vector<Comparison> emComparisons();

// Reads scripts/sklearn-em-baseline's medians for the footer; an error names the file.
base::Status useSklearnBaseline(const std::string& path);

// The footer: likelihoods, and the table of ours, OpenCV and scikit-learn.
void printEmFooter(std::ostream& out);

}  // namespace autochroma::bench
