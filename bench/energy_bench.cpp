// What an energy evaluation costs, the search's inner loop (docs/benchmarks.md, Energy): one
// candidate rendered through the cached path on one thread and scored, per energy, on the
// sample CT's 1/1 fuse of skin and bone; and the parts (render with and without visibility,
// preparing the target for the metric, scoring it).
//   tfs-bench-energy VOLUME TF_DIR [--benchmark_* flags]
#include <benchmark/benchmark.h>

#include <cstdio>
#include <memory>
#include <string>

#include "tfs/edit/edit_problem.h"
#include "tfs/edit/tf_encoding.h"
#include "tfs/io/volume_io.h"
#include "tfs/tf/lut.h"
#include "tfs/tf/tf_io.h"

namespace {

struct Fixture {
    std::unique_ptr<tfs::PreparedVolume> volume;
    tfs::TransferFunction skin, bone;
};
Fixture& fixture() {
    static Fixture f;
    return f;
}

tfs::EditRequest fuseRequest(const std::string& energy) {
    tfs::EditRequest r;
    r.camera.azimuth = 180;
    r.camera.elevation = 90;
    r.camera.zoom = 1.3;
    r.metric = energy;
    tfs::EditSource s, b;
    s.label = "skin";
    s.tf = fixture().skin;
    b.label = "bone";
    b.tf = fixture().bone;
    r.operations = {{tfs::EditOp::Fuse, {s, b}}};
    return r;
}

// A candidate showing both: 0.1 skin + 1 bone, semi-transparent, so every cached sample streams.
tfs::Lut candidate(const tfs::EditProblem& p) {
    const auto encoding = tfs::makeEncoding({fixture().skin, fixture().bone});
    return tfs::buildLut(encoding->linearTf(std::vector<double>{0.1, 1.0}), p.domain());
}

void evaluate(benchmark::State& state, const std::string& energy) {
    const tfs::EditProblem problem(*fixture().volume, fuseRequest(energy));
    const tfs::Lut lut = candidate(problem);
    for (auto _ : state) benchmark::DoNotOptimize(problem.evaluate(lut, 1).energy);
}

void renderPlain(benchmark::State& state) {
    const tfs::EditProblem problem(*fixture().volume, fuseRequest("edge+visibility"));
    const tfs::Lut lut = candidate(problem);
    for (auto _ : state) benchmark::DoNotOptimize(problem.cache().render(lut, 1));
    state.counters["cached_samples"] = double(problem.cache().sampleCount());
    state.counters["cache_MiB"] = double(problem.cache().bytes()) / (1 << 20);
}

void renderVisibility(benchmark::State& state) {
    const tfs::EditProblem problem(*fixture().volume, fuseRequest("edge+visibility"));
    const tfs::Lut lut = candidate(problem);
    tfs::VisibleWeights visible;
    for (auto _ : state)
        benchmark::DoNotOptimize(problem.cache().render(lut, 1, problem.attribution(), visible));
}

// A batch of `state.range(0)` candidates (weights around the one above) in one pass over the
// cache, with visibility as the search renders them; time per batch, and per candidate.
void renderBatch(benchmark::State& state) {
    const tfs::EditProblem problem(*fixture().volume, fuseRequest("edge+visibility"));
    const auto encoding = tfs::makeEncoding({fixture().skin, fixture().bone});
    std::vector<tfs::Lut> luts;
    for (int i = 0; i < state.range(0); ++i)
        luts.push_back(
            tfs::buildLut(encoding->linearTf(std::vector<double>{0.1 + 0.02 * i, 1.0 - 0.03 * i}),
                          problem.domain()));
    std::vector<const tfs::Lut*> batch;
    for (const auto& l : luts) batch.push_back(&l);
    std::vector<tfs::VisibleWeights> visible;
    for (auto _ : state)
        benchmark::DoNotOptimize(
            problem.cache().renderBatch(batch, 1, problem.attribution(), &visible));
    state.counters["per_candidate_ms"] = benchmark::Counter(
        double(state.range(0)) * 1e-3,
        benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void metric(benchmark::State& state, const std::string& name, bool prepareOnly) {
    const tfs::EditProblem problem(*fixture().volume, fuseRequest(name));
    const tfs::Image image = problem.cache().render(candidate(problem), 1);
    const auto m = tfs::makeMetric(name);
    const auto source = m->prepareSource(problem.sourceImages()[0], nullptr);
    const auto target = m->prepareTarget(image);
    for (auto _ : state) {
        if (prepareOnly)
            benchmark::DoNotOptimize(m->prepareTarget(image));
        else
            benchmark::DoNotOptimize(m->score(*source, *target));
    }
}

}  // namespace

int main(int argc, char** argv) {
    benchmark::Initialize(&argc, argv);
    if (argc != 3) {
        std::fprintf(stderr, "usage: tfs-bench-energy VOLUME TF_DIR [--benchmark_* flags]\n");
        return 2;
    }
    const std::string dir = argv[2];
    fixture().volume = std::make_unique<tfs::PreparedVolume>(tfs::loadVolume(argv[1]));
    fixture().skin = tfs::loadTransferFunction(dir + "/ct-skin.json");
    fixture().bone = tfs::loadTransferFunction(dir + "/ct-bone.json");
    for (const char* energy : {"contour", "contour-paper", "edge", "edge+visibility"})
        benchmark::RegisterBenchmark((std::string("evaluate/") + energy).c_str(), evaluate,
                                     std::string(energy))
            ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark("render/plain", renderPlain)->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark("render/visibility", renderVisibility)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark("render/batch", renderBatch)
        ->Arg(1)
        ->Arg(4)
        ->Arg(8)
        ->Arg(12)
        ->Arg(16)
        ->Unit(benchmark::kMillisecond);
    for (const char* name : {"contour", "edge"}) {
        benchmark::RegisterBenchmark((std::string("prepare-target/") + name).c_str(), metric,
                                     std::string(name), true)
            ->Unit(benchmark::kMicrosecond);
        benchmark::RegisterBenchmark((std::string("score/") + name).c_str(), metric,
                                     std::string(name), false)
            ->Unit(benchmark::kMicrosecond);
    }
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
