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
    (void)QtConcurrent::run([self, flag, volume, animation = std::move(animation), options] {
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
        struct Posted {
            int segmentsDone = 0, solved = -1;
            double at = -1;
        };
        auto posted = std::make_shared<Posted>();
        run.tween.onProgress = [self, posted, segments](const timeline::TweenProgress& p) {
            const int done = p.solved == p.toSolve ? segments : p.segment;
            const bool stepped = done != posted->segmentsDone;
            if (!stepped && p.solved == posted->solved && p.elapsed - posted->at < 0.1) return;
            posted->segmentsDone = done;
            posted->solved = p.solved;
            posted->at = p.elapsed;
            QMetaObject::invokeMethod(self, [self, p, stepped, done, segments] {
                if (!self) return;
                emit self->workProgress(p);
                if (stepped) emit self->progress(done, segments);
            });
        };
        try {
            timeline::Sequence seq = timeline::tweenAnimation(*volume, whole, run);
            *frames = std::move(seq.frames);
            QMetaObject::invokeMethod(self, [self, segments] {
                if (self) emit self->progress(segments, segments);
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
