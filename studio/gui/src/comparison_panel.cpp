#include "comparison_panel.h"

#include <QGridLayout>
#include <QLabel>
#include <QPointer>
#include <QProgressBar>
#include <QPushButton>
#include <QSlider>
#include <QVBoxLayout>
#include <QtCharts>
#include <QtConcurrent>
#include <algorithm>
#include <cmath>
#include <iterator>

#include "event_wait.h"
#include "method_names.h"
#include "qt_image.h"
#include "studio_model.h"
#include "tfs/core/error.h"
#include "timeline_model.h"
#include "viewport_widget.h"
#include "worker_priority.h"

namespace tfs::gui {
namespace {

QChartView* makeChartView(const QString& title, QWidget* parent) {
    auto* chart = new QChart;
    chart->setTitle(title);
    chart->legend()->setAlignment(Qt::AlignBottom);
    auto* view = new QChartView(chart, parent);
    view->setRenderHint(QPainter::Antialiasing);
    view->setMinimumHeight(200);
    return view;
}

/// One colour per compared method, in kComparedMethods order (the comparison video's).
QColor methodColour(std::size_t run) {
    static const QColor colours[] = {{230, 120, 0}, {0, 150, 60}, {120, 0, 180}};
    return colours[run % std::size(colours)];
}

/// One line per metric over the frame index; a target is dashed.
QLineSeries* series(const QString& name, const std::vector<double>& values, const QColor& colour,
                    bool dashed = false) {
    auto* s = new QLineSeries;
    s->setName(name);
    QPen pen(colour, 2);
    if (dashed) pen.setStyle(Qt::DashLine);
    s->setPen(pen);
    for (std::size_t i = 0; i < values.size(); ++i) s->append(double(i), values[i]);
    return s;
}

bool sameValues(const std::vector<double>& a, const std::vector<double>& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (std::abs(a[i] - b[i]) > 1e-12) return false;
    return true;
}

void setSeries(QChartView* view, const std::vector<QLineSeries*>& lines, const QString& yTitle) {
    QChart* chart = view->chart();
    chart->removeAllSeries();
    for (QAbstractAxis* axis : chart->axes()) chart->removeAxis(axis);
    for (QLineSeries* line : lines) chart->addSeries(line);
    chart->createDefaultAxes();
    if (!chart->axes(Qt::Horizontal).isEmpty())
        chart->axes(Qt::Horizontal)[0]->setTitleText("frame");
    if (!chart->axes(Qt::Vertical).isEmpty()) chart->axes(Qt::Vertical)[0]->setTitleText(yTitle);
}

}  // namespace

ComparisonPanel::ComparisonPanel(StudioModel* studio, TimelineModel* timeline, QWidget* parent)
    : QWidget(parent),
      studio_(studio),
      timeline_(timeline),
      run_(new QPushButton(tr("Compare linear, optimal-transport and similarity tweens"), this)),
      busy_(new QProgressBar(this)),
      summary_(new QLabel(this)),
      scrub_(new QSlider(Qt::Horizontal, this)),
      changeChart_(makeChartView(tr("Change between frames (mean ΔE, CIELAB)"), this)),
      rampChart_(makeChartView(tr("S to the segment's first keyframe, and the S aimed at"), this)) {
    busy_->setRange(0, 1);
    busy_->setValue(0);
    scrub_->setEnabled(false);
    summary_->setWordWrap(true);
    auto* grid = new QGridLayout;
    const int columns = int(kComparedMethods.size());
    for (int c = 0; c < columns; ++c) {
        const timeline::TweenMethod method = kComparedMethods[std::size_t(c)];
        auto* view = new ViewportWidget(this);
        view->setPlaceholder(methodName(method).toLower());
        view->setAttribute(Qt::WA_TransparentForMouseEvents);
        views_.push_back(view);
        grid->addWidget(new QLabel(QString("<b>%1</b>").arg(methodTitle(method)), this), 0, c);
        grid->addWidget(view, 1, c);
    }
    // The charts share the row below the columns, half of it each.
    auto* charts = new QHBoxLayout;
    charts->addWidget(changeChart_);
    charts->addWidget(rampChart_);
    grid->addLayout(charts, 2, 0, 1, columns);
    grid->setRowStretch(1, 3);
    grid->setRowStretch(2, 2);
    auto* top = new QHBoxLayout;
    top->addWidget(run_);
    top->addWidget(busy_, 1);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(top);
    layout->addLayout(grid, 1);
    layout->addWidget(scrub_);
    layout->addWidget(summary_);
    connect(run_, &QPushButton::clicked, this, &ComparisonPanel::compare);
    connect(studio_, &StudioModel::cleared, this, &ComparisonPanel::clear);
    connect(scrub_, &QSlider::valueChanged, this, &ComparisonPanel::showFrame);
}

ComparisonPanel::~ComparisonPanel() {
    processEventsWhile([this] { return running_; });
}

void ComparisonPanel::clear() {
    ++generation_;
    result_.reset();
    setSeries(changeChart_, {}, tr("ΔE"));
    setSeries(rampChart_, {}, tr("S"));
    summary_->clear();
    scrub_->setEnabled(false);
    for (ViewportWidget* view : views_) view->setImage({});
}

bool ComparisonPanel::compare() {
    if (running_) return false;
    timeline::Animation animation;
    try {
        if (!studio_->volume()) throw InputError("no volume is open");
        animation = timeline_->toAnimation(*studio_);
    } catch (const std::exception& e) {
        emit studio_->error(QString::fromStdString(e.what()));
        return false;
    }
    timeline::SequenceOptions options = TimelineModel::tweenOptions(*studio_);
    running_ = true;
    run_->setEnabled(false);
    busy_->setRange(0, 0);  // indeterminate until the similarity tween reports (linear, ot: ms)
    QPointer<ComparisonPanel> self(this);
    const quint64 generation = generation_;
    // At most one report per 100 ms reaches the GUI (tiny searches make hundreds a second).
    options.tween.onProgress = timeline::throttled(
        [self](const timeline::TweenProgress& p) {
            QMetaObject::invokeMethod(self, [self, p] {
                if (!self || !self->running_) return;
                self->busy_->setRange(0, 1000);
                self->busy_->setValue(static_cast<int>(std::lround(1000 * p.fraction)));
                self->busy_->setFormat(
                    p.eta < 0 ? tr("similarity: in-between %1/%2").arg(p.solved + 1).arg(p.toSolve)
                              : tr("similarity: in-between %1/%2, about %3 s left")
                                    .arg(std::min(p.solved + 1, p.toSolve))
                                    .arg(p.toSolve)
                                    .arg(p.eta, 0, 'f', 0));
            });
        },
        0.1);
    (void)QtConcurrent::run(backgroundPool(), [self, volume = studio_->volume(), animation, options,
                                               generation]() mutable {
        lowerThreadPriority();
        auto result = std::make_shared<ComparisonResult>();
        QString error;
        try {
            for (timeline::TweenMethod method : kComparedMethods) {
                ComparisonRun run;
                run.method = method;
                options.method = method;
                run.sequence = timeline::tweenAnimation(*volume, animation, options);
                run.metrics = timeline::measure(run.sequence);
                result->runs.push_back(std::move(run));
            }
        } catch (const std::exception& e) {
            error = QString::fromStdString(e.what());
        }
        QMetaObject::invokeMethod(self, [self, result, error, generation] {
            if (!self) return;
            self->running_ = false;
            self->run_->setEnabled(true);
            self->busy_->setRange(0, 1);
            self->busy_->setValue(1);
            self->busy_->setFormat(QStringLiteral("%p%"));
            if (generation != self->generation_) return;  // made for the project before
            if (!error.isEmpty()) {
                emit self->studio_->error(error);
                return;
            }
            self->result_ = result;
            self->showResult();
        });
    });
    return true;
}

void ComparisonPanel::showResult() {
    const ComparisonResult& r = *result_;
    auto column = [](const timeline::SequenceMetrics& m, auto field) {
        std::vector<double> v;
        for (const timeline::FrameMetrics& f : m.frames) v.push_back(field(f));
        return v;
    };
    auto lab = [](const timeline::FrameMetrics& f) { return f.labChange; };
    auto s1 = [](const timeline::FrameMetrics& f) { return f.s1; };
    auto target1 = [](const timeline::FrameMetrics& f) { return f.target1; };
    // Methods whose frames aimed at the same S (linear and optimal transport: the plain ramp)
    // share one target line.
    struct TargetLine {
        std::vector<double> values;
        QStringList methods;
        QColor colour;
    };
    std::vector<TargetLine> targetLines;
    std::vector<QLineSeries*> change, similarity;
    QStringList uniformity, targets;
    int n = r.runs.empty() ? 0 : int(r.runs[0].sequence.frames.size());
    for (std::size_t i = 0; i < r.runs.size(); ++i) {
        const ComparisonRun& run = r.runs[i];
        const QString name = methodName(run.method).toLower();
        change.push_back(series(name, column(run.metrics, lab), methodColour(i)));
        similarity.push_back(
            series(tr("%1 S").arg(name), column(run.metrics, s1), methodColour(i)));
        std::vector<double> aimed = column(run.metrics, target1);
        auto same = std::find_if(targetLines.begin(), targetLines.end(),
                                 [&](const TargetLine& t) { return sameValues(t.values, aimed); });
        if (same != targetLines.end())
            same->methods << name;
        else
            targetLines.push_back({std::move(aimed), {name}, methodColour(i).lighter(140)});
        uniformity << QString("%1 %2").arg(name).arg(run.metrics.nonUniformity, 0, 'f', 3);
        targets << QString("%1 %2").arg(name).arg(run.metrics.meanTargetError, 0, 'f', 3);
        n = std::min(n, int(run.sequence.frames.size()));
    }
    for (const TargetLine& t : targetLines)
        similarity.push_back(
            series(tr("target: %1").arg(t.methods.join(", ")), t.values, t.colour, true));
    setSeries(changeChart_, change, tr("ΔE"));
    setSeries(rampChart_, similarity, tr("S"));
    summary_->setText(
        tr("Non-uniformity (CV of the ΔE between frames, lower is smoother): %1. "
           "Mean |S - target| over the in-betweens, S to both keyframes of their segment against "
           "the S each frame aimed at (the chart's dashed lines, for the first keyframe): %2.")
            .arg(uniformity.join(", "), targets.join(", ")));
    scrub_->setEnabled(n > 0);
    scrub_->setRange(0, std::max(0, n - 1));
    scrub_->setValue(n / 2);
    showFrame(n / 2);
}

void ComparisonPanel::showFrame(int index) {
    if (!result_ || index < 0) return;
    const auto& runs = result_->runs;
    for (std::size_t c = 0; c < runs.size() && c < views_.size(); ++c) {
        const auto& frames = runs[c].sequence.frames;
        if (index < int(frames.size())) views_[c]->setImage(toQImage(frames[index].image));
    }
}

}  // namespace tfs::gui
