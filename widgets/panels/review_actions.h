#pragma once

#include <QObject>
#include <QString>

#include <functional>

class QAction;
class QDockWidget;
class QMainWindow;

namespace swarmtrack {

class Document;
class EvaluationPanel;
class ReviewQueuePanel;

// Proofreading navigation and evaluation in a main window: the Review dock
// (ReviewQueuePanel) and the Evaluation dock (EvaluationPanel), and their
// actions in the window's Tools menu (object name "ToolsMenu"):
// ReviewQueueAction toggles the Review dock, NextSuspiciousAction (N) and
// PreviousSuspiciousAction (Shift+N) jump through the queue, EvaluateAction
// (Ctrl+Shift+E) shows the Evaluation dock and asks for a ground truth when
// the document has none.
class ReviewActions : public QObject {
  Q_OBJECT

 public:
  ReviewActions(QMainWindow* window, Document* document);

  ReviewQueuePanel* reviewPanel() const { return review_panel_; }
  EvaluationPanel* evaluationPanel() const { return evaluation_panel_; }
  QDockWidget* reviewDock() const { return review_dock_; }
  QDockWidget* evaluationDock() const { return evaluation_dock_; }
  QAction* reviewQueueAction() const { return review_queue_action_; }
  QAction* nextAction() const { return next_action_; }
  QAction* previousAction() const { return previous_action_; }
  QAction* evaluateAction() const { return evaluate_action_; }

  // Shows and raises a dock.
  void showReview();
  void showEvaluation();

  // For screenshots and scripts: shows the dock, widened to `width` px, waits
  // until the queue is built (the evaluation is done), goes to the first
  // item (of the kind named as ReviewKindName() does, when not empty) or,
  // among the tracks with errors, the one matching its truth longest, then
  // calls `done`.
  void reviewFirstItem(int width, const QString& kind, std::function<void()> done);
  void evaluateFirstError(int width, std::function<void()> done);

 private:
  QMainWindow* window_;
  Document* document_;
  ReviewQueuePanel* review_panel_;
  EvaluationPanel* evaluation_panel_;
  QDockWidget* review_dock_;
  QDockWidget* evaluation_dock_;
  QAction* review_queue_action_;
  QAction* next_action_;
  QAction* previous_action_;
  QAction* evaluate_action_;
};

}  // namespace swarmtrack
