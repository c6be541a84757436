// tests/gui/gui_test_support.h — set-up shared by the GUI tests.
#pragma once
#include <QSettings>
#include <QTemporaryDir>
#include <QTest>
#include <QWidget>

namespace easytoy::gui_test {

//! Sends every QSettings() of the test to `dir`, emptied, so the user's real settings (toolbar
//! layout, recent files) stay out of it. False when the folder could not be made.
inline bool isolate_settings(const QTemporaryDir& dir) {
    if (!dir.isValid()) return false;
    QSettings::setDefaultFormat(QSettings::IniFormat);
    QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, dir.path());
    QSettings().clear();
    return true;
}

//! Gives the window its size, shows it and waits until it is on screen (false if it never is).
inline bool show_window(QWidget& window, int width, int height) {
    window.resize(width, height);
    window.show();
    return QTest::qWaitForWindowExposed(&window);
}

}  // namespace easytoy::gui_test
