#include "app/bench_plots.h"

#include "core/base/error.h"

#include <QApplication>
#include <QChart>
#include <QGraphicsScene>
#include <QImage>
#include <QLegendMarker>
#include <QLineSeries>
#include <QLogValueAxis>
#include <QPainter>
#include <QPen>
#include <QValueAxis>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>

namespace swarmtrack {
namespace {

constexpr int kPanelWidth = 560;
constexpr int kPanelHeight = 460;
constexpr int kTitleHeight = 44;

struct Panel {
  QString title;
  double BenchmarkSummary::*metric;
  bool unit_range;         // a ratio in [0, 1]
  bool log_scale = false;  // spans orders of magnitude (frames/s)
};

std::vector<Panel> PanelsFor(const std::string& experiment) {
  const Panel ct{"CT (correctness)", &BenchmarkSummary::ct, true};
  const Panel cp{"CP (completeness)", &BenchmarkSummary::cp, true};
  const Panel pr{"PR (precision)", &BenchmarkSummary::pr, true};
  const Panel fps{"frames/s of the reconstruction (log scale)",
                  &BenchmarkSummary::frames_per_second, false, true};
  if (experiment == "scale") return {ct, cp, pr, fps};
  if (experiment == "length") {
    return {{"peak memory, MiB (VmHWM)", &BenchmarkSummary::peak_memory_mib, false},
            {"memory added by the reconstruction, MiB",
             &BenchmarkSummary::reconstruction_memory_mib, false},
            fps,
            ct};
  }
  return {ct, cp, pr};
}

QString AxisTitle(const std::string& parameter) {
  if (parameter == "objects") return "N (objects)";
  if (parameter == "speed") return "v (m/frame)";
  if (parameter == "smoothness") return QString::fromUtf8("\u03b8 (smoothness)");
  if (parameter == "frames") return "sequence length (frames)";
  return QString::fromStdString(parameter);
}

QString ExperimentTitle(const std::string& experiment, const std::string& variant) {
  QString title;
  if (experiment == "density") title = "Density: v = 0.02, \u03b8 = 0.7";
  if (experiment == "velocity") title = "Velocity: N = 70, \u03b8 = 0.7";
  if (experiment == "smoothness") title = "Smoothness: N = 50";
  if (experiment == "scale") title = "Scale: v = 0.02, \u03b8 = 0.7";
  if (experiment == "length") title = "Length: N = 150, v = 0.02, \u03b8 = 0.7";
  if (title.isEmpty()) title = QString::fromStdString(experiment);
  if (!variant.empty()) title += ", " + QString::fromStdString(variant).replace("=", " = ");
  return title;
}

// One stable look per series across every plot: ours solid, baselines dashed.
QPen SeriesPen(const std::string& series) {
  static const std::map<std::string, QColor> colors = {
      {"joint-nn", QColor(0x1f, 0x77, 0xb4)},   {"joint-sm", QColor(0x2c, 0xa0, 0x2c)},
      {"joint-imnn", QColor(0x94, 0x67, 0xbd)}, {"joint-imsm", QColor(0x17, 0xbe, 0xcf)},
      {"rt", QColor(0xd6, 0x27, 0x28)},         {"tr", QColor(0xff, 0x7f, 0x0e)},
      {"trs", QColor(0x8c, 0x56, 0x4b)}};
  const auto found = colors.find(series);
  QPen pen(found != colors.end() ? found->second : QColor(Qt::black));
  pen.setWidthF(2.2);
  if (series.rfind("joint", 0) != 0) pen.setStyle(Qt::DashLine);
  return pen;
}

void EnsureApplication() {
  if (QCoreApplication::instance()) return;
  const char* platform = std::getenv("QT_QPA_PLATFORM");
  const char* display = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  const bool has_display = (display && *display) || (wayland && *wayland);
  if (!(platform && *platform) && !has_display) setenv("QT_QPA_PLATFORM", "offscreen", 1);
  static int argc = 1;
  static char name[] = "swarmtrack";
  static char* argv[] = {name, nullptr};
  static QApplication* application = new QApplication(argc, argv);
  (void)application;
}

// Draws one panel into `painter` at `target`.
void DrawPanel(const std::vector<const BenchmarkSummary*>& rows, const Panel& panel,
               const std::string& parameter, QPainter* painter, const QRectF& target) {
  auto* chart = new QChart();
  chart->setTitle(panel.title);
  QFont title_font = chart->titleFont();
  title_font.setPointSize(12);
  title_font.setBold(true);
  chart->setTitleFont(title_font);
  chart->setAnimationOptions(QChart::NoAnimation);
  chart->setBackgroundRoundness(0);

  std::vector<std::string> order;
  std::map<std::string, QLineSeries*> series;
  double x_min = INFINITY, x_max = -INFINITY, y_min = INFINITY, y_max = 0;
  for (const BenchmarkSummary* row : rows) {
    if (row->runs == 0) continue;
    auto found = series.find(row->series);
    if (found == series.end()) {
      auto* line = new QLineSeries();
      line->setName(QString::fromStdString(row->series));
      line->setPen(SeriesPen(row->series));
      line->setPointsVisible(true);
      found = series.emplace(row->series, line).first;
      order.push_back(row->series);
    }
    const double y = row->*panel.metric;
    found->second->append(row->value, y);
    x_min = std::min(x_min, row->value);
    x_max = std::max(x_max, row->value);
    y_min = std::min(y_min, y);
    y_max = std::max(y_max, y);
  }
  auto* x_axis = new QValueAxis();
  QAbstractAxis* y_axis = nullptr;
  x_axis->setTitleText(AxisTitle(parameter));
  if (!(x_max > x_min)) {
    x_min -= 1;
    x_max += 1;
  }
  // Ticks on round multiples (1, 2 or 5 x 10^k), about five of them; the
  // range is padded so the end points do not sit on the frame.
  const double raw_step = (x_max - x_min) / 5;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw_step)));
  double step = magnitude;
  for (double factor : {1.0, 2.0, 5.0, 10.0}) {
    if (factor * magnitude >= raw_step * 0.99) {
      step = factor * magnitude;
      break;
    }
  }
  const double pad = 0.03 * (x_max - x_min);
  x_axis->setRange(x_min - pad, x_max + pad);
  x_axis->setTickType(QValueAxis::TicksDynamic);
  x_axis->setTickAnchor(0);
  x_axis->setTickInterval(step);
  const int decimals = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
  x_axis->setLabelFormat(QString("%.%1f").arg(decimals));
  if (panel.log_scale && y_min > 0) {
    auto* axis = new QLogValueAxis();
    axis->setBase(10);
    axis->setRange(std::pow(10.0, std::floor(std::log10(y_min))),
                   std::pow(10.0, std::ceil(std::log10(y_max))));
    axis->setMinorTickCount(8);
    axis->setLabelFormat("%g");
    y_axis = axis;
  } else {
    auto* axis = new QValueAxis();
    if (panel.unit_range) {
      axis->setRange(0, 1);
      axis->setTickCount(6);
      axis->setLabelFormat("%.1f");
    } else {
      axis->setRange(0, y_max > 0 ? y_max * 1.1 : 1);
      axis->applyNiceNumbers();
      axis->setLabelFormat("%.0f");
    }
    y_axis = axis;
  }
  chart->addAxis(x_axis, Qt::AlignBottom);
  chart->addAxis(y_axis, Qt::AlignLeft);
  for (const std::string& name : order) {
    chart->addSeries(series[name]);
    series[name]->attachAxis(x_axis);
    series[name]->attachAxis(y_axis);
  }
  chart->legend()->setAlignment(Qt::AlignBottom);
  chart->legend()->setVisible(true);

  QGraphicsScene scene;
  scene.addItem(chart);  // the scene owns the chart
  chart->resize(target.size());
  QCoreApplication::processEvents();
  scene.render(painter, target, QRectF(QPointF(0, 0), target.size()));
}

}  // namespace

