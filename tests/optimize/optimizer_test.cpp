// The factory and the validation every optimizer applies before it starts.
#include "tfs/optimize/optimizer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>

#include "tfs/core/error.h"

namespace tfs {
namespace {

Problem validProblem() {
    Problem p;
    p.bounds = {{0.0, 0.0, 0.5}, {1.0, 2.0, 0.5}};
    p.energy = [](std::span<const double> g, int) { return g[0]; };
    return p;
}

// Runs `optimizer` on a mutated valid problem/settings and returns the InputError message.
std::string rejection(const std::string& optimizer,
                      const std::function<void(Problem&, OptimizerSettings&)>& spoil) {
    Problem p = validProblem();
    OptimizerSettings s;
    s.threads = 1;
    s.maxGenerations = 2;
    spoil(p, s);
    try {
        makeOptimizer(optimizer)->minimize(p, s, {});
    } catch (const InputError& e) {
        return e.what();
    }
    return "accepted";
}

TEST(MakeOptimizer, KnowsItsNames) {
    EXPECT_EQ(makeOptimizer("ga")->name(), "ga");
    EXPECT_EQ(makeOptimizer("")->name(), "ga");
    EXPECT_EQ(makeOptimizer("cmaes")->name(), "cmaes");
    for (const auto& name : optimizerNames()) EXPECT_EQ(makeOptimizer(name)->name(), name);
    EXPECT_THROW((void)makeOptimizer("simplex"), InputError);
}

TEST(ValidateProblem, AcceptsValidProblem) {
    for (const auto& name : optimizerNames()) {
        EXPECT_EQ(rejection(name, [](Problem&, OptimizerSettings&) {}), "accepted") << name;
    }
}

TEST(ValidateProblem, RejectsBadSettingsBoundsAndSeeds) {
    const double nan = std::nan("");
    const double inf = std::numeric_limits<double>::infinity();
    struct Case {
        std::function<void(Problem&, OptimizerSettings&)> spoil;
        std::string expected;  // part of the message
    };
    const std::vector<Case> cases = {
        {[](Problem&, OptimizerSettings& s) { s.population = 1; }, "population"},
        {[](Problem&, OptimizerSettings& s) { s.elitism = 50; }, "elitism"},
        {[](Problem&, OptimizerSettings& s) { s.elitism = -1; }, "elitism"},
        {[](Problem&, OptimizerSettings& s) { s.crossover = 1.5; }, "crossover"},
        {[=](Problem&, OptimizerSettings& s) { s.crossover = nan; }, "crossover"},
        {[](Problem&, OptimizerSettings& s) { s.mutation = -0.1; }, "mutation probability"},
        {[](Problem&, OptimizerSettings& s) { s.mutationScale = -1; }, "mutation scale"},
        {[](Problem&, OptimizerSettings& s) { s.maxGenerations = -1; }, "maxGenerations"},
        {[](Problem&, OptimizerSettings& s) { s.stallGenerations = -1; }, "stallGenerations"},
        {[=](Problem&, OptimizerSettings& s) { s.tolerance = nan; }, "tolerance"},
        {[](Problem&, OptimizerSettings& s) { s.threads = -2; }, "threads"},
        {[](Problem& p, OptimizerSettings&) { p.bounds = {}; }, "empty"},
        {[](Problem& p, OptimizerSettings&) { p.bounds.upper.pop_back(); }, "3 lower and 2 upper"},
        {[](Problem& p, OptimizerSettings&) { p.bounds.lower[1] = 3; }, "gene 1 are inverted"},
        {[=](Problem& p, OptimizerSettings&) { p.bounds.upper[0] = inf; }, "not finite"},
        {[](Problem& p, OptimizerSettings&) { p.energy = nullptr; }, "energy"},
        {[](Problem& p, OptimizerSettings&) {
             p.seeds = {{0.5, 0.5}};
         },
         "seed 0 has 2 genes"},
        {[](Problem& p, OptimizerSettings&) {
             p.seeds = {{0.5, 0.5, 0.5}, {0.5, 2.5, 0.5}};
         },
         "seed 1 gene 1 = 2.5 lies outside [0, 2]"},
        {[=](Problem& p, OptimizerSettings&) {
             p.seeds = {{nan, 0.5, 0.5}};
         },
         "not finite"},
        {[](Problem& p, OptimizerSettings& s) {
             s.population = 2;
             p.seeds.assign(3, {0.5, 0.5, 0.5});
         },
         "3 seeds do not fit a population of 2"},
        {[](Problem& p, OptimizerSettings&) {
             p.sampleInitial = [](std::mt19937_64&) { return std::vector<double>{0.5}; };
         },
         "initial sample has 1 genes"},
    };
    for (const auto& name : optimizerNames()) {
        for (std::size_t k = 0; k < cases.size(); ++k) {
            const std::string message = rejection(name, cases[k].spoil);
            EXPECT_NE(message.find(cases[k].expected), std::string::npos)
                << name << " case " << k << ": got '" << message << "'";
            EXPECT_EQ(message.find('\n'), std::string::npos) << "one-line message";
        }
    }
}

}  // namespace
}  // namespace tfs
