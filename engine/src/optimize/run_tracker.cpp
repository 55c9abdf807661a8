#include "tfs/optimize/run_tracker.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "tfs/core/error.h"

namespace tfs {

RunTracker::RunTracker(const OptimizerSettings& settings, const ProgressCallback& onProgress,
                       int seedCount)
    : settings_(settings), onProgress_(onProgress), seedCount_(seedCount) {
    result_.bestEnergy = std::numeric_limits<double>::infinity();
}

void RunTracker::record(const std::vector<std::vector<double>>& population,
                        std::span<const double> energies, long evaluations) {
    ++generation_;
    if (generation_ == 0) {
        result_.seedEnergies.assign(energies.begin(), energies.begin() + seedCount_);
    }
    // Ties keep the earliest genome, so seeds win over equal later genomes.
    const auto bestIt = std::min_element(energies.begin(), energies.end());
    const auto bestIndex = static_cast<std::size_t>(bestIt - energies.begin());
    if (result_.best.empty() || *bestIt < result_.bestEnergy) {
        result_.best = population[bestIndex];
        result_.bestEnergy = *bestIt;
    }
    double sum = 0;
    for (double e : energies) sum += e;
    const double mean = sum / static_cast<double>(energies.size());
    result_.bestPerGeneration.push_back(*bestIt);
    result_.meanPerGeneration.push_back(mean);
    result_.generations = generation_;

    if (generation_ == 0) {
        reference_ = result_.bestEnergy;
    } else if (result_.bestEnergy <
               reference_ - std::max(settings_.tolerance,
                                     settings_.relativeTolerance * std::fabs(reference_))) {
        reference_ = result_.bestEnergy;
        stalled_ = 0;
    } else {
        ++stalled_;
    }
    if (settings_.stallGenerations > 0 && stalled_ >= settings_.stallGenerations) {
        std::ostringstream reason;
        reason << "converged: best energy improved by less than "
               << std::max(settings_.tolerance, settings_.relativeTolerance * std::fabs(reference_))
               << " over " << settings_.stallGenerations << " generations";
        stopConverged(reason.str());
    } else if (generation_ >= settings_.maxGenerations) {
        done_ = true;
        result_.converged = false;
        result_.stopReason =
            "generation limit (" + std::to_string(settings_.maxGenerations) + ") reached";
    }

    if (onProgress_) {
        const Progress progress{generation_, result_.bestEnergy, mean, evaluations, result_.best};
        if (!onProgress_(progress)) throw Cancelled();
    }
}

void RunTracker::stopConverged(std::string reason) {
    done_ = true;
    result_.converged = true;
    result_.stopReason = std::move(reason);
}

Result RunTracker::finish(long evaluations) {
    result_.evaluations = evaluations;
    return result_;
}

}  // namespace tfs
