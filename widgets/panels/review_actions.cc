#include "widgets/panels/review_actions.h"

#include "widgets/document/document.h"
#include "widgets/panels/evaluation_panel.h"
#include "widgets/panels/review_queue_model.h"
#include "widgets/panels/review_queue_panel.h"

#include <QAction>
#include <QCheckBox>
#include <QDockWidget>
#include <QIcon>
#include <QKeySequence>
#include <QMainWindow>
#include <QMenu>
#include <QMenuBar>
#include <QSortFilterProxyModel>
#include <QTableView>
#include <QTimer>

namespace swarmtrack {
namespace {

// Calls `done` once `ready` holds, polling without blocking the GUI.
void WhenReady(QObject* context, std::function<bool()> ready, std::function<void()> done) {
  auto* timer = new QTimer(context);
  timer->setInterval(50);
  QObject::connect(timer, &QTimer::timeout, context, [timer, ready, done] {
    if (!ready()) return;
    timer->stop();
    timer->deleteLater();
    done();
  });
  timer->start();
}

// A dock is "shown" when it is open and not hidden behind another tab.
bool IsShown(const QDockWidget* dock) {
  return dock->isVisible() && !dock->visibleRegion().isEmpty();
}

}  // namespace

ReviewActions::ReviewActions(QMainWindow* window, Document* document)
    : QObject(window), window_(window), document_(document) {
  review_dock_ = new QDockWidget(tr("Review"), window);
  review_dock_->setObjectName("ReviewDock");
  review_panel_ = new ReviewQueuePanel(document, review_dock_);
  review_panel_->setObjectName("ReviewQueuePanel");
  review_dock_->setWidget(review_panel_);
  evaluation_dock_ = new QDockWidget(tr("Evaluation"), window);
  evaluation_dock_->setObjectName("EvaluationDock");
  evaluation_panel_ = new EvaluationPanel(document, evaluation_dock_);
  evaluation_panel_->setObjectName("EvaluationPanel");
  evaluation_dock_->setWidget(evaluation_panel_);

  // Beside the track table when there is one; the evaluation is opened on demand.
  QDockWidget* table = window->findChild<QDockWidget*>("TrackTableDock");
  window->addDockWidget(Qt::RightDockWidgetArea, review_dock_);
  window->addDockWidget(Qt::RightDockWidgetArea, evaluation_dock_);
  if (table) {
    window->tabifyDockWidget(table, review_dock_);
    window->tabifyDockWidget(table, evaluation_dock_);
    table->raise();
  }
  evaluation_dock_->hide();

  review_queue_action_ = new QAction(tr("Re&view Queue"), this);
  review_queue_action_->setObjectName("ReviewQueueAction");
  review_queue_action_->setCheckable(true);
  review_queue_action_->setToolTip(tr("Show the ranked queue of suspicious places"));
  connect(review_queue_action_, &QAction::triggered, this, [this] {
    if (IsShown(review_dock_)) {
      review_dock_->hide();
    } else {
      showReview();
    }
    review_queue_action_->setChecked(!review_dock_->isHidden());
  });
  connect(review_dock_, &QDockWidget::visibilityChanged, review_queue_action_,
          [this] { review_queue_action_->setChecked(!review_dock_->isHidden()); });

  next_action_ = new QAction(tr("&Next Suspicious"), this);
  next_action_->setObjectName("NextSuspiciousAction");
  next_action_->setShortcut(QKeySequence(Qt::Key_N));
  next_action_->setIcon(QIcon(":/icons/next-suspicious.svg"));
  next_action_->setToolTip(
      tr("Go to the next suspicious place that is not yet reviewed, select its tracks and frame "
         "them (N)"));
  connect(next_action_, &QAction::triggered, review_panel_, &ReviewQueuePanel::next);
  previous_action_ = new QAction(tr("&Previous Suspicious"), this);
  previous_action_->setObjectName("PreviousSuspiciousAction");
  previous_action_->setShortcut(QKeySequence(Qt::SHIFT | Qt::Key_N));
  previous_action_->setToolTip(tr("Go to the previous suspicious place (Shift+N)"));
  connect(previous_action_, &QAction::triggered, review_panel_, &ReviewQueuePanel::previous);

  evaluate_action_ = new QAction(tr("&Evaluate..."), this);
  evaluate_action_->setObjectName("EvaluateAction");
  evaluate_action_->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_E));
  evaluate_action_->setIcon(QIcon(":/icons/evaluate.svg"));
  evaluate_action_->setToolTip(
      tr("Score the tracks against a ground truth: CT, CP, PR, MOTA, IDF1 and each track's "
         "first error"));
  connect(evaluate_action_, &QAction::triggered, this, [this] {
    showEvaluation();
    if (document_->groundTruth().empty()) evaluation_panel_->browseGroundTruth();
  });

  QMenu* tools = window->findChild<QMenu*>("ToolsMenu");
  if (!tools) tools = window->menuBar()->addMenu(tr("&Tools"));
  tools->addSeparator();
  tools->addAction(review_queue_action_);
  tools->addAction(next_action_);
  tools->addAction(previous_action_);
  tools->addSeparator();
  tools->addAction(evaluate_action_);
}

void ReviewActions::showReview() {
  review_dock_->show();
  review_dock_->raise();
}

void ReviewActions::showEvaluation() {
  evaluation_dock_->show();
  evaluation_dock_->raise();
}

void ReviewActions::reviewFirstItem(int width, const QString& kind, std::function<void()> done) {
  showReview();
  window_->resizeDocks({review_dock_}, {width}, Qt::Horizontal);
  WhenReady(
      this, [this] { return !review_panel_->isBuilding(); },
      [this, kind, done] {
        if (kind.isEmpty()) {
          review_panel_->next();
        } else {
          QSortFilterProxyModel* proxy = review_panel_->proxy();
          for (int row = 0; row < proxy->rowCount(); ++row) {
            const QModelIndex index = proxy->index(row, 0);
            const int rank = index.data(ReviewQueueModel::kRankRole).toInt();
            if (kind == ReviewKindName(review_panel_->model()->item(rank).kind)) {
              review_panel_->jumpTo(index);
              break;
            }
          }
        }
        done();
      });
}

void ReviewActions::evaluateFirstError(int width, std::function<void()> done) {
  showEvaluation();
  window_->resizeDocks({evaluation_dock_}, {width}, Qt::Horizontal);
  WhenReady(
      this, [this] { return !evaluation_panel_->isEvaluating() && evaluation_panel_->result(); },
      [this, done] {
        // The tracks with errors that follow their truth longest first.
        evaluation_panel_->errorsOnlyBox()->setChecked(true);
        evaluation_panel_->tableView()->sortByColumn(TrackDiagnosisModel::kMatched,
                                                     Qt::DescendingOrder);
        const QModelIndex first = evaluation_panel_->proxy()->index(0, 0);
        if (first.isValid()) {
          evaluation_panel_->tableView()->setCurrentIndex(first);
          evaluation_panel_->jumpTo(first);
        }
        done();
      });
}

}  // namespace swarmtrack
