#include "history_labels.h"

#include <QCoreApplication>
#include <QStringList>
#include <algorithm>

namespace tfs::gui {
namespace {

QString tr(const char* text) { return QCoreApplication::translate("tfs::gui::History", text); }

QString value(double x, const QString& unit) {
    return QString::number(x, 'f', std::abs(x) >= 100 ? 0 : 1) +
           (unit.isEmpty() ? QString() : " " + unit);
}

bool samePoint(const OpacityPoint& a, const OpacityPoint& b) {
    return a.x == b.x && a.alpha == b.alpha;
}
bool sameStop(const ColorPoint& a, const ColorPoint& b) { return a.x == b.x && a.rgb == b.rgb; }

}  // namespace

QString describeEdit(const std::vector<SourceSlot>& sources,
                     const std::vector<std::vector<int>>& slotOf, const std::vector<EditOp>& ops,
                     double seconds) {
    QStringList parts;
    for (std::size_t o = 0; o < ops.size(); ++o) {
        QStringList names;
        if (o < slotOf.size())
            for (int s : slotOf[o])
                if (s >= 0 && s < int(sources.size())) {
                    const SourceSlot& slot = sources[s];
                    // Votes matter for fuse and blend only; delete takes none.
                    const bool voted = ops[o] != EditOp::Delete;
                    names
                        << (voted
                                ? QStringLiteral("%1 %2").arg(slot.label).arg(slot.vote, 0, 'f', 2)
                                : slot.label);
                }
        parts << QString::fromLatin1(toString(ops[o])) + " " + names.join(QStringLiteral(" + "));
    }
    return parts.join(QStringLiteral("; ")) + QStringLiteral(" (%1 s)").arg(seconds, 0, 'f', 1);
}

QString describeCurveChange(const TransferFunction1D& before, const TransferFunction1D& after,
                            const QString& unit) {
    const auto& a = before.opacity;
    const auto& b = after.opacity;
    if (b.size() == a.size() + 1 || a.size() == b.size() + 1) {
        const auto& longer = b.size() > a.size() ? b : a;
        const auto& shorter = b.size() > a.size() ? a : b;
        std::size_t i = 0;
        while (i < shorter.size() && samePoint(longer[i], shorter[i])) ++i;
        return (b.size() > a.size() ? tr("+ point at %1") : tr("- point at %1"))
            .arg(value(longer[i].x, unit));
    }
    std::vector<std::size_t> moved;
    for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i)
        if (!samePoint(a[i], b[i])) moved.push_back(i);
    if (a.size() == b.size() && moved.size() == 1) {
        const OpacityPoint& p = b[moved.front()];
        return tr("point %1 to %2, %3")
            .arg(moved.front() + 1)
            .arg(value(p.x, unit))
            .arg(p.alpha, 0, 'f', 2);
    }
    if (a.size() == b.size() && moved.empty()) {
        const auto& c = before.color;
        const auto& d = after.color;
        if (d.size() == c.size() + 1) return tr("+ colour stop");
        if (c.size() == d.size() + 1) return tr("- colour stop");
        for (std::size_t i = 0; i < std::min(c.size(), d.size()); ++i) {
            if (c[i].x != d[i].x)
                return tr("colour stop %1 to %2").arg(i + 1).arg(value(d[i].x, unit));
            if (!sameStop(c[i], d[i])) return tr("colour at %1").arg(value(d[i].x, unit));
        }
        return tr("curve");
    }
    return tr("%1 points").arg(std::max<std::size_t>(moved.size(), 2));
}

QString describeWidgetChange(const TransferFunction2D& before, const TransferFunction2D& after) {
    const std::size_t a = before.widgets.size(), b = after.widgets.size();
    if (b == a + 1) return tr("+ widget");
    if (a == b + 1) return tr("- widget");
    if (a == b) {
        int changed = -1, count = 0;
        for (std::size_t i = 0; i < a; ++i) {
            const auto& x = before.widgets[i];
            const auto& y = after.widgets[i];
            if (x.value != y.value || x.width != y.width || x.height != y.height ||
                x.baseWidth != y.baseWidth || x.rgb != y.rgb || x.maxOpacity != y.maxOpacity)
                changed = int(i), ++count;
        }
        if (count == 1) return tr("widget %1 changed").arg(changed + 1);
    }
    return tr("widgets");
}

}  // namespace tfs::gui
