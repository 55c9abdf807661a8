#include "event_wait.h"

#include <QCoreApplication>
#include <QThread>

namespace tfs::gui {

void processEventsWhile(const std::function<bool()>& busy) {
    while (busy()) {
        QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
        QThread::msleep(2);
    }
}

}  // namespace tfs::gui
