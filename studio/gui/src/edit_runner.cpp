#include "edit_runner.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QPointer>
#include <QThread>
#include <QtConcurrent>
#include <vector>

#include "qt_image.h"
#include "tfs/core/error.h"
#include "tfs/edit/tf_encoding.h"
#include "worker_priority.h"

namespace tfs::gui {
namespace {

/// The distinct source TFs in request order: the genome's layout in the engine's editor.
std::vector<TransferFunction> sourceTfs(const EditRequest& request) {
    std::vector<TransferFunction> tfs;
    for (const EditOperation& op : request.operations)
        for (const EditSource& s : op.sources) tfs.push_back(s.tf);
    return tfs;
}

}  // namespace

EditRunner::EditRunner(QObject* parent) : QObject(parent) {}

EditRunner::~EditRunner() {
    cancel();
    wait();
}

void EditRunner::cancel() {
    if (cancel_) cancel_->store(true);
}

void EditRunner::wait() {
    while (running_) {
        QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
        QThread::msleep(2);
    }
}

bool EditRunner::start(std::shared_ptr<const PreparedVolume> volume, EditRequest request) {
    if (running_ || !volume) return false;
    running_ = true;
    cancel_ = std::make_shared<std::atomic<bool>>(false);
    QPointer<EditRunner> self(this);
    auto cancelFlag = cancel_;
    (void)QtConcurrent::run([self, cancelFlag, volume, request = std::move(request)] {
        lowerThreadPriority();
        // The preview decodes the best genome with an encoding of the same sources; the engine's
        // own encoding may have widened its bounds, so the preview is close, the result exact.
        std::unique_ptr<TfEncoding> encoding;
        try {
            encoding = makeEncoding(sourceTfs(request));
        } catch (const Error&) {
        }
        QElapsedTimer sincePreview;
        sincePreview.start();
        const int maxGenerations = request.optimizerSettings.maxGenerations;
        auto onProgress = [&](const Progress& p) {
            if (cancelFlag->load()) return false;
            QMetaObject::invokeMethod(self, [self, p = p, maxGenerations] {
                if (self)
                    emit self->progress(p.generation, maxGenerations, p.bestEnergy, p.meanEnergy);
            });
            if (encoding && p.best.size() == encoding->size() && sincePreview.elapsed() > 250) {
                sincePreview.restart();
                try {
                    RenderSettings settings = request.render;
                    const QImage image = toQImage(
                        render(*volume, encoding->decode(p.best), request.camera, settings));
                    QMetaObject::invokeMethod(self, [self, image] {
                        if (self) emit self->preview(image);
                    });
                } catch (const Error&) {
                }
            }
            return !cancelFlag->load();
        };
        std::shared_ptr<const EditResult> result;
        QString error;
        bool wasCancelled = false;
        try {
            result = std::make_shared<const EditResult>(runEdit(*volume, request, onProgress));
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
