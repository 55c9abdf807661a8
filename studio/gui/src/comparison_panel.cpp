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
      run_(new QPushButton(tr("Compare linear and similarity tweens"), this)),
      busy_(new QProgressBar(this)),
      summary_(new QLabel(this)),
      linearView_(new ViewportWidget(this)),
      similarityView_(new ViewportWidget(this)),
      scrub_(new QSlider(Qt::Horizontal, this)),
      changeChart_(makeChartView(tr("Change between frames (mean ΔE, CIELAB)"), this)),
      rampChart_(makeChartView(tr("Similarity to the first keyframe"), this)) {
    busy_->setRange(0, 1);
    busy_->setValue(0);
    linearView_->setPlaceholder(tr("linear"));
    similarityView_->setPlaceholder(tr("similarity"));
    linearView_->setAttribute(Qt::WA_TransparentForMouseEvents);
    similarityView_->setAttribute(Qt::WA_TransparentForMouseEvents);
    scrub_->setEnabled(false);
    summary_->setWordWrap(true);
    auto* grid = new QGridLayout;
    grid->addWidget(new QLabel(tr("<b>Linear TF interpolation</b>"), this), 0, 0);
    grid->addWidget(new QLabel(tr("<b>Similarity tweening</b>"), this), 0, 1);
    grid->addWidget(linearView_, 1, 0);
    grid->addWidget(similarityView_, 1, 1);
    grid->addWidget(changeChart_, 2, 0);
    grid->addWidget(rampChart_, 2, 1);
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
            options.method = timeline::TweenMethod::Linear;
            result->linear = timeline::tweenAnimation(*volume, animation, options);
            options.method = timeline::TweenMethod::Similarity;
            result->similarity = timeline::tweenAnimation(*volume, animation, options);
            result->linearMetrics = timeline::measure(result->linear);
            result->similarityMetrics = timeline::measure(result->similarity);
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
    setSeries(changeChart_,
              {series(tr("linear"), column(r.linearMetrics, lab)),
               series(tr("similarity"), column(r.similarityMetrics, lab))},
              tr("ΔE"));
    setSeries(rampChart_,
              {series(tr("linear"), column(r.linearMetrics, s1)),
               series(tr("similarity"), column(r.similarityMetrics, s1)),
               series(tr("ideal"), column(r.linearMetrics, ideal))},
              tr("S"));
    summary_->setText(tr("Non-uniformity (CV of ΔE, lower is smoother): linear %1, similarity %2. "
                         "Mean |S - target|: linear %3, similarity %4.")
                          .arg(r.linearMetrics.nonUniformity, 0, 'f', 3)
                          .arg(r.similarityMetrics.nonUniformity, 0, 'f', 3)
                          .arg(r.linearMetrics.meanTargetError, 0, 'f', 3)
                          .arg(r.similarityMetrics.meanTargetError, 0, 'f', 3));
    const int n = int(std::min(r.linear.frames.size(), r.similarity.frames.size()));
    scrub_->setEnabled(n > 0);
    scrub_->setRange(0, std::max(0, n - 1));
    scrub_->setValue(n / 2);
    showFrame(n / 2);
}

void ComparisonPanel::showFrame(int index) {
    if (!result_) return;
    const auto& lin = result_->linear.frames;
    const auto& sim = result_->similarity.frames;
    if (index < 0 || index >= int(lin.size()) || index >= int(sim.size())) return;
    linearView_->setImage(toQImage(lin[index].image));
    similarityView_->setImage(toQImage(sim[index].image));
}

}  // namespace tfs::gui
