#include "source_slot_widget.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QSlider>
#include <QToolButton>
#include <QVBoxLayout>

#include "qt_image.h"
#include "selection_canvas.h"
#include "studio_model.h"
#include "tfs/core/error.h"
#include "tfs/selection/intelligent_scissors.h"
#include "tfs/selection/lazy_snapping.h"
#include "tfs/selection/masks.h"

namespace tfs::gui {

SourceSlotWidget::SourceSlotWidget(StudioModel* model, int index, QWidget* parent)
    : QFrame(parent),
      model_(model),
      index_(index),
      title_(new QLabel(this)),
      canvas_(new SelectionCanvas(this)),
      tool_(new QComboBox(this)),
      op_(new QComboBox(this)),
      vote_(new QSlider(Qt::Horizontal, this)),
      voteLabel_(new QLabel(this)),
      result_(new QLabel(this)) {
    setFrameShape(QFrame::StyledPanel);
    setObjectName(QStringLiteral("source%1").arg(index));
    auto* remove = new QToolButton(this);
    remove->setText(QStringLiteral("✕"));
    remove->setToolTip(tr("Remove this source"));
    auto* clear = new QToolButton(this);
    clear->setText(tr("Clear"));
    clear->setToolTip(tr("Clear the selection"));
    tool_->addItems({tr("Rect"), tr("Snap"), tr("Scissors")});
    tool_->setToolTip(
        tr("Rect: drag (shift adds, ctrl subtracts). Snap: left strokes inside, "
           "right outside. Scissors: click points, double-click to close."));
    op_->addItems({tr("Fuse"), tr("Blend"), tr("Delete")});
    vote_->setRange(0, 100);
    vote_->setToolTip(tr("Vote (fuse) or alpha (blend) of this source"));

    auto* head = new QHBoxLayout;
    head->addWidget(title_, 1);
    head->addWidget(remove);
    auto* tools = new QHBoxLayout;
    tools->addWidget(tool_);
    tools->addWidget(op_);
    tools->addWidget(clear);
    auto* votes = new QHBoxLayout;
    votes->addWidget(new QLabel(tr("Vote"), this));
    votes->addWidget(vote_, 1);
    votes->addWidget(voteLabel_);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->addLayout(head);
    layout->addWidget(canvas_, 1);
    layout->addLayout(tools);
    layout->addLayout(votes);
    result_->setObjectName(QStringLiteral("result"));
    result_->setToolTip(
        tr("After an edit: S, how similar the result is to this source, and the share of what "
           "reaches the screen that this source's TF classifies (blend: how far along)"));
    result_->hide();
    layout->addWidget(result_);

    connect(remove, &QToolButton::clicked, this, [this] { model_->removeSource(index_); });
    connect(clear, &QToolButton::clicked, this, [this] {
        foreground_ = background_ = Mask();
        scissors_.reset();
        canvas_->setPath({}, {});
        model_->setSourceMask(index_, std::nullopt);
    });
    connect(tool_, &QComboBox::currentIndexChanged, this, [this](int i) {
        canvas_->setTool(static_cast<SelectionCanvas::Tool>(i));
        scissors_.reset();
    });
    connect(op_, &QComboBox::currentIndexChanged, this,
            [this](int i) { model_->setSourceOp(index_, static_cast<EditOp>(i)); });
    connect(vote_, &QSlider::valueChanged, this,
            [this](int v) { model_->setSourceVote(index_, v / 100.0); });
    connect(canvas_, &SelectionCanvas::rectangleDrawn, this, &SourceSlotWidget::onRectangle);
    connect(canvas_, &SelectionCanvas::strokeDrawn, this, &SourceSlotWidget::onStroke);
    connect(canvas_, &SelectionCanvas::pointClicked, this, &SourceSlotWidget::onScissorsPoint);
    connect(canvas_, &SelectionCanvas::pointerMoved, this, &SourceSlotWidget::onScissorsMove);
    connect(canvas_, &SelectionCanvas::pathClosed, this, &SourceSlotWidget::onScissorsClose);
    refresh();
}

SourceSlotWidget::~SourceSlotWidget() = default;

namespace {

std::vector<QPoint> toQPoints(const std::vector<PixelPoint>& points) {
    std::vector<QPoint> out;
    out.reserve(points.size());
    for (const PixelPoint& p : points) out.emplace_back(p.x, p.y);
    return out;
}

}  // namespace

void SourceSlotWidget::applyMask(Mask mask, Qt::KeyboardModifiers modifiers) {
    const auto& current = model_->sources()[index_].mask;
    if (current && current->width == mask.width && (modifiers & Qt::ShiftModifier))
        mask = combineMasks(*current, mask, MaskOp::Add);
    else if (current && current->width == mask.width && (modifiers & Qt::ControlModifier))
        mask = combineMasks(*current, mask, MaskOp::Subtract);
    model_->setSourceMask(index_, mask.count() ? std::optional(std::move(mask)) : std::nullopt);
}

void SourceSlotWidget::onScissorsPoint(const QPoint& p) {
    const SourceSlot& slot = model_->sources()[index_];
    if (!slot.image) return;
    try {
        if (!scissors_ || scissorsImage_ != slot.image.get()) {
            scissors_ = std::make_unique<IntelligentScissors>(*slot.image);
            scissorsImage_ = slot.image.get();
        }
        scissors_->addPoint({p.x(), p.y()});
        canvas_->setPath(toQPoints(scissors_->path()), {});
    } catch (const Error& e) {
        emit model_->error(QString::fromStdString(e.what()));
    }
}

void SourceSlotWidget::onScissorsMove(const QPoint& p) {
    if (!scissors_ || scissors_->pointCount() == 0) return;
    try {
        // The live path: it snaps to the strongest edges between the anchor and the pointer.
        canvas_->setPath(toQPoints(scissors_->path()),
                         toQPoints(scissors_->previewTo({p.x(), p.y()})));
    } catch (const Error&) {
    }
}

void SourceSlotWidget::onScissorsClose() {
    if (!scissors_) return;
    try {
        applyMask(scissors_->closedMask(), {});
    } catch (const Error& e) {
        emit model_->error(QString::fromStdString(e.what()));
    }
    scissors_.reset();
    canvas_->setPath({}, {});
}

void SourceSlotWidget::showResult(const QString& text) {
    result_->setText(text);
    result_->setVisible(!text.isEmpty());
}

void SourceSlotWidget::refresh() {
    if (index_ >= int(model_->sources().size())) return;
    const SourceSlot& slot = model_->sources()[index_];
    title_->setText(QStringLiteral("<b>%1</b>").arg(slot.label.toHtmlEscaped()));
    title_->setToolTip(describeTf(slot.tf));
    canvas_->setImage(slot.image ? toQImage(*slot.image) : QImage());
    canvas_->setDisplayImage(slot.display);
    // A selection made in another view still counts (a multi-view edit) but would be drawn
    // over the wrong pixels here: it is named instead of drawn.
    const Camera& now = model_->camera();
    const bool sameView = !slot.maskCamera || *slot.maskCamera == now;
    canvas_->setMask(sameView ? slot.mask : std::nullopt);
    if (!sameView) title_->setText(title_->text() + tr(" <i>(selection made in another view)</i>"));
    const QSignalBlocker b1(op_), b2(vote_);
    op_->setCurrentIndex(static_cast<int>(slot.op));
    vote_->setValue(int(std::lround(slot.vote * 100)));
    voteLabel_->setText(QString::number(slot.vote, 'f', 2));
}

void SourceSlotWidget::onRectangle(const QRect& rect, Qt::KeyboardModifiers modifiers) {
    const SourceSlot& slot = model_->sources()[index_];
    if (!slot.image) return;
    try {
        applyMask(rectangleMask(slot.image->width, slot.image->height, toPixelRect(rect)),
                  modifiers);
    } catch (const Error& e) {
        emit model_->error(QString::fromStdString(e.what()));
    }
}

void SourceSlotWidget::onStroke(const std::vector<QPoint>& points, bool foreground) {
    const SourceSlot& slot = model_->sources()[index_];
    if (!slot.image) return;
    const int w = slot.image->width, h = slot.image->height;
    std::vector<PixelPoint> line;
    for (const QPoint& q : points) line.push_back({q.x(), q.y()});
    // A brush of about 2 % of the image: thick enough to hit a feature on a small source.
    Mask stroke = strokeMask(w, h, line, std::max(1, w / 50));
    Mask& side = foreground ? foreground_ : background_;
    side = side.width == w ? combineMasks(side, stroke, MaskOp::Add) : stroke;
    if (foreground_.width != w || background_.width != w) {
        emit model_->info(
            tr("Paint inside the feature with the left button and outside it with "
               "the right one"));
        return;
    }
    try {
        model_->setSourceMask(index_, lazySnap(*slot.image, foreground_, background_));
    } catch (const Error& e) {
        emit model_->error(QString::fromStdString(e.what()));
    }
}

}  // namespace tfs::gui
