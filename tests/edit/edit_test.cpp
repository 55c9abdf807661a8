// Known-answer edits on a synthetic phantom whose features are reachable one by one.
#include "tfs/edit/edit.h"

#include <gtest/gtest.h>

#include "phantoms.h"
#include "test_paths.h"
#include "tfs/core/error.h"
#include "tfs/core/mask_ops.h"
#include "tfs/edit/edit_problem.h"
#include "tfs/edit/tf_encoding.h"
#include "tfs/render/ray_cache.h"
#include "tfs/tf/lut.h"
#include "tfs/tf/tf_io.h"

namespace tfs {
namespace {

TransferFunction1D band(double lo, double hi, double alpha, Rgb rgb) {
    TransferFunction1D tf;
    tf.color = {{lo, rgb}, {hi, rgb}};
    tf.opacity = {{lo, 0.0}, {lo + 50, alpha}, {hi - 50, alpha}, {hi, 0.0}};
    return tf;
}

const TransferFunction1D kA = band(300, 900, 0.9, {1.0f, 0.6f, 0.4f});
const TransferFunction1D kB = band(1100, 1700, 0.9, {0.7f, 0.8f, 1.0f});

TransferFunction1D both() {
    TransferFunction1D tf = kA;
    for (auto p : kB.opacity) tf.opacity.push_back(p);
    for (auto p : kB.color) tf.color.push_back(p);
    return tf;
}

// Keeps what an edit saw and made beside the test's scratch folder, to look at when one fails.
void keepImages(const EditResult& res) {
    const auto dir = test::scratchDir();
    for (std::size_t i = 0; i < res.sourceImages.size(); ++i)
        writePng(dir / ("source" + std::to_string(i) + ".png"), res.sourceImages[i]);
    writePng(dir / "linear.png", res.linear.image);
    writePng(dir / "target.png", res.image);
}

class EditTest : public ::testing::Test {
  protected:
    PreparedVolume volume{test::sphereRows(64)};
    EditRequest request() const {
        EditRequest r;
        r.render.width = r.render.height = 128;
        r.optimizerSettings.seed = 7;
        r.optimizerSettings.maxGenerations = 40;
        return r;
    }
    static EditSource source(const std::string& label, const TransferFunction1D& tf, double w) {
        EditSource s;
        s.label = label;
        s.tf = tf;
        s.weight = w;
        return s;
    }
};

// The search scores candidates in batches: each batched evaluation is the single one, to the
// bit, whatever the batch's size (one pass, or several passes for more than RayCache::kBatch).
TEST_F(EditTest, BatchedEvaluationsAreTheSingleOnes) {
    EditRequest r = request();
    r.operations.push_back({EditOp::Fuse, {source("A", kA, 1.0), source("B", kB, 0.5)}});
    const EditProblem problem(volume, r);
    const auto encoding = makeEncoding(problem.distinctTfs());
    std::vector<Lut> luts;
    for (int i = 0; i < RayCache::kBatch + 3; ++i) {
        const std::vector<double> w{(i % 5) / 4.0, (i % 7) / 6.0};
        luts.push_back(buildLut(encoding->linearTf(w), problem.domain()));
    }
    for (const std::size_t n : {std::size_t(1), std::size_t(5), luts.size()}) {
        std::vector<const Lut*> batch;
        for (std::size_t i = 0; i < n; ++i) batch.push_back(&luts[i]);
        const auto values = problem.evaluateBatch(batch);
        ASSERT_EQ(values.size(), n);
        for (std::size_t i = 0; i < n; ++i) {
            const auto single = problem.evaluate(luts[i]);
            EXPECT_EQ(values[i].energy, single.energy) << n << " " << i;
            EXPECT_EQ(values[i].similarity, single.similarity) << n << " " << i;
            EXPECT_EQ(values[i].visibility, single.visibility) << n << " " << i;
        }
    }
    // Not all candidates alike, or the comparison above proves little.
    EXPECT_NE(problem.evaluate(luts[1]).energy, problem.evaluate(luts[2]).energy);
}

// A run of edits from one view (a tween's in-betweens) casts its rays once and gets what edits
// casting their own give; another view gets its own cache.
TEST_F(EditTest, EditsFromOneViewShareTheirRayCache) {
    EditRequest r = request();
    r.optimizerSettings.maxGenerations = 5;
    RayCacheStore store;
    std::vector<std::pair<double, double>> weights{{1.0, 0.5}, {0.3, 1.0}};
    for (const auto& [a, b] : weights) {
        EditRequest q = r;
        q.operations.push_back({EditOp::Blend, {source("A", kA, a), source("B", kB, b)}});
        const EditResult own = runEdit(volume, q);
        const EditResult shared = runEdit(volume, q, {}, {}, &store);
        EXPECT_EQ(shared.energy, own.energy);
        EXPECT_EQ(serializeTransferFunction(shared.tf), serializeTransferFunction(own.tf));
    }
    EXPECT_EQ(store.builds(), 1);
    // The same view with other sources has another support (A alone: no B cells), so another
    // cache.
    {
        EditRequest q = r;
        q.operations.push_back({EditOp::Fuse, {source("A", kA, 1.0)}});
        const EditResult own = runEdit(volume, q);
        EXPECT_EQ(runEdit(volume, q, {}, {}, &store).energy, own.energy);
        EXPECT_EQ(store.builds(), 2);
    }
    r.camera.azimuth = 40;
    r.operations.push_back({EditOp::Blend, {source("A", kA, 1.0), source("B", kB, 1.0)}});
    (void)runEdit(volume, r, {}, {}, &store);
    EXPECT_EQ(store.builds(), 3);
}

TEST_F(EditTest, FusingTwoMaterialsShowsBoth) {
    EditRequest r = request();
    r.operations.push_back({EditOp::Fuse, {source("A", kA, 1.0), source("B", kB, 1.0)}});
    const EditResult res = runEdit(volume, r);
    keepImages(res);
    ASSERT_EQ(res.terms.size(), 2u);
    EXPECT_GE(res.terms[0].similarity, 0.9);
    EXPECT_GE(res.terms[1].similarity, 0.9);
    EXPECT_LE(res.energy, res.linear.energy + 1e-12);
}

TEST_F(EditTest, FusingTwoDTransferFunctionsSearchesWidgetOpacities) {
    auto widgetTf = [](double value, Rgb rgb) {
        TransferFunction2D tf;
        TriangleWidget w;
        w.value = value;
        w.width = 700;
        w.baseWidth = 400;
        w.height = 2000;  // the phantom's gradients stay below this: the whole band counts
        w.rgb = rgb;
        w.maxOpacity = 0.9;
        tf.widgets.push_back(w);
        return tf;
    };
    EditRequest r = request();
    EditSource a, b;
    a.label = "A";
    a.tf = widgetTf(600, {1.0f, 0.6f, 0.4f});
    b.label = "B";
    b.tf = widgetTf(1400, {0.7f, 0.8f, 1.0f});
    r.operations.push_back({EditOp::Fuse, {a, b}});
    const EditResult res = runEdit(volume, r);
    keepImages(res);
    EXPECT_EQ(res.genomeSize, 2u);
    EXPECT_GE(res.terms[0].similarity, 0.9);
    EXPECT_GE(res.terms[1].similarity, 0.9);
}

TEST_F(EditTest, DeletingARegionRemovesItAndKeepsTheRest) {
    EditRequest r = request();
    EditSource s = source("A+B", both(), 1.0);
    s.mask = rectangleMask(128, 128, {0, 0, 128, 64});  // the upper row: material A
    r.operations.push_back({EditOp::Delete, {s}});
    const EditResult res = runEdit(volume, r);
    keepImages(res);
    ASSERT_EQ(res.terms.size(), 2u);
    EXPECT_EQ(res.terms[0].role, "remove");
    EXPECT_LE(res.terms[0].similarity, 0.15);
    EXPECT_GE(res.terms[1].similarity, 0.85);
}

TEST_F(EditTest, BlendingHalfAndHalfLandsNearHalfAndHalf) {
    EditRequest r = request();
    r.operations.push_back({EditOp::Blend, {source("A", kA, 0.5), source("B", kB, 0.5)}});
    const EditResult res = runEdit(volume, r);
    keepImages(res);
    EXPECT_NEAR(res.terms[0].similarity, 0.5, 0.2);
    EXPECT_NEAR(res.terms[1].similarity, 0.5, 0.2);
}

TEST_F(EditTest, SameSeedGivesTheSameResult) {
    EditRequest r = request();
    r.optimizerSettings.maxGenerations = 8;
    r.operations.push_back({EditOp::Fuse, {source("A", kA, 0.7), source("B", kB, 0.3)}});
    const EditResult a = runEdit(volume, r);
    r.optimizerSettings.threads = 1;
    const EditResult b = runEdit(volume, r);
    EXPECT_EQ(a.energy, b.energy);
    EXPECT_EQ(a.image.rgb, b.image.rgb);
}

TEST_F(EditTest, TheBestTfReportedLastIsTheResult) {
    EditRequest r = request();
    r.optimizerSettings.maxGenerations = 6;
    r.operations.push_back({EditOp::Fuse, {source("A", kA, 0.7), source("B", kB, 0.3)}});
    int calls = 0, generations = 0;
    TransferFunction last;
    const EditResult res = runEdit(
        volume, r,
        [&](const Progress&) {
            ++generations;
            return true;
        },
        [&](const TransferFunction& tf) {
            ++calls;
            last = tf;
        });
    EXPECT_EQ(generations, calls);
    EXPECT_GE(calls, 2);
    // The last reported TF is the result itself (the final generation holds the best genome),
    // decoded by the same encoding: the preview shows what the search holds.
    EXPECT_EQ(serializeTransferFunction(res.tf), serializeTransferFunction(last));
}

TEST_F(EditTest, ReportsFloorsAndCrossSimilarities) {
    EditRequest r = request();
    r.optimizerSettings.maxGenerations = 2;
    r.operations.push_back({EditOp::Fuse, {source("A", kA, 1.0), source("B", kB, 1.0)}});
    const EditResult res = runEdit(volume, r);
    keepImages(res);
    EXPECT_EQ(res.terms[0].floor, 0.0);  // contour: a blank image matches no edge
    ASSERT_EQ(res.terms[0].cross.size(), 2u);
    EXPECT_DOUBLE_EQ(res.terms[0].cross[0], 1.0);  // itself
    EXPECT_LT(res.terms[0].cross[1], 0.5);
}

TEST_F(EditTest, TargetsOverrideTheWeightAndCoherencePullsTowardsItsReference) {
    EditRequest r = request();
    r.optimizerSettings.maxGenerations = 10;
    EditSource a = source("A", kA, 0.5), b = source("B", kB, 0.5);
    a.target = 0.8;
    r.operations.push_back({EditOp::Blend, {a, b}});
    const EditResult free = runEdit(volume, r);
    EXPECT_DOUBLE_EQ(free.terms[0].target, 0.8);
    EXPECT_DOUBLE_EQ(free.terms[0].coefficient, 0.5);
    EXPECT_EQ(free.coherence, 0.0);

    r.coherenceWeight = 5.0;
    r.coherenceTo = TransferFunction{kB};
    r.warmStart = {TransferFunction{kB}};
    const EditResult pulled = runEdit(volume, r);
    EXPECT_GT(pulled.coherence, 0.0);
    EXPECT_LE(pulled.energy, pulled.linear.energy + 1e-12);
    // Pulled towards B's TF: B's contours are kept at least as well as without the pull.
    EXPECT_GE(pulled.terms[1].similarity, free.terms[1].similarity - 1e-12);
}

TEST_F(EditTest, FeatureSelectedInAnotherViewIsReRenderedFromTheCommonCamera) {
    // The user selected the upper row (material A) on a view from above-behind; the edit sees the
    // feature from the common front view: its source image shows A only, even though the source
    // TF shows both materials.
    EditRequest r = request();
    r.optimizerSettings.maxGenerations = 5;
    EditSource s = source("A+B seen from behind", both(), 1.0);
    Camera behind;
    behind.azimuth = 180;
    s.camera = behind;
    s.mask = rectangleMask(128, 128, {0, 0, 128, 60});  // upper row in that view too
    r.operations.push_back({EditOp::Fuse, {s}});
    const EditResult res = runEdit(volume, r);
    keepImages(res);
    EditSource onlyA = source("A", kA, 1.0);
    EditRequest front = request();
    front.optimizerSettings.maxGenerations = 1;
    front.operations.push_back({EditOp::Fuse, {onlyA}});
    const Image expected = runEdit(volume, front).sourceImages[0];
    EXPECT_LT(compareImages(res.sourceImages[0], expected).meanAbs, 2.0);
}

TEST_F(EditTest, FusingFeaturesSelectedInTwoViewsShowsBothFromTheCommonView) {
    // Issue 4, end to end: material A picked on a view from behind, material B on a view from
    // the side, fused from the common front camera: the result shows both.
    EditRequest r = request();
    r.optimizerSettings.maxGenerations = 15;
    EditSource a = source("A from behind", both(), 1.0), b = source("B from the side", both(), 1.0);
    Camera behind, side;
    behind.azimuth = 180;
    side.azimuth = 90;
    a.camera = behind;
    a.mask = rectangleMask(128, 128, {0, 0, 128, 60});  // the upper row: A
    b.camera = side;
    b.mask = rectangleMask(128, 128, {0, 68, 128, 60});  // the lower row: B
    r.operations.push_back({EditOp::Fuse, {a, b}});
    const EditResult res = runEdit(volume, r);
    keepImages(res);
    EXPECT_GE(res.terms[0].similarity, 0.9);
    EXPECT_GE(res.terms[1].similarity, 0.9);
    // The two source images really hold different features: each matches the other poorly.
    EXPECT_LT(res.terms[0].cross[1], 0.5);
    EXPECT_LT(res.terms[1].cross[0], 0.5);
}

TEST_F(EditTest, BadVotesAndMasksAreRejected) {
    EditRequest r = request();
    r.operations.push_back({EditOp::Fuse, {source("A", kA, 1.5)}});
    EXPECT_THROW(runEdit(volume, r), InputError);
    r.operations[0].sources[0].weight = 0.5;
    r.operations[0].sources[0].mask = Mask(64, 64, 255);  // wrong size
    EXPECT_THROW(runEdit(volume, r), InputError);
    r.operations[0].sources[0].mask = Mask(128, 128, 0);  // empty
    EXPECT_THROW(runEdit(volume, r), InputError);
    r.operations[0] = {EditOp::Blend, {source("A", kA, 0.5)}};
    EXPECT_THROW(runEdit(volume, r), InputError);
}

TEST_F(EditTest, SourceTheMetricCannotScoreInItsMaskIsAnError) {
    // An empty corner: blank for the default energy's edge metric, edge-free for contour.
    for (const auto& [metric, reason] :
         {std::pair{"edge+visibility", "blank"}, std::pair{"contour", "no edges"}}) {
        EditRequest r = request();
        r.metric = metric;
        EditSource s = source("A", kA, 1.0);
        s.mask = rectangleMask(128, 128, {0, 0, 8, 8});
        r.operations.push_back({EditOp::Fuse, {s}});
        try {
            runEdit(volume, r);
            FAIL() << "expected InputError for " << metric;
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find(reason), std::string::npos) << e.what();
            EXPECT_NE(std::string(e.what()).find("source 1 (A)"), std::string::npos) << e.what();
        }
    }
}

}  // namespace
}  // namespace tfs
