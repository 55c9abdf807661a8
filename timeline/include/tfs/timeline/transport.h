#pragma once
// Optimal-transport TF interpolation (the default TF interpolation of Inviwo's animation module).
// Linear interpolation fades a feature out where it was and in where it goes; displacement
// interpolation treats opacity as mass on the data-value axis and moves it there, so a peak
// travels along the value axis and keeps its shape. See docs/timeline.md ("Optimal transport").
#include <vector>

#include "tfs/tf/transfer_function.h"

namespace tfs::timeline {

/// Displacement interpolation of the 1D opacity between a (t = 0) and b (t = 1), colours carried.
///
/// On the domain [lo, hi] spanned by both TFs' opacity points, opacity alpha(x) is a mass density
/// with total M = integral of alpha; the normalised CDFs F_a, F_b have quantile functions Q_a, Q_b.
/// Mass quantile u moves from Q_a(u) to Q_b(u): Q_t(u) = (1 - t) Q_a(u) + t Q_b(u), the total mass
/// is M_t = (1 - t) M_a + t M_b, and the quantile carries the colour (1 - t) c_a(Q_a(u)) +
/// t c_b(Q_b(u)). The opacity at Q_t(u) is the density M_t / Q_t'(u), which works out as the
/// harmonic mean of alpha_a(Q_a(u)) and alpha_b(Q_b(u)) weighted by (1 - t) M_a and t M_b, so it
/// never exceeds the larger keyframe opacity (the result stays in [0, 1]).
///
/// Mass and points: the opacity values (per unit ray distance, see RenderSettings) are used as the
/// mass density along the value axis as they are, so a TF's mass is the exact integral of its
/// piecewise-linear opacity, and a transported density is written back as opacity points. The
/// density is sampled at Q_t(u) for about 800 levels u (every level at which either TF's opacity
/// has a point, 256 even levels, and the levels of 256 even value steps of each TF, so value steps
/// are at most (hi - lo) / 256 inside the support), with opacity 0 across every gap in the
/// transported support and outside it on [lo, hi]; then the points that linear interpolation
/// between their kept neighbours reproduces (opacity and colour within 2e-4) are dropped. Points
/// are sorted (equal x where the density steps). Beyond [lo, hi] the result is constant, like any
/// TF.
///
/// When either keyframe has no mass (opacity 0 everywhere on [lo, hi]) there is nothing to move:
/// the result is the linear fade lerp(a, b, t). t is clamped to [0, 1].
TransferFunction1D transport(const TransferFunction1D& a, const TransferFunction1D& b, double t);

/// Widget pairs of a 2D transport: matched[i] = (index in a, index in b).
struct WidgetMatching {
    std::vector<std::pair<int, int>> matched;
    std::vector<int> unmatchedA, unmatchedB;
};

/// The assignment of min(|a|, |b|) widget pairs of least total cost, the cost of a pair being the
/// squared distance between the widgets' centres (value, height / 2) in (value, gradient
/// magnitude) space, each axis divided by the extent of all widgets of both TFs along it (so
/// value and gradient units weigh alike). Hungarian method; ties go to the lower indices.
WidgetMatching matchWidgets(const TransferFunction2D& a, const TransferFunction2D& b);

/// 2D TFs: widgets matched by matchWidgets; a matched pair moves linearly (value, width, height,
/// base width, colour, maximum opacity); an unmatched widget of a fades out (opacity (1 - t)),
/// one of b fades in (opacity t). Widgets are listed matched pairs first (in a's order), then a's
/// unmatched, then b's, so successive frames list the same widget at the same index.
TransferFunction2D transport(const TransferFunction2D& a, const TransferFunction2D& b, double t);

/// Throws InputError when one is 1D and the other 2D.
TransferFunction transport(const TransferFunction& a, const TransferFunction& b, double t);

}  // namespace tfs::timeline
