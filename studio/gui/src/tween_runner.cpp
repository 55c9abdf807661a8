#include "tween_runner.h"

#include <QPointer>
#include <QtConcurrent>

#include "event_wait.h"
#include "tfs/core/error.h"
#include "worker_priority.h"

namespace tfs::gui {

TweenRunner::TweenRunner(QObject* parent) : QObject(parent) {}

TweenRunner::~TweenRunner() {
    cancel();
    wait();
}

void TweenRunner::cancel() {
    if (cancel_) cancel_->store(true);
}

void TweenRunner::wait() {
    processEventsWhile([this] { return running_; });
}

bool TweenRunner::start(std::shared_ptr<const PreparedVolume> volume, timeline::Animation animation,
                        timeline::SequenceOptions options) {
    if (running_ || !volume) return false;
    running_ = true;
    cancel_ = std::make_shared<std::atomic<bool>>(false);
    QPointer<TweenRunner> self(this);
    auto flag = cancel_;
    (void)QtConcurrent::run(
        backgroundPool(), [self, flag, volume, animation = std::move(animation), options] {
            lowerThreadPriority();
            auto frames = std::make_shared<std::vector<timeline::Frame>>();
            QString error;
            const int segments = int(animation.segments.size());
            // The studio shows every keyframe's frames: LOD merges and the time warp are export
            // steps.
            timeline::Animation whole = animation;
            whole.lod.clear();
            whole.fisheye.reset();
            timeline::SequenceOptions run = options;
            run.tween.keepGoing = [flag] { return !flag->load(); };
            // Small searches report hundreds of generations a second: the GUI hears of one every
            // 100 ms at most (and of every solved in-between), so the events never pile up.
            run.tween.onProgress = timeline::throttled(
                [self](const timeline::TweenProgress& p) {
                    QMetaObject::invokeMethod(self, [self, p] {
                        if (self) emit self->workProgress(p);
                    });
                },
                0.1);
            try {
                timeline::Sequence seq = timeline::tweenAnimation(*volume, whole, run);
                *frames = std::move(seq.frames);
                QMetaObject::invokeMethod(self, [self, segments] {
                    if (self) emit self->segmentsDone(segments);
                });
            } catch (const Cancelled&) {
                // reported as cancelled below
            } catch (const std::exception& e) {
                error = QString::fromStdString(e.what());
            }
            const bool wasCancelled = flag->load();
            QMetaObject::invokeMethod(self, [self, frames, error, wasCancelled] {
                if (!self) return;
                self->running_ = false;
                if (!error.isEmpty())
                    emit self->failed(error);
                else if (wasCancelled)
                    emit self->cancelled();
                else
                    emit self->finished(frames);
            });
        });
    return true;
}

}  // namespace tfs::gui
