#pragma once

class QMainWindow;
class QToolBar;

namespace swarmtrack {

// Builds the main toolbar "MainToolBar" from the window's actions, found by
// object name (docs: notes/s2/menus.md), in groups split by separators:
// open, save | undo, redo | detect, reconstruct | split, merge, swap |
// next suspicious | evaluate, export. Missing actions are skipped; an action
// without an icon gets the toolbar's from resources/icons. Its toggle is
// appended to the menu named "ViewMenu". Call it after every action exists
// and before restoring the window state.
QToolBar* BuildMainToolBar(QMainWindow* window);

}  // namespace swarmtrack
