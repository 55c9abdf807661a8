#pragma once
// Transfer functions as data, no GUI: a 1D piecewise-linear colour and opacity map over data
// values (ParaView's colour-map preset model), and a 2D map over data value x gradient magnitude
// built from Kniss-style inverted-triangle widgets.
#include <array>
#include <string>
#include <variant>
#include <vector>

namespace tfs {

using Rgb = std::array<float, 3>;  ///< linear 0..1

struct ColorPoint {
    double x = 0.0;  ///< data value
    Rgb rgb{0, 0, 0};
};

struct OpacityPoint {
    double x = 0.0;          ///< data value
    double alpha = 0.0;      ///< 0..1, opacity per unit distance (see RenderSettings)
    double midpoint = 0.5;   ///< ParaView's midpoint/sharpness; kept for round trips,
    double sharpness = 0.0;  ///< the renderer interpolates linearly (midpoint 0.5, sharpness 0)
};

/// Piecewise-linear colour and opacity over data values; constant beyond the first/last point.
/// Points may share an x (a step); at that x the later point's value holds. Empty lists evaluate
/// to black / opacity 0 (validate() rejects them).
struct TransferFunction1D {
    std::string name = "tfstudio";
    std::string colorSpace = "RGB";
    std::vector<ColorPoint> color;      ///< sorted by x
    std::vector<OpacityPoint> opacity;  ///< sorted by x

    [[nodiscard]] Rgb colorAt(double x) const;
    [[nodiscard]] double opacityAt(double x) const;
};

/// A Kniss inverted-triangle widget in (value, gradient magnitude) space. Its apex sits at
/// (value, 0); at gradient magnitude g in [0, height] it spans value +- halfWidth(g) with
/// halfWidth(g) = baseWidth/2 + (width - baseWidth)/2 * g/height. Opacity is maxOpacity on the
/// centre line and ramps linearly to 0 at the sides; zero above `height`.
struct TriangleWidget {
    double value = 0.0;      ///< data value of the apex / centre line
    double width = 1.0;      ///< data-value width at the top (g = height)
    double height = 1.0;     ///< gradient-magnitude extent (data units per mm)
    double baseWidth = 0.0;  ///< width at g = 0 (0 = a true triangle)
    Rgb rgb{1, 1, 1};
    double maxOpacity = 1.0;  ///< 0..1

    /// Opacity of this widget at (value v, gradient magnitude g).
    [[nodiscard]] double opacityAt(double v, double g) const;
};

/// 2D TF: colour is the opacity-weighted mean of the overlapping widgets' colours, opacity is
/// 1 - prod(1 - a_i) over the widgets (so widgets never exceed 1 together). Where no widget
/// covers a point the colour is black.
struct TransferFunction2D {
    std::string name = "tfstudio";
    std::vector<TriangleWidget> widgets;

    [[nodiscard]] double opacityAt(double v, double g) const;
    /// Colour and opacity together (cheaper than two calls).
    [[nodiscard]] std::array<float, 4> rgbaAt(double v, double g) const;
};

using TransferFunction = std::variant<TransferFunction1D, TransferFunction2D>;

/// Throws InputError (prefixed with `what`, e.g. the file name) on NaN/inf, unsorted or empty
/// point lists, opacities or colours outside [0,1], widgets with width/height <= 0.
/// Also: decreasing x (equal x is allowed), midpoint/sharpness outside [0,1], baseWidth outside
/// [0, width], and a 2D TF without widgets.
void validate(const TransferFunction1D& tf, const std::string& what = {});
void validate(const TransferFunction2D& tf, const std::string& what = {});
void validate(const TransferFunction& tf, const std::string& what = {});

[[nodiscard]] inline bool is2D(const TransferFunction& tf) {
    return std::holds_alternative<TransferFunction2D>(tf);
}

}  // namespace tfs
