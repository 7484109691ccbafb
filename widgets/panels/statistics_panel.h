#pragma once

#include <QWidget>

class QChart;
class QTabWidget;
class QTimer;

namespace swarmtrack {

class Document;

// The statistics dock (Qt Charts): a histogram of track lengths, the speed
// distribution per frame (median and 10-90 % band, as in the paper's
// velocity figure), and reconstructed objects against detected blobs per
// frame (the paper's consistency figure). Recomputed when the data change;
// after an edit (tracksEdited) at most every half second and only while
// shown, so proofreading stays fast on large projects.
class StatisticsPanel : public QWidget {
  Q_OBJECT

 public:
  explicit StatisticsPanel(Document* document, QWidget* parent = nullptr);

  QChart* lengthChart() const { return length_chart_; }
  QChart* speedChart() const { return speed_chart_; }
  QChart* countChart() const { return count_chart_; }
  QTabWidget* tabs() const { return tabs_; }

 protected:
  void showEvent(QShowEvent* event) override;

 private:
  void rebuildTrackCharts();
  void rebuildLengths();
  void rebuildSpeeds();
  void rebuildCounts();

  Document* document_;
  QTabWidget* tabs_;
  QChart* length_chart_;
  QChart* speed_chart_;
  QChart* count_chart_;
  QTimer* edit_timer_;
  bool stale_ = false;  // edited while hidden
};

}  // namespace swarmtrack
