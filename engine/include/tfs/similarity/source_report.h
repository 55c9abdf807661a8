#pragma once
// What every edit reports about its sources, so votes can be read against what is reachable:
// the floor (S of a blank image) and the cross-similarities (S of each other source's image
// against this source).
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "tfs/similarity/metric.h"

namespace tfs {

/// S of a width x height image filled with `background` against the source.
/// Throws what SimilarityMetric::score throws (InputError for an unscorable source or a size
/// other than the source's).
double floorOf(const SimilarityMetric& metric, const PreparedSource& source, int width, int height,
               Rgb8 background);

/// cross[i][j] = S of targets[j] against sources[i] (targets[j] usually prepared from source j's
/// image, so the diagonal is each source against itself). Throws what score() throws.
std::vector<std::vector<double>> crossSimilarity(const SimilarityMetric& metric,
                                                 const std::vector<const PreparedSource*>& sources,
                                                 const std::vector<const PreparedTarget*>& targets);

struct SourceInput {
    const Image* image = nullptr;
    const Mask* mask = nullptr;  ///< null = the whole image
};

struct SourceReport {
    std::size_t maskPixels = 0;
    std::size_t edgePixels = 0;
    std::string problem;          ///< non-empty when the metric cannot score this source
    std::optional<double> floor;  ///< empty when problem is set
    /// cross[j] = S of source j's image against this source (cross[i] is itself); empty when
    /// problem is set.
    std::vector<double> cross;
};

/// Prepares every source and reports its edge count, problem, floor and cross-similarities.
/// An unscorable source is reported, not thrown. Throws InputError for bad inputs
/// (checkSourceInputs) or sources of different sizes.
std::vector<SourceReport> reportSources(const SimilarityMetric& metric,
                                        const std::vector<SourceInput>& sources, Rgb8 background);

}  // namespace tfs
