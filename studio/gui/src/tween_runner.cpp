#include "tween_runner.h"

#include <QPointer>
#include <QtConcurrent>

#include "event_wait.h"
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
        try {
            for (int s = 0; s < segments && !flag->load(); ++s) {
                // A two-keyframe animation per segment: the library's own sequence assembly,
                // with a progress step between segments.
                timeline::Animation part = animation;
                part.keyframes = {animation.keyframes[s], animation.keyframes[s + 1]};
                part.segments = {animation.segments[s]};
                part.lod.clear();
                part.fisheye.reset();
                timeline::Sequence seq = timeline::tweenAnimation(*volume, part, options);
                for (std::size_t f = s == 0 ? 0 : 1; f < seq.frames.size(); ++f) {
                    seq.frames[f].segment = s;
                    frames->push_back(std::move(seq.frames[f]));
                }
                QMetaObject::invokeMethod(self, [self, s, segments] {
                    if (self) emit self->progress(s + 1, segments);
                });
            }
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
