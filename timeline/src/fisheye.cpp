#include "tfs/timeline/fisheye.h"

#include <algorithm>
#include <cmath>

#include "tfs/core/error.h"

namespace tfs::timeline {

std::vector<double> fisheyeDurations(const std::vector<double>& base,
                                     const std::vector<double>& positions, double focus,
                                     double distortion, double total) {
    if (base.size() != positions.size())
        throw InputError("fisheye", "one position per frame is needed");
    if (!(distortion >= 0)) throw InputError("fisheye", "distortion must be >= 0");
    if (!(total > 0)) throw InputError("fisheye", "total duration must be > 0");
    double maxDistance = 0;
    for (std::size_t j = 0; j < base.size(); ++j) {
        if (!(base[j] > 0)) throw InputError("fisheye", "frame durations must be > 0");
        maxDistance = std::max(maxDistance, std::abs(positions[j] - focus));
    }
    std::vector<double> out(base.size());
    double sum = 0;
    for (std::size_t j = 0; j < base.size(); ++j) {
        const double x = maxDistance > 0 ? std::abs(positions[j] - focus) / maxDistance : 0.0;
        const double magnification = (distortion + 1.0) / std::pow(distortion * x + 1.0, 2.0);
        out[j] = base[j] * magnification;
        sum += out[j];
    }
    for (double& d : out) d *= total / sum;
    return out;
}

}  // namespace tfs::timeline
