#include "async_renderer.h"

#include <QPointer>
#include <QThreadPool>
#include <QtConcurrent>

#include "event_wait.h"
#include "qt_image.h"
#include "tfs/core/error.h"
#include "worker_priority.h"

namespace tfs::gui {

AsyncRenderer::AsyncRenderer(QObject* parent) : QObject(parent) {}

AsyncRenderer::~AsyncRenderer() {
    pending_.clear();
    waitForIdle();
}

void AsyncRenderer::request(int channel, RenderJob job) {
    if (!job.volume) return;
    if (running_.value(channel, false)) {
        pending_.insert(channel, std::move(job));
        return;
    }
    start(channel, std::move(job));
}

bool AsyncRenderer::busy() const { return inFlight_ > 0 || !pending_.isEmpty(); }

void AsyncRenderer::waitForIdle() {
    processEventsWhile([this] { return busy(); });
}

void AsyncRenderer::start(int channel, RenderJob job) {
    running_.insert(channel, true);
    ++inFlight_;
    QPointer<AsyncRenderer> self(this);
    (void)QtConcurrent::run(backgroundPool(), [self, channel, job = std::move(job)] {
        lowerThreadPriority();
        std::shared_ptr<const Image> raw;
        QString error;
        try {
            RenderSettings settings;
            settings.width = settings.height = job.size;
            settings.clipping = job.clipping;
            raw = std::make_shared<const Image>(render(*job.volume, job.tf, job.camera, settings));
        } catch (const std::exception& e) {
            error = QString::fromStdString(e.what());
        }
        const QImage image = raw ? toQImage(*raw) : QImage();
        if (!self) return;
        QMetaObject::invokeMethod(self, [self, channel, image, raw, error] {
            if (!self) return;
            --self->inFlight_;
            self->running_.insert(channel, false);
            if (raw)
                emit self->rendered(channel, image, raw);
            else
                emit self->failed(channel, error);
            if (self->pending_.contains(channel))
                self->start(channel, self->pending_.take(channel));
        });
    });
}

}  // namespace tfs::gui
