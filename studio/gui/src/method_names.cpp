#include "method_names.h"

#include <QCoreApplication>

namespace tfs::gui {

QString methodName(timeline::TweenMethod method) {
    switch (method) {
        case timeline::TweenMethod::Linear:
            return QCoreApplication::translate("tfs::gui", "Linear");
        case timeline::TweenMethod::OptimalTransport:
            return QCoreApplication::translate("tfs::gui", "Optimal transport");
        default:
            return QCoreApplication::translate("tfs::gui", "Similarity");
    }
}

QString methodTitle(timeline::TweenMethod method) {
    switch (method) {
        case timeline::TweenMethod::Linear:
            return QCoreApplication::translate("tfs::gui", "Linear TF interpolation");
        case timeline::TweenMethod::OptimalTransport:
            return QCoreApplication::translate("tfs::gui", "Optimal transport");
        default:
            return QCoreApplication::translate("tfs::gui", "Similarity tweening");
    }
}

}  // namespace tfs::gui
