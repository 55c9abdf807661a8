#include "viewpoint_search.h"

#include <QPointer>
#include <QString>
#include <QtConcurrent>

#include "worker_priority.h"

namespace tfs::gui {

void findBestViewAsync(QObject* context, std::shared_ptr<const PreparedVolume> volume,
                       TransferFunction tf, std::vector<SelectedFeature> features, double zoom,
                       Clipping clipping, std::function<void(const ViewScore&)> onDone,
                       std::function<void(const QString&)> onError) {
    QPointer<QObject> guard(context);
    (void)QtConcurrent::run(backgroundPool(), [=] {
        lowerThreadPriority();
        ViewScore best;
        QString error;
        try {
            ViewpointOptions options;
            options.zoom = zoom;
            options.settings.clipping = clipping;
            const Lut lut = buildLut(tf, volume->lutDomain(options.settings, is2D(tf)));
            best = (features.empty() ? findBestViewpoint(*volume, lut, options)
                                     : findBestViewpoint(*volume, lut, features, options))
                       .best();
        } catch (const std::exception& e) {
            error = QString::fromStdString(e.what());
        }
        QMetaObject::invokeMethod(guard, [=] {
            if (!guard) return;
            if (error.isEmpty())
                onDone(best);
            else
                onError(error);
        });
    });
}

}  // namespace tfs::gui
