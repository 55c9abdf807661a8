#include "edit_runner.h"

#include <QElapsedTimer>
#include <QPointer>
#include <QtConcurrent>
#include <optional>

#include "event_wait.h"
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
    (void)QtConcurrent::run(backgroundPool(), [self, cancelFlag, volume,
                                               request = std::move(request)] {
        lowerThreadPriority();
        // The best TF reaches the GUI at most every 250 ms: the latest one waits for its turn
        // (checked again every generation), so a search whose best stops changing early still
        // shows it.
        QElapsedTimer sincePreview;
        std::optional<TransferFunction> unsent;
        auto sendBest = [&] {
            if (!unsent || (sincePreview.isValid() && sincePreview.elapsed() < 250)) return;
            sincePreview.start();
            QMetaObject::invokeMethod(self, [self, tf = std::move(*unsent)] {
                if (self) emit self->bestTf(tf);
            });
            unsent.reset();
        };
        const int maxGenerations = request.optimizerSettings.maxGenerations;
        auto onProgress = [&](const Progress& p) {
            if (cancelFlag->load()) return false;
            QMetaObject::invokeMethod(self, [self, p = p, maxGenerations] {
                if (self)
                    emit self->progress(p.generation, maxGenerations, p.bestEnergy, p.meanEnergy);
            });
            sendBest();
            return !cancelFlag->load();
        };
        // The engine decodes the best genome with its own encoding: the preview is exact.
        auto onBestTf = [&](const TransferFunction& tf) {
            unsent = tf;
            sendBest();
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
