#include "file_folders.h"

#include <QDir>
#include <QFileInfo>
#include <QSettings>

namespace tfs::gui {

QString dialogFolder() {
    const QString last = QSettings().value("files/last-folder").toString();
    if (!last.isEmpty() && QFileInfo(last).isDir()) return last;
#ifdef TFS_SAMPLES_DIR
    if (QFileInfo(TFS_SAMPLES_DIR).isDir()) return QStringLiteral(TFS_SAMPLES_DIR);
#endif
    return QDir::homePath();
}

void rememberFolder(const QString& chosenPath) {
    if (chosenPath.isEmpty()) return;
    QSettings().setValue("files/last-folder", QFileInfo(chosenPath).absolutePath());
}

}  // namespace tfs::gui
