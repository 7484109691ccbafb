#include "widgets/panels/statistics_panel.h"

#include "widgets/document/document.h"

#include <QAreaSeries>
#include <QBarCategoryAxis>
#include <QBarSeries>
#include <QBarSet>
#include <QChart>
#include <QChartView>
#include <QLineSeries>
#include <QTabWidget>
#include <QTimer>
#include <QVBoxLayout>
#include <QValueAxis>

#include <algorithm>
#include <cmath>
#include <vector>

namespace swarmtrack {
namespace {

constexpr int kLengthBins = 20;

QChart* MakeChart(const QString& title) {
  auto* chart = new QChart;
  chart->setTitle(title);
  chart->legend()->setAlignment(Qt::AlignBottom);
  chart->setMargins(QMargins(4, 4, 4, 4));
  return chart;
}

QValueAxis* MakeAxis(const QString& title, double low, double high) {
  auto* axis = new QValueAxis;
  axis->setTitleText(title);
  axis->setRange(low, high);
  return axis;
}

void ClearChart(QChart* chart) {
  chart->removeAllSeries();
  for (QAbstractAxis* axis : chart->axes()) {
    chart->removeAxis(axis);
    delete axis;
  }
}

double Quantile(std::vector<double>& values, double q) {
  const size_t k = std::min(values.size() - 1, static_cast<size_t>(q * (values.size() - 1) + 0.5));
  std::nth_element(values.begin(), values.begin() + k, values.end());
  return values[k];
}

}  // namespace

StatisticsPanel::StatisticsPanel(Document* document, QWidget* parent)
    : QWidget(parent), document_(document) {
  length_chart_ = MakeChart(tr("Track lengths"));
  speed_chart_ = MakeChart(tr("Speed per frame"));
  count_chart_ = MakeChart(tr("Objects and blobs per frame"));
  tabs_ = new QTabWidget(this);
  tabs_->setObjectName("StatisticsTabs");
  for (auto [chart, name] :
       {std::pair{length_chart_, tr("Lengths")}, std::pair{speed_chart_, tr("Speed")},
        std::pair{count_chart_, tr("Counts")}}) {
    auto* view = new QChartView(chart, tabs_);
    view->setRenderHint(QPainter::Antialiasing);
    tabs_->addTab(view, name);
  }
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(tabs_);
  connect(document_, &Document::tracksChanged, this, &StatisticsPanel::rebuildTrackCharts);
  edit_timer_ = new QTimer(this);
  edit_timer_->setSingleShot(true);
  edit_timer_->setInterval(500);
  connect(edit_timer_, &QTimer::timeout, this, [this] {
    if (isVisible()) {
      rebuildTrackCharts();
    } else {
      stale_ = true;
    }
  });
  connect(document_, &Document::tracksEdited, edit_timer_, qOverload<>(&QTimer::start));
  connect(document_, &Document::detectionsChanged, this, &StatisticsPanel::rebuildCounts);
  rebuildLengths();
  rebuildSpeeds();
  rebuildCounts();
}

void StatisticsPanel::showEvent(QShowEvent* event) {
  QWidget::showEvent(event);
  if (stale_) rebuildTrackCharts();
}

void StatisticsPanel::rebuildTrackCharts() {
  stale_ = false;
  edit_timer_->stop();
  rebuildLengths();
  rebuildSpeeds();
  rebuildCounts();
}

void StatisticsPanel::rebuildLengths() {
  ClearChart(length_chart_);
  int longest = 1;
  for (const Track& track : document_->tracks().tracks()) {
    longest = std::max(longest, static_cast<int>(track.size()));
  }
  const double width = std::max(1.0, std::ceil(longest / static_cast<double>(kLengthBins)));
  std::vector<int> counts(kLengthBins, 0);
  for (const Track& track : document_->tracks().tracks()) {
    if (track.empty()) continue;  // a track whose points were all deleted has no length
    const int bin = std::min(kLengthBins - 1, static_cast<int>((track.size() - 1) / width));
    ++counts[bin];
  }
  auto* set = new QBarSet(tr("Tracks"));
  QStringList categories;
  int highest = 1;
  for (int bin = 0; bin < kLengthBins; ++bin) {
    *set << counts[bin];
    highest = std::max(highest, counts[bin]);
    categories << QString::number(static_cast<int>((bin + 1) * width));
  }
  auto* series = new QBarSeries;
  series->append(set);
  series->setBarWidth(0.95);
  length_chart_->addSeries(series);
  auto* x = new QBarCategoryAxis;
  x->append(categories);
  x->setTitleText(tr("length up to (frames)"));
  auto* y = MakeAxis(tr("tracks"), 0, highest * 1.1);
  y->setLabelFormat("%d");
  length_chart_->addAxis(x, Qt::AlignBottom);
  length_chart_->addAxis(y, Qt::AlignLeft);
  series->attachAxis(x);
  series->attachAxis(y);
  length_chart_->legend()->hide();
}

void StatisticsPanel::rebuildSpeeds() {
  ClearChart(speed_chart_);
  const int frames = document_->frameCount();
  std::vector<std::vector<double>> speeds(frames);
  for (const Track& track : document_->tracks().tracks()) {
    for (size_t i = 1; i < track.points.size(); ++i) {
      const TrackPoint& a = track.points[i - 1];
      const TrackPoint& b = track.points[i];
      if (!a.HasPosition() || !b.HasPosition() || b.frame >= frames) continue;
      speeds[b.frame].push_back((b.position - a.position).norm() / (b.frame - a.frame));
    }
  }
  auto* median = new QLineSeries;
  median->setName(tr("median"));
  auto* low = new QLineSeries;
  auto* high = new QLineSeries;
  double top = 0;
  for (int f = 0; f < frames; ++f) {
    if (speeds[f].empty()) continue;
    const double p10 = Quantile(speeds[f], 0.1);
    const double p90 = Quantile(speeds[f], 0.9);
    median->append(f, Quantile(speeds[f], 0.5));
    low->append(f, p10);
    high->append(f, p90);
    top = std::max(top, p90);
  }
  auto* band = new QAreaSeries(high, low);
  band->setName(tr("10-90 %"));
  QColor fill(70, 130, 220, 80);
  band->setBrush(fill);
  band->setPen(Qt::NoPen);
  speed_chart_->addSeries(band);
  speed_chart_->addSeries(median);
  const QString units =
      document_->rig() ? QString::fromStdString(document_->rig()->units) : tr("units");
  auto* x = MakeAxis(tr("frame"), 0, std::max(1, frames - 1));
  x->setLabelFormat("%d");
  auto* y = MakeAxis(tr("speed (%1/frame)").arg(units), 0, top > 0 ? top * 1.1 : 1);
  speed_chart_->addAxis(x, Qt::AlignBottom);
  speed_chart_->addAxis(y, Qt::AlignLeft);
  for (QAbstractSeries* series :
       {static_cast<QAbstractSeries*>(band), static_cast<QAbstractSeries*>(median)}) {
    series->attachAxis(x);
    series->attachAxis(y);
  }
}

void StatisticsPanel::rebuildCounts() {
  ClearChart(count_chart_);
  const int frames = document_->frameCount();
  std::vector<int> objects(frames, 0);
  for (const Track& track : document_->tracks().tracks()) {
    for (const TrackPoint& point : track.points) {
      if (point.frame < frames) ++objects[point.frame];
    }
  }
  auto* reconstructed = new QLineSeries;
  reconstructed->setName(tr("reconstructed objects"));
  auto* left = new QLineSeries;
  left->setName(tr("blobs, left"));
  auto* right = new QLineSeries;
  right->setName(tr("blobs, right"));
  int top = 1;
  for (int f = 0; f < frames; ++f) {
    const int l = static_cast<int>(document_->detectionsAt(View::kLeft, f).size());
    const int r = static_cast<int>(document_->detectionsAt(View::kRight, f).size());
    reconstructed->append(f, objects[f]);
    left->append(f, l);
    right->append(f, r);
    top = std::max({top, objects[f], l, r});
  }
  auto* x = MakeAxis(tr("frame"), 0, std::max(1, frames - 1));
  x->setLabelFormat("%d");
  auto* y = MakeAxis(tr("count"), 0, top * 1.1);
  y->setLabelFormat("%d");
  count_chart_->addAxis(x, Qt::AlignBottom);
  count_chart_->addAxis(y, Qt::AlignLeft);
  for (QLineSeries* series : {reconstructed, left, right}) {
    count_chart_->addSeries(series);
    series->attachAxis(x);
    series->attachAxis(y);
  }
}

}  // namespace swarmtrack
