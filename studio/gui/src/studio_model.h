#pragma once
// The studio's document: the open volume, the common camera and clipping, the target TF, the source
// slots of the editing workspace and the history of every TF loaded or produced. Widgets observe it
// through signals; every change of a TF that the user makes goes through the undo stack.
#include <QImage>
#include <QObject>
#include <QString>
#include <QUndoStack>
#include <memory>
#include <optional>
#include <vector>

#include "tfs/core/camera.h"
#include "tfs/core/views.h"
#include "tfs/edit/edit.h"
#include "tfs/render/renderer.h"
#include "tfs/tf/transfer_function.h"

namespace tfs::gui {

struct SourceSlot {
    QString label;
    TransferFunction tf;
    EditOp op = EditOp::Fuse;
    double vote = 1.0;         ///< fuse: V_k; blend: alpha_k
    std::optional<Mask> mask;  ///< at the edit size, drawn in `maskCamera`
    /// The mask as drawn, at the size it was drawn at: every edit size scales from it, so
    /// stepping through sizes does not wear the selection down.
    std::optional<Mask> drawnMask;
    std::optional<Camera> maskCamera;
    std::shared_ptr<const Image> image;  ///< rendered at the edit size from the camera
    /// The same view rendered at the size it is shown at, for the eye only: the selection and
    /// the scoring stay on `image` (empty: `image` is shown).
    QImage display;
};

struct HistoryItem {
    QString label;
    TransferFunction tf;
    QImage thumbnail;
};

/// The search settings the workspace exposes (small defaults: the GUI wants answers in seconds).
struct EditSettings {
    int size = 128;
    int generations = 40;
    int population = 40;
    /// The search stops early after this many generations without progress (0: never).
    int stallGenerations = OptimizerSettings{}.stallGenerations;
    std::uint64_t seed = 1;
    std::string metric = "edge+visibility";  ///< the energy (tfs/edit/energy.h)
};

class StudioModel : public QObject {
    Q_OBJECT
  public:
    explicit StudioModel(QObject* parent = nullptr);
    ~StudioModel() override;

    /// Loads and prepares the volume on a worker thread; volumeChanged on success, error() with
    /// the reader's one-line message otherwise (the current volume stays). The camera goes to
    /// the new volume's standard view (standardCamera) unless `keepCamera` (a project's own
    /// camera, set before its volume opens). Neither is an undo step: the undo stack and the
    /// history stay as they were.
    void openVolume(const QString& path, bool keepCamera = false);
    /// Takes a volume already in memory (tests, tools). Throws InputError when it is invalid.
    void setVolume(Volume volume, const QString& path);
    [[nodiscard]] bool loading() const { return loading_; }
    [[nodiscard]] std::shared_ptr<const PreparedVolume> volume() const { return volume_; }
    [[nodiscard]] QString volumePath() const { return volumePath_; }
    /// Counts the volumes opened: an undo step made for one volume knows when another is open.
    [[nodiscard]] quint64 volumeSerial() const { return volumeSerial_; }

    [[nodiscard]] const Camera& camera() const { return camera_; }
    void setCamera(const Camera& camera);
    /// The camera showing the open volume from the named side of the patient (from its patient
    /// frame; the volume axes taken as L, P, S without one), keeping the zoom. No volume: no-op.
    void showNamedView(NamedView view);
    /// That camera, centred, from the current one; the current camera when no volume is open.
    [[nodiscard]] Camera namedViewCamera(NamedView view) const;
    /// Back to the open volume's standard view, the one it opened on.
    void resetView();
    /// The view a volume opens on: from the front of the patient (anterior, head up) for a volume
    /// with a patient frame, else the studio's first view (the sample CT's face); slightly
    /// magnified, centred, in the current projection.
    [[nodiscard]] Camera standardCamera() const;

    /// The crop box and planes every render of the target, the sources and the edits use (an
    /// edit scores the clipped images). Set without undo (SetClippingCommand calls it);
    /// `interactive`: a handle is being dragged, so the view renders at reduced resolution.
    /// Another volume drops the clipping (it was in the old volume's millimetres), and the
    /// clipping undo steps of the old volume with it (SetClippingCommand).
    [[nodiscard]] const Clipping& clipping() const { return clipping_; }
    void setClipping(const Clipping& clipping, bool interactive = false);

    [[nodiscard]] const std::optional<TransferFunction>& targetTf() const { return target_; }
    /// Sets the target without undo (the undo commands call it). Adds nothing to history.
    void setTargetTf(const TransferFunction& tf);
    /// A user-level change: pushed on the undo stack as `text`, recorded in the history.
    void changeTargetTf(const TransferFunction& tf, const QString& text);

    /// Loads a ParaView preset as a new source slot; error() on a bad file. Returns success.
    bool addSourceFromFile(const QString& path);
    void addSource(const TransferFunction& tf, const QString& label);
    void removeSource(int index);
    [[nodiscard]] const std::vector<SourceSlot>& sources() const { return sources_; }
    /// Takes a source's render; one at another size than the edit size is a stale render and
    /// is ignored.
    void setSourceImage(int index, std::shared_ptr<const Image> image);
    /// Takes a source's display copy (SourceSlot::display); emits sourceDisplayChanged.
    void setSourceDisplay(int index, const QImage& image);
    void setSourceMask(int index, std::optional<Mask> mask);
    void setSourceOp(int index, EditOp op);
    void setSourceVote(int index, double vote);
    void setSourceTf(int index, const TransferFunction& tf);

    [[nodiscard]] const std::vector<HistoryItem>& history() const { return history_; }
    void addHistory(const TransferFunction& tf, const QString& label, const QImage& thumb = {});
    void setHistoryThumbnail(int index, const QImage& thumb);
    void clearThumbnails();

    EditSettings& editSettings() { return settings_; }
    [[nodiscard]] const EditSettings& editSettings() const { return settings_; }
    /// Changes the edit size: the source images are re-rendered and their selections scaled to
    /// the new size.
    void setEditSize(int size);
    /// Empties the document for another project: sources, selections, target, history and
    /// undo stack (the volume, camera and edit settings stay). Emits cleared().
    void clearDocument();
    /// The edit request of the current slots (those with a mask; a blend needs exactly two);
    /// `slotIndices`, when given, receives for every operation and source of the request the
    /// index of the slot it came from. Throws InputError when no source is selected or the
    /// volume is missing.
    [[nodiscard]] EditRequest buildRequest(
        std::vector<std::vector<int>>* slotIndices = nullptr) const;

    QUndoStack* undoStack() { return &undo_; }

  signals:
    void volumeChanged();
    void cameraChanged();
    void clippingChanged(bool interactive);
    void targetChanged();
    void sourcesChanged();          ///< a slot was added or removed
    void sourceChanged(int index);  ///< one slot's TF, mask, op, vote or image
    void sourceDisplayChanged(int index);
    void editSizeChanged(int size);
    void historyChanged();
    void cleared();
    void error(const QString& message);
    void info(const QString& message);

  private:
    std::shared_ptr<const PreparedVolume> volume_;
    QString volumePath_;
    quint64 volumeSerial_ = 0;
    bool loading_ = false;
    Camera camera_;
    Clipping clipping_;
    bool presetTarget_ = false;  ///< the target is the preset applied on opening a volume
    std::optional<TransferFunction> target_;
    std::vector<SourceSlot> sources_;
    std::vector<HistoryItem> history_;
    EditSettings settings_;
    QUndoStack undo_;
};

}  // namespace tfs::gui
