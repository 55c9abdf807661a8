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

/// One line per metric over the frame index.
QLineSeries* series(const QString& name, const std::vector<double>& values) {
    auto* s = new QLineSeries;
    s->setName(name);
    for (std::size_t i = 0; i < values.size(); ++i) s->append(double(i), values[i]);
    return s;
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
      rampChart_(makeChartView(tr("Similarity to the first keyframe"), this)) {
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
    connect(scrub_, &QSlider::valueChanged, this, &ComparisonPanel::showFrame);
}

ComparisonPanel::~ComparisonPanel() {
    processEventsWhile([this] { return running_; });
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
    timeline::SequenceOptions options;
    options.tween.optimizer.maxGenerations = studio_->editSettings().generations;
    options.tween.optimizer.population = studio_->editSettings().population;
    running_ = true;
    run_->setEnabled(false);
    busy_->setRange(0, 0);  // indeterminate: the tweener reports no progress of its own
    QPointer<ComparisonPanel> self(this);
    (void)QtConcurrent::run([self, volume = studio_->volume(), animation, options]() mutable {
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
        QMetaObject::invokeMethod(self, [self, result, error] {
            if (!self) return;
            self->running_ = false;
            self->run_->setEnabled(true);
            self->busy_->setRange(0, 1);
            self->busy_->setValue(1);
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
    auto ideal = [](const timeline::FrameMetrics& f) { return f.ideal1; };
    std::vector<QLineSeries*> change, ramps;
    QStringList uniformity, targets;
    int n = r.runs.empty() ? 0 : int(r.runs[0].sequence.frames.size());
    for (const ComparisonRun& run : r.runs) {
        const QString name = methodName(run.method).toLower();
        change.push_back(series(name, column(run.metrics, lab)));
        ramps.push_back(series(name, column(run.metrics, s1)));
        uniformity << QString("%1 %2").arg(name).arg(run.metrics.nonUniformity, 0, 'f', 3);
        targets << QString("%1 %2").arg(name).arg(run.metrics.meanTargetError, 0, 'f', 3);
        n = std::min(n, int(run.sequence.frames.size()));
    }
    if (!r.runs.empty()) ramps.push_back(series(tr("ideal"), column(r.runs[0].metrics, ideal)));
    setSeries(changeChart_, change, tr("ΔE"));
    setSeries(rampChart_, ramps, tr("S"));
    summary_->setText(tr("Non-uniformity (CV of ΔE, lower is smoother): %1. Mean |S - target|: %2.")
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
