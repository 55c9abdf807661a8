#include "edit_runner.h"

#include <QElapsedTimer>
#include <QPointer>
#include <QtConcurrent>

#include "event_wait.h"
#include "qt_image.h"
#include "tfs/core/error.h"
#include "worker_priority.h"

namespace tfs::gui {

EditRunner::EditRunner(QObject* parent) : QObject(parent) {}

EditRunner::~EditRunner() {
    cancel();
    wait();
}

void EditRunner::cancel() {
    if (cancel_) cancel_->store(true);
}

void EditRunner::wait() {
    processEventsWhile([this] { return running_; });
}

bool EditRunner::start(std::shared_ptr<const PreparedVolume> volume, EditRequest request) {
    if (running_ || !volume) return false;
    running_ = true;
    cancel_ = std::make_shared<std::atomic<bool>>(false);
    QPointer<EditRunner> self(this);
    auto cancelFlag = cancel_;
    (void)QtConcurrent::run([self, cancelFlag, volume, request = std::move(request)] {
        lowerThreadPriority();
        QElapsedTimer sincePreview;
        sincePreview.start();
        const int maxGenerations = request.optimizerSettings.maxGenerations;
        auto onProgress = [&](const Progress& p) {
            if (cancelFlag->load()) return false;
            QMetaObject::invokeMethod(self, [self, p = p, maxGenerations] {
                if (self)
                    emit self->progress(p.generation, maxGenerations, p.bestEnergy, p.meanEnergy);
            });
            return !cancelFlag->load();
        };
        // The engine decodes the best genome with its own encoding: the preview is exact.
        auto onBestTf = [&](const TransferFunction& tf) {
            if (sincePreview.elapsed() <= 250) return;
            sincePreview.restart();
            try {
                const QImage image = toQImage(render(*volume, tf, request.camera, request.render));
                QMetaObject::invokeMethod(self, [self, image] {
                    if (self) emit self->preview(image);
                });
            } catch (const Error&) {
            }
        };
        std::shared_ptr<const EditResult> result;
        QString error;
        bool wasCancelled = false;
        try {
            result =
                std::make_shared<const EditResult>(runEdit(*volume, request, onProgress, onBestTf));
        } catch (const Cancelled&) {
            wasCancelled = true;
        } catch (const std::exception& e) {
            error = QString::fromStdString(e.what());
        }
        QMetaObject::invokeMethod(self, [self, result, error, wasCancelled] {
            if (!self) return;
            self->running_ = false;
            if (result)
                emit self->finished(result);
            else if (wasCancelled)
                emit self->cancelled();
            else
                emit self->failed(error);
        });
    });
    return true;
}

}  // namespace tfs::gui