std::vector<std::string> RenderBenchPlots(const std::vector<BenchmarkSummary>& summaries,
                                          const std::string& out_dir) {
  EnsureApplication();
  // Groups in first-appearance order.
  std::vector<std::pair<std::string, std::string>> groups;
  std::map<std::pair<std::string, std::string>, std::vector<const BenchmarkSummary*>> rows;
  for (const BenchmarkSummary& summary : summaries) {
    const auto key = std::make_pair(summary.experiment, summary.variant);
    if (rows.find(key) == rows.end()) groups.push_back(key);
    rows[key].push_back(&summary);
  }
  std::vector<std::string> paths;
  for (const auto& key : groups) {
    const std::vector<Panel> panels = PanelsFor(key.first);
    QImage image(kPanelWidth * static_cast<int>(panels.size()), kPanelHeight + kTitleHeight,
                 QImage::Format_RGB32);
    image.fill(Qt::white);
    QPainter painter(&image);
    painter.setRenderHint(QPainter::Antialiasing);
    QFont font = painter.font();
    font.setPointSize(15);
    font.setBold(true);
    painter.setFont(font);
    painter.drawText(QRect(0, 0, image.width(), kTitleHeight), Qt::AlignCenter,
                     ExperimentTitle(key.first, key.second));
    for (size_t i = 0; i < panels.size(); ++i) {
      DrawPanel(rows[key], panels[i], rows[key].front()->parameter, &painter,
                QRectF(i * kPanelWidth, kTitleHeight, kPanelWidth, kPanelHeight));
    }
    painter.end();
    std::string name = "bench-" + key.first;
    if (!key.second.empty()) {
      std::string variant = key.second;
      std::replace(variant.begin(), variant.end(), '=', '-');
      name += "-" + variant;
    }
    const std::string path = (std::filesystem::path(out_dir) / (name + ".png")).string();
    if (!image.save(QString::fromStdString(path), "PNG")) {
      throw Error(ErrorCode::kIo, "cannot write the plot " + path);
    }
    paths.push_back(path);
  }
  return paths;
}

}  // namespace swarmtrack
