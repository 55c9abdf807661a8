#pragma once
// The folder every file dialog of the studio opens in: the one a file was last chosen in
// (QSettings "files/last-folder"), while it still exists, else the samples folder the studio was
// built with, else the home folder.
#include <QString>

namespace tfs::gui {

[[nodiscard]] QString dialogFolder();
/// Remembers the folder of a chosen file (nothing for an empty path).
void rememberFolder(const QString& chosenPath);

}  // namespace tfs::gui
