#include "app/main_toolbar.h"

#include <QAction>
#include <QCoreApplication>
#include <QIcon>
#include <QMainWindow>
#include <QMenu>
#include <QToolBar>

#include <vector>

namespace swarmtrack {
namespace {

struct ToolEntry {
  const char* action;  // object name of the QAction
  const char* icon;    // resources/icons/<icon>.svg
};

const std::vector<std::vector<ToolEntry>>& ToolGroups() {
  static const std::vector<std::vector<ToolEntry>> groups = {
      {{"OpenProjectAction", "open"}, {"SaveProjectAction", "save"}},
      {{"UndoAction", "undo"}, {"RedoAction", "redo"}},
      {{"DetectAction", "detect"}, {"ReconstructAction", "reconstruct"}},
      {{"SplitTrackAction", "split"}, {"MergeTracksAction", "merge"}, {"SwapTracksAction", "swap"}},
      {{"NextSuspiciousAction", "next-suspicious"}},
      {{"EvaluateAction", "evaluate"}, {"ExportAction", "export"}},
  };
  return groups;
}

}  // namespace

QToolBar* BuildMainToolBar(QMainWindow* window) {
  auto* toolbar =
      new QToolBar(QCoreApplication::translate("swarmtrack::MainToolBar", "Main Toolbar"), window);
  toolbar->setObjectName("MainToolBar");
  toolbar->setIconSize(QSize(22, 22));
  toolbar->setToolButtonStyle(Qt::ToolButtonIconOnly);
  for (const auto& group : ToolGroups()) {
    bool separated = toolbar->actions().isEmpty();
    for (const ToolEntry& entry : group) {
      auto* action = window->findChild<QAction*>(entry.action);
      if (!action) continue;
      if (!separated) {
        toolbar->addSeparator();
        separated = true;
      }
      if (action->icon().isNull()) {
        action->setIcon(QIcon(QStringLiteral(":/icons/%1.svg").arg(entry.icon)));
      }
      toolbar->addAction(action);
    }
  }
  window->addToolBar(Qt::TopToolBarArea, toolbar);
  if (auto* view_menu = window->findChild<QMenu*>("ViewMenu")) {
    view_menu->addAction(toolbar->toggleViewAction());
  }
  return toolbar;
}

}  // namespace swarmtrack
